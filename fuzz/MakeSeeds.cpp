// ghost-fuzz-seeds OUT [SHARED_ASSETS]: writes small seed inputs for the fuzz targets into OUT/vdb, OUT/gltf and
// OUT/exr: tiny VDBs (float, half, double, vector, tile-valued, several grids, compressed or not, one cut inside
// its half-float data), a one-triangle glTF as .gltf (buffer as a data URI) and .glb, the shared Cornell box (when
// SHARED_ASSETS is given) converted to a self-contained .gltf and a .glb, and 8x4 EXRs in every OpenEXR
// compression, scanline and tiled, with an offset data window, a luminance-only file and a two-layer file. Small
// seeds keep the fuzzer's executions fast; the shared assets themselves are copied next to these by
// scripts/run-fuzzers.sh.
#include <meshoptimizer.h>
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>
#include <ImfTiledOutputFile.h>
#include <Imath/half.h>
#include <openvdb/openvdb.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "core/File.h"
#include "core/Image.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// ---- VDB ----

void writeVdb(const fs::path& path, openvdb::GridPtrVec grids, uint32_t compression) {
    openvdb::io::File file(path.string());
    file.setCompression(compression);
    file.write(grids);
    file.close();
}

openvdb::FloatGrid::Ptr smallFloatGrid(const std::string& name, bool half) {
    auto g = openvdb::FloatGrid::create(0.f);
    g->setName(name);
    g->setGridClass(openvdb::GRID_FOG_VOLUME);
    g->setSaveFloatAsHalf(half);
    g->setTransform(openvdb::math::Transform::createLinearTransform(0.5));
    auto acc = g->getAccessor();
    for (int z = 0; z < 3; ++z)
        for (int y = 0; y < 3; ++y)
            for (int x = 0; x < 3; ++x) acc.setValue({x, y, z}, 0.1f * float(1 + x + y + z));
    return g;
}

void writeVdbSeeds(const fs::path& dir) {
    openvdb::initialize();
    writeVdb(dir / "float.vdb", {smallFloatGrid("density", false)}, openvdb::io::COMPRESS_ACTIVE_MASK);
    writeVdb(dir / "half_zip.vdb", {smallFloatGrid("density", true)}, openvdb::io::COMPRESS_ZIP | openvdb::io::COMPRESS_ACTIVE_MASK);
    writeVdb(dir / "float_blosc.vdb", {smallFloatGrid("density", false)},
             openvdb::io::COMPRESS_BLOSC | openvdb::io::COMPRESS_ACTIVE_MASK);
    writeVdb(dir / "two_grids.vdb", {smallFloatGrid("density", false), smallFloatGrid("temperature", true)},
             openvdb::io::COMPRESS_ACTIVE_MASK);

    auto d = openvdb::DoubleGrid::create(0.0);
    d->setName("density");
    d->getAccessor().setValue({1, 2, 3}, 0.5);
    d->getAccessor().setValue({-4, 0, 9}, 2.0);
    writeVdb(dir / "double.vdb", {d}, openvdb::io::COMPRESS_ACTIVE_MASK);

    auto v = openvdb::Vec3SGrid::create(openvdb::Vec3s(0.f));
    v->setName("vel");
    v->getAccessor().setValue({0, 0, 0}, openvdb::Vec3s(1, 2, 3));
    writeVdb(dir / "vector_and_float.vdb", {v, smallFloatGrid("density", false)}, openvdb::io::COMPRESS_ACTIVE_MASK);

    auto t = openvdb::FloatGrid::create(0.f);
    t->setName("density");
    t->fill(openvdb::CoordBBox({0, 0, 0}, {15, 15, 15}), 1.f, true);  // one active tile
    t->getAccessor().setValue({20, 1, 1}, 3.f);
    writeVdb(dir / "tile.vdb", {t}, openvdb::io::COMPRESS_ACTIVE_MASK);
    // Half-float voxels without zip or blosc, cut inside the grid's data: OpenVDB read such files without noticing.
    const fs::path cut = dir / "half_cut.vdb";
    writeVdb(cut, {smallFloatGrid("density", true)}, openvdb::io::COMPRESS_ACTIVE_MASK);
    fs::resize_file(cut, fs::file_size(cut) - 40);
}

// ---- glTF ----

std::string base64(const std::vector<uint8_t>& bytes) {
    static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (size_t i = 0; i < bytes.size(); i += 3) {
        uint32_t n = uint32_t(bytes[i]) << 16;
        if (i + 1 < bytes.size()) n |= uint32_t(bytes[i + 1]) << 8;
        if (i + 2 < bytes.size()) n |= bytes[i + 2];
        out += kAlphabet[(n >> 18) & 63];
        out += kAlphabet[(n >> 12) & 63];
        out += i + 1 < bytes.size() ? kAlphabet[(n >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? kAlphabet[n & 63] : '=';
    }
    return out;
}

template <typename T>
void append(std::vector<uint8_t>& bytes, const std::vector<T>& values) {
    const size_t at = bytes.size();
    bytes.resize(at + values.size() * sizeof(T));
    std::memcpy(bytes.data() + at, values.data(), values.size() * sizeof(T));
    while (bytes.size() % 4) bytes.push_back(0);
}

// Writes j (its "buffers" as given) and bin as a GLB.
void writeGlbWithBuffers(const fs::path& path, const json& j, const std::vector<uint8_t>& bin) {
    std::string text = j.dump();
    while (text.size() % 4) text += ' ';
    std::vector<uint8_t> body = bin;
    while (body.size() % 4) body.push_back(0);
    std::vector<uint8_t> out;
    auto u32 = [&](uint32_t v) {
        for (int i = 0; i < 4; ++i) out.push_back(uint8_t(v >> (8 * i)));
    };
    out.insert(out.end(), {'g', 'l', 'T', 'F'});
    u32(2);
    u32(uint32_t(12 + 8 + text.size() + 8 + body.size()));
    u32(uint32_t(text.size()));
    u32(0x4E4F534A);  // JSON
    out.insert(out.end(), text.begin(), text.end());
    u32(uint32_t(body.size()));
    u32(0x004E4942);  // BIN
    out.insert(out.end(), body.begin(), body.end());
    ghost::writeBinaryFileAtomic(path, out.data(), out.size());
}

void writeGlb(const fs::path& path, json j, const std::vector<uint8_t>& bin) {
    j["buffers"] = json::array({{{"byteLength", bin.size()}}});
    writeGlbWithBuffers(path, j, bin);
}

void writeEmbeddedGltf(const fs::path& path, json j, const std::vector<uint8_t>& bin) {
    j["buffers"] = json::array(
        {{{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + base64(bin)}}});
    ghost::writeTextFile(path, j.dump(1));
}

// The quad as gltfpack -cc writes it: EXT_meshopt_compression streams in the GLB chunk (uint16 positions under
// KHR_mesh_quantization, octahedral 8-bit normals, TRIANGLES indices) and an empty fallback buffer.
void writeMeshoptSeed(const fs::path& path) {
    const std::vector<uint16_t> pos = {0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 1, 1, 0, 0};  // 4 x (xyz + pad)
    std::vector<float> n4 = {0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0};
    std::vector<int8_t> nrm(16);
    meshopt_encodeFilterOct(nrm.data(), 4, 4, 8, n4.data());
    const std::vector<uint16_t> idx = {0, 1, 2, 2, 1, 3};
    std::vector<uint8_t> bin;
    json views = json::array();
    size_t fallback = 0;
    auto add = [&](const void* raw, size_t count, size_t stride, const char* mode, const char* filter) {
        std::vector<uint8_t> enc;
        if (std::string(mode) == "ATTRIBUTES") {
            enc.resize(meshopt_encodeVertexBufferBound(count, stride));
            enc.resize(meshopt_encodeVertexBuffer(enc.data(), enc.size(), raw, count, stride));
        } else {
            enc.resize(meshopt_encodeIndexBufferBound(count, 4));
            enc.resize(meshopt_encodeIndexBuffer(enc.data(), enc.size(), static_cast<const uint16_t*>(raw), count));
        }
        while (bin.size() % 4) bin.push_back(0);
        json ext = {{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", enc.size()}, {"byteStride", stride},
                    {"count", count}, {"mode", mode}};
        if (filter) ext["filter"] = filter;
        bin.insert(bin.end(), enc.begin(), enc.end());
        json v = {{"buffer", 1}, {"byteOffset", fallback}, {"byteLength", count * stride},
                  {"extensions", {{"EXT_meshopt_compression", ext}}}};
        if (std::string(mode) == "ATTRIBUTES") v["byteStride"] = stride;
        fallback += (count * stride + 3) & ~size_t(3);
        views.push_back(v);
    };
    add(pos.data(), 4, 8, "ATTRIBUTES", nullptr);
    add(nrm.data(), 4, 4, "ATTRIBUTES", "OCTAHEDRAL");
    add(idx.data(), 6, 2, "TRIANGLES", nullptr);
    json j = {
        {"asset", {{"version", "2.0"}}},
        {"extensionsUsed", {"EXT_meshopt_compression", "KHR_mesh_quantization"}},
        {"extensionsRequired", {"EXT_meshopt_compression", "KHR_mesh_quantization"}},
        {"scene", 0},
        {"scenes", {{{"nodes", {0}}}}},
        {"nodes", {{{"mesh", 0}, {"scale", {0.5, 0.5, 0.5}}}}},
        {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}}}, {"indices", 2}}}}}}},
        {"accessors",
         {{{"bufferView", 0}, {"componentType", 5123}, {"count", 4}, {"type", "VEC3"}, {"min", {0, 0, 0}}, {"max", {1, 1, 0}}},
          {{"bufferView", 1}, {"componentType", 5120}, {"normalized", true}, {"count", 4}, {"type", "VEC3"}},
          {{"bufferView", 2}, {"componentType", 5123}, {"count", 6}, {"type", "SCALAR"}}}},
        {"bufferViews", views},
    };
    // The chunk, and the empty fallback the views nominally point into.
    j["buffers"] = json::array({{{"byteLength", bin.size()}},
                                {{"byteLength", fallback}, {"extensions", {{"EXT_meshopt_compression", {{"fallback", true}}}}}}});
    writeGlbWithBuffers(path, j, bin);
}

void writeGltfSeeds(const fs::path& dir, const fs::path& shared) {
    std::vector<uint8_t> bin;
    append(bin, std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0});  // 4 positions, offset 0
    append(bin, std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1});  // normals, offset 48
    append(bin, std::vector<float>{0, 0, 1, 0, 0, 1, 1, 1});              // uvs, offset 96
    append(bin, std::vector<uint16_t>{0, 1, 2, 2, 1, 3});                 // indices, offset 128
    json j = {
        {"asset", {{"version", "2.0"}}},
        {"extensionsUsed", {"KHR_materials_emissive_strength"}},
        {"scene", 0},
        {"scenes", {{{"nodes", {0}}}}},
        {"nodes",
         {{{"children", {1, 2}}, {"translation", {1, 2, 3}}, {"rotation", {0, 0.7071068, 0, 0.7071068}}, {"scale", {2, 2, 2}}},
          {{"mesh", 0}},
          {{"mesh", 0}, {"matrix", {-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 5, 1}}}}},
        {"meshes",
         {{{"primitives",
            {{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}, {"TEXCOORD_0", 2}}}, {"indices", 3}, {"material", 0}},
             {{"attributes", {{"POSITION", 0}}}, {"mode", 4}}}}}}},
        {"materials",
         {{{"pbrMetallicRoughness", {{"baseColorFactor", {0.8, 0.2, 0.1, 1}}, {"metallicFactor", 0}, {"roughnessFactor", 0.5}}},
           {"emissiveFactor", {1, 1, 0.5}},
           {"doubleSided", true},
           {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 4}}}}}}}},
        {"accessors",
         {{{"bufferView", 0}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}, {"min", {0, 0, 0}}, {"max", {1, 1, 0}}},
          {{"bufferView", 1}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}},
          {{"bufferView", 2}, {"componentType", 5126}, {"count", 4}, {"type", "VEC2"}},
          {{"bufferView", 3}, {"componentType", 5123}, {"count", 6}, {"type", "SCALAR"}}}},
        {"bufferViews",
         {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 48}},
          {{"buffer", 0}, {"byteOffset", 48}, {"byteLength", 48}},
          {{"buffer", 0}, {"byteOffset", 96}, {"byteLength", 32}},
          {{"buffer", 0}, {"byteOffset", 128}, {"byteLength", 12}}}},
    };
    writeEmbeddedGltf(dir / "quad.gltf", j, bin);
    writeGlb(dir / "quad.glb", j, bin);
    writeMeshoptSeed(dir / "quad_meshopt.glb");

    // The shared Cornell box, its external .bin folded in.
    const fs::path box = shared / "gltf/cornell_box_007renderer/cornell_box.gltf";
    if (!shared.empty() && fs::exists(box)) {
        json b = json::parse(ghost::readTextFile(box));
        const std::string uri = b["buffers"][0]["uri"].get<std::string>();
        const std::vector<uint8_t> data = ghost::readBinaryFile(box.parent_path() / uri);
        writeEmbeddedGltf(dir / "cornell_box_embedded.gltf", b, data);
        writeGlb(dir / "cornell_box.glb", b, data);
    }
}

// ---- EXR ----

void writeExrSeed(const fs::path& path, Imf::Compression compression, Imf::PixelType type, bool tiled,
                  const std::vector<std::string>& channels, int xOffset = 0) {
    const int w = 8, h = 4;
    const Imath::Box2i display({0, 0}, {w - 1, h - 1});
    const Imath::Box2i data({xOffset, 0}, {xOffset + w - 1, h - 1});
    Imf::Header header(display, data);
    header.compression() = compression;
    std::vector<float> floats(size_t(w) * h * channels.size());
    std::vector<Imath::half> halves(floats.size());
    for (size_t i = 0; i < floats.size(); ++i) floats[i] = halves[i] = float(i % 17) * 0.25f - 0.5f;
    Imf::FrameBuffer fb;
    const size_t elem = type == Imf::HALF ? sizeof(Imath::half) : sizeof(float);
    for (size_t c = 0; c < channels.size(); ++c) {
        header.channels().insert(channels[c], Imf::Channel(type));
        char* base = type == Imf::HALF ? reinterpret_cast<char*>(halves.data() + c * w * h)
                                       : reinterpret_cast<char*>(floats.data() + c * w * h);
        base -= ptrdiff_t(xOffset) * ptrdiff_t(elem);
        fb.insert(channels[c], Imf::Slice(type, base, elem, elem * w));
    }
    if (tiled) {
        header.setTileDescription(Imf::TileDescription(4, 4, Imf::ONE_LEVEL));
        Imf::TiledOutputFile out(path.c_str(), header);
        out.setFrameBuffer(fb);
        out.writeTiles(0, out.numXTiles() - 1, 0, out.numYTiles() - 1);
    } else {
        Imf::OutputFile out(path.c_str(), header);
        out.setFrameBuffer(fb);
        out.writePixels(h);
    }
}

void writeExrSeeds(const fs::path& dir) {
    const std::vector<std::pair<Imf::Compression, const char*>> compressions = {
        {Imf::NO_COMPRESSION, "none"}, {Imf::RLE_COMPRESSION, "rle"},     {Imf::ZIPS_COMPRESSION, "zips"},
        {Imf::ZIP_COMPRESSION, "zip"}, {Imf::PIZ_COMPRESSION, "piz"},     {Imf::PXR24_COMPRESSION, "pxr24"},
        {Imf::B44_COMPRESSION, "b44"}, {Imf::B44A_COMPRESSION, "b44a"},   {Imf::DWAA_COMPRESSION, "dwaa"},
        {Imf::DWAB_COMPRESSION, "dwab"}};
    const std::vector<std::string> rgba = {"R", "G", "B", "A"};
    for (const auto& [c, name] : compressions) {
        writeExrSeed(dir / (std::string("half_") + name + ".exr"), c, Imf::HALF, false, rgba);
        if (c != Imf::B44_COMPRESSION && c != Imf::B44A_COMPRESSION)  // B44 stores float channels uncompressed
            writeExrSeed(dir / (std::string("float_") + name + ".exr"), c, Imf::FLOAT, false, {"R", "G", "B"});
    }
    writeExrSeed(dir / "tiled_zip.exr", Imf::ZIP_COMPRESSION, Imf::HALF, true, rgba);
    writeExrSeed(dir / "tiled_piz.exr", Imf::PIZ_COMPRESSION, Imf::FLOAT, true, {"R", "G", "B"});
    writeExrSeed(dir / "offset_window.exr", Imf::NO_COMPRESSION, Imf::HALF, false, rgba, 3);
    writeExrSeed(dir / "luminance.exr", Imf::ZIP_COMPRESSION, Imf::HALF, false, {"Y"});
    ghost::Image a(8, 4, 0.5f), b(8, 4, 2.f);
    ghost::writeExr(dir / "layers.exr", {{"", &a}, {"diffuse", &b}}, ghost::ExrPixelType::Half);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::cerr << "usage: ghost-fuzz-seeds OUT [SHARED_ASSETS]\n";
        return 2;
    }
    try {
        const fs::path out = argv[1], shared = argc > 2 ? argv[2] : "";
        for (const char* sub : {"vdb", "gltf", "exr"}) fs::create_directories(out / sub);
        writeVdbSeeds(out / "vdb");
        writeGltfSeeds(out / "gltf", shared);
        writeExrSeeds(out / "exr");
    } catch (const std::exception& e) {
        std::cerr << "ghost-fuzz-seeds: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
