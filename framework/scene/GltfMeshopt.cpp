#include "scene/GltfMeshopt.h"

#include <meshoptimizer.h>

#include <algorithm>
#include <cstring>

#include "core/Error.h"
#include "core/File.h"
#include "core/JsonReader.h"

namespace ghost {

namespace fs = std::filesystem;

namespace {

constexpr uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr uint32_t kChunkJson = 0x4E4F534A;  // "JSON"
constexpr uint32_t kChunkBin = 0x004E4942;   // "BIN\0"
constexpr const char* kExt = "EXT_meshopt_compression";
// A decoded view larger than this is refused (a damaged count or stride would otherwise ask for terabytes).
constexpr uint64_t kMaxDecodedBytes = uint64_t(1) << 31;

uint32_t readU32(const std::string& bytes, size_t at) {
    uint32_t v;
    std::memcpy(&v, bytes.data() + at, 4);
    return v;
}

// A non-negative integer member of `object` (or `fallback` when absent), named by its key path in messages.
uint64_t uintAt(const nlohmann::json& object, const char* key, const std::string& path, const std::string& where,
                int64_t fallback = -1) {
    if (!object.contains(key)) {
        if (fallback < 0) fail(where, ": ", path, ".", key, ": missing (expected a non-negative integer)");
        return uint64_t(fallback);
    }
    const auto& v = object[key];
    if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<int64_t>() >= 0))
        fail(where, ": ", path, ".", key, ": expected a non-negative integer, got ", v.dump());
    return v.get<uint64_t>();
}

std::vector<uint8_t> decodeBase64(const std::string& text, size_t begin, const std::string& what) {
    auto value = [](char c) -> int {
        if (c >= 'A' && c <= 'Z') return c - 'A';
        if (c >= 'a' && c <= 'z') return c - 'a' + 26;
        if (c >= '0' && c <= '9') return c - '0' + 52;
        if (c == '+' || c == '-') return 62;
        if (c == '/' || c == '_') return 63;
        return -1;
    };
    std::vector<uint8_t> out;
    uint32_t acc = 0;
    int bits = 0;
    for (size_t i = begin; i < text.size() && text[i] != '='; ++i) {
        const int v = value(text[i]);
        if (v < 0) fail(what, ": not valid base64 (character ", i - begin, ")");
        acc = (acc << 6) | uint32_t(v);
        bits += 6;
        if (bits >= 8) {
            bits -= 8;
            out.push_back(uint8_t(acc >> bits));
        }
    }
    return out;
}

// The bytes of buffers[index]: the GLB's binary chunk, a data: URI or a file beside the glTF.
std::vector<uint8_t> bufferData(const GltfSource& source, size_t index, const fs::path& baseDir, const std::string& where) {
    const auto& buffers = source.json["buffers"];
    if (index >= buffers.size()) fail(where, ": buffer ", index, " does not exist (", buffers.size(), " buffers)");
    const auto& b = buffers[index];
    const std::string path = "buffers[" + std::to_string(index) + "]";
    const uint64_t length = uintAt(b, "byteLength", path, where);
    std::vector<uint8_t> data;
    if (!b.contains("uri")) {
        if (!source.glb || index != 0) fail(where, ": ", path, " has no uri and is not the GLB's binary chunk");
        data = source.bin;
    } else {
        if (!b["uri"].is_string()) fail(where, ": ", path, ".uri: expected a string");
        const std::string uri = b["uri"].get<std::string>();
        if (uri.rfind("data:", 0) == 0) {
            const size_t comma = uri.find(";base64,");
            if (comma == std::string::npos) fail(where, ": ", path, ".uri: expected a base64 data URI");
            data = decodeBase64(uri, comma + 8, where + ": " + path + ".uri");
        } else {
            const fs::path file = baseDir / uri;
            if (!fs::exists(file))
                fail(where, ": ", path, " refers to '", uri, "', which is missing (looked for '", file.string(), "')");
            const std::string bytes = readTextFile(file);
            data.assign(bytes.begin(), bytes.end());
        }
    }
    if (data.size() < length)
        fail(where, ": ", path, ": byteLength is ", length, " but the data holds ", data.size(), " bytes");
    data.resize(length);
    return data;
}

bool isFallback(const nlohmann::json& buffer) {
    if (!buffer.is_object() || !buffer.contains("extensions") || !buffer["extensions"].is_object()) return false;
    const auto& e = buffer["extensions"];
    return e.contains(kExt) && e[kExt].is_object() && e[kExt].value("fallback", false) == true;
}

// Decodes one compressed buffer view (its EXT_meshopt_compression object `ext`) from `src`.
std::vector<uint8_t> decodeView(const nlohmann::json& ext, const std::vector<uint8_t>& src, const std::string& path,
                                const std::string& where) {
    const uint64_t count = uintAt(ext, "count", path, where), stride = uintAt(ext, "byteStride", path, where);
    const std::string mode = ext.contains("mode") && ext["mode"].is_string() ? ext["mode"].get<std::string>() : "";
    const std::string filter = ext.contains("filter") ? (ext["filter"].is_string() ? ext["filter"].get<std::string>() : "?")
                                                      : "NONE";
    if (stride == 0 || count * stride > kMaxDecodedBytes || count > kMaxDecodedBytes)
        fail(where, ": ", path, ": count ", count, " x byteStride ", stride, " is not a decodable size (expected a "
             "positive stride and at most ", kMaxDecodedBytes >> 20, " MiB)");
    std::vector<uint8_t> out(size_t(count * stride));
    int rc = 0;
    if (mode == "ATTRIBUTES") {
        if (stride % 4 != 0 || stride > 256)
            fail(where, ": ", path, ".byteStride: ", stride, " (ATTRIBUTES expects a multiple of 4, at most 256)");
        rc = meshopt_decodeVertexBuffer(out.data(), size_t(count), size_t(stride), src.data(), src.size());
    } else if (mode == "TRIANGLES" || mode == "INDICES") {
        if (stride != 2 && stride != 4) fail(where, ": ", path, ".byteStride: ", stride, " (", mode, " expects 2 or 4)");
        if (mode == "TRIANGLES" && count % 3 != 0)
            fail(where, ": ", path, ".count: ", count, " (TRIANGLES expects a multiple of 3)");
        rc = mode == "TRIANGLES"
                 ? meshopt_decodeIndexBuffer(out.data(), size_t(count), size_t(stride), src.data(), src.size())
                 : meshopt_decodeIndexSequence(out.data(), size_t(count), size_t(stride), src.data(), src.size());
    } else {
        fail(where, ": ", path, ".mode: '", mode, "' (expected ATTRIBUTES, TRIANGLES or INDICES)");
    }
    if (rc != 0)
        fail(where, ": ", path, ": the compressed data does not decode (meshoptimizer error ", rc, "; mode ", mode,
             ", count ", count, ", byteStride ", stride, ", ", src.size(), " bytes)");
    if (filter == "NONE") return out;
    if (mode != "ATTRIBUTES") fail(where, ": ", path, ".filter: '", filter, "' applies to ATTRIBUTES only");
    if (filter == "OCTAHEDRAL") {
        if (stride != 4 && stride != 8) fail(where, ": ", path, ": OCTAHEDRAL expects byteStride 4 or 8, got ", stride);
        meshopt_decodeFilterOct(out.data(), size_t(count), size_t(stride));
    } else if (filter == "QUATERNION") {
        if (stride != 8) fail(where, ": ", path, ": QUATERNION expects byteStride 8, got ", stride);
        meshopt_decodeFilterQuat(out.data(), size_t(count), size_t(stride));
    } else if (filter == "EXPONENTIAL") {
        meshopt_decodeFilterExp(out.data(), size_t(count), size_t(stride));
    } else {
        fail(where, ": ", path, ".filter: '", filter, "' (expected NONE, OCTAHEDRAL, QUATERNION or EXPONENTIAL)");
    }
    return out;
}

void eraseName(nlohmann::json& j, const char* list, const std::string& name) {
    if (!j.contains(list) || !j[list].is_array()) return;
    auto& a = j[list];
    a.erase(std::remove(a.begin(), a.end(), nlohmann::json(name)), a.end());
    if (a.empty()) j.erase(list);
}

}  // namespace

GltfSource readGltfSource(const fs::path& path, bool glb, const std::string& where) {
    GltfSource s;
    s.glb = glb;
    s.bytes = readTextFile(path);
    const std::string& bytes = s.bytes;
    if (!glb) {
        s.json = parseJsonText(bytes, where);
        return s;
    }
    if (bytes.size() < 20 || readU32(bytes, 0) != kGlbMagic)
        fail(where, ": not a GLB file (expected the magic 'glTF' and a 12-byte header)");
    if (readU32(bytes, 4) != 2) fail(where, ": GLB version ", readU32(bytes, 4), " (expected 2)");
    const uint64_t total = std::min<uint64_t>(readU32(bytes, 8), bytes.size());
    uint64_t at = 12;
    bool haveJson = false;
    while (at + 8 <= total) {
        const uint64_t length = readU32(bytes, size_t(at)), type = readU32(bytes, size_t(at + 4));
        if (at + 8 + length > total)
            fail(where, ": GLB chunk at byte ", at, " has length ", length, ", past the end of the file (", total, " bytes)");
        if (!haveJson) {
            if (type != kChunkJson) fail(where, ": the first GLB chunk is not JSON");
            s.json = parseJsonText(bytes.substr(size_t(at + 8), size_t(length)), where);
            haveJson = true;
        } else if (type == kChunkBin && s.bin.empty()) {
            s.bin.assign(bytes.begin() + std::ptrdiff_t(at + 8), bytes.begin() + std::ptrdiff_t(at + 8 + length));
        }
        at += 8 + ((length + 3) & ~uint64_t(3));
    }
    if (!haveJson) fail(where, ": GLB has no JSON chunk");
    return s;
}

bool usesMeshoptCompression(const nlohmann::json& json) {
    if (!json.is_object()) return false;
    for (const char* list : {"extensionsUsed", "extensionsRequired"})
        if (json.contains(list) && json[list].is_array())
            for (const auto& e : json[list])
                if (e == kExt) return true;
    return false;
}

std::vector<uint8_t> decodeMeshoptToGlb(const GltfSource& source, const fs::path& baseDir, const std::string& where) {
    nlohmann::json j = source.json;
    if (!j.contains("bufferViews") || !j["bufferViews"].is_array() || !j.contains("buffers") || !j["buffers"].is_array())
        return writeGlb(j, source.bin);
    auto& buffers = j["buffers"];
    std::vector<std::vector<uint8_t>> data(buffers.size());
    std::vector<bool> loaded(buffers.size(), false);
    auto dataOf = [&](uint64_t index) -> const std::vector<uint8_t>& {
        if (index >= buffers.size()) fail(where, ": buffer ", index, " does not exist (", buffers.size(), " buffers)");
        if (isFallback(buffers[size_t(index)]))
            fail(where, ": buffer view reads buffers[", index, "], the fallback of ", kExt, ", which holds no data");
        if (!loaded[size_t(index)]) data[size_t(index)] = bufferData(source, size_t(index), baseDir, where);
        loaded[size_t(index)] = true;
        return data[size_t(index)];
    };

    std::vector<uint8_t> bin;
    auto& views = j["bufferViews"];
    for (size_t i = 0; i < views.size(); ++i) {
        auto& v = views[i];
        const std::string path = "bufferViews[" + std::to_string(i) + "]";
        if (!v.is_object()) fail(where, ": ", path, ": expected an object");
        std::vector<uint8_t> bytes;
        const bool compressed = v.contains("extensions") && v["extensions"].is_object() && v["extensions"].contains(kExt);
        if (compressed) {
            const auto& ext = v["extensions"][kExt];
            const std::string extPath = path + ".extensions." + kExt;
            if (!ext.is_object()) fail(where, ": ", extPath, ": expected an object");
            const auto& src = dataOf(uintAt(ext, "buffer", extPath, where));
            const uint64_t offset = uintAt(ext, "byteOffset", extPath, where, 0), length = uintAt(ext, "byteLength", extPath, where);
            if (offset + length > src.size())
                fail(where, ": ", extPath, ": bytes [", offset, ", ", offset + length, ") lie past the end of buffer ",
                     ext["buffer"].dump(), " (", src.size(), " bytes)");
            const std::vector<uint8_t> slice(src.begin() + std::ptrdiff_t(offset), src.begin() + std::ptrdiff_t(offset + length));
            bytes = decodeView(ext, slice, extPath, where);
            v["extensions"].erase(kExt);
            if (v["extensions"].empty()) v.erase("extensions");
        } else {
            const auto& src = dataOf(uintAt(v, "buffer", path, where));
            const uint64_t offset = uintAt(v, "byteOffset", path, where, 0), length = uintAt(v, "byteLength", path, where);
            if (offset + length > src.size())
                fail(where, ": ", path, ": bytes [", offset, ", ", offset + length, ") lie past the end of buffer ",
                     v["buffer"].dump(), " (", src.size(), " bytes)");
            bytes.assign(src.begin() + std::ptrdiff_t(offset), src.begin() + std::ptrdiff_t(offset + length));
        }
        while (bin.size() % 16 != 0) bin.push_back(0);  // keeps every element type aligned
        v["buffer"] = 0;
        v["byteOffset"] = bin.size();
        v["byteLength"] = bytes.size();
        bin.insert(bin.end(), bytes.begin(), bytes.end());
    }
    j["buffers"] = nlohmann::json::array({nlohmann::json{{"byteLength", bin.size()}}});
    eraseName(j, "extensionsUsed", kExt);
    eraseName(j, "extensionsRequired", kExt);
    return writeGlb(j, bin);
}

std::vector<uint8_t> writeGlb(const nlohmann::json& json, const std::vector<uint8_t>& bin) { return writeGlb(json.dump(), bin); }

std::vector<uint8_t> writeGlb(std::string text, const std::vector<uint8_t>& bin) {
    while (text.size() % 4 != 0) text.push_back(' ');
    std::vector<uint8_t> b = bin;
    while (b.size() % 4 != 0) b.push_back(0);
    std::vector<uint8_t> out;
    auto u32 = [&](uint32_t v) {
        uint8_t c[4];
        std::memcpy(c, &v, 4);
        out.insert(out.end(), c, c + 4);
    };
    const uint32_t total = uint32_t(12 + 8 + text.size() + (b.empty() ? 0 : 8 + b.size()));
    u32(kGlbMagic), u32(2), u32(total);
    u32(uint32_t(text.size())), u32(kChunkJson);
    out.insert(out.end(), text.begin(), text.end());
    if (!b.empty()) {
        u32(uint32_t(b.size())), u32(kChunkBin);
        out.insert(out.end(), b.begin(), b.end());
    }
    return out;
}

}  // namespace ghost
