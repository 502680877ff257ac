// VdbFile: OpenVDB reading, NanoVDB conversion and majorant building (the only file that includes OpenVDB).
#include "scene/VdbFile.h"

#include <openvdb/io/Archive.h>
#include <openvdb/openvdb.h>
#include <nanovdb/util/OpenToNanoVDB.h>

#include <chrono>
#include <fstream>
#include <mutex>

#include "core/Error.h"

namespace ghost {

namespace fs = std::filesystem;

namespace {

void initializeOpenVdb() {
    static std::once_flag once;
    std::call_once(once, [] { openvdb::initialize(); });
}

double secondsSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string prefix(const VdbLoadOptions& o) { return o.context.empty() ? "" : o.context + ": "; }

// Archive::readHeader is protected; this reads a file's header through it.
struct HeaderReader : openvdb::io::Archive {
    bool read(std::istream& in) { return readHeader(in); }
};

// OpenVDB reads a grid's voxels with unchecked stream reads: a file cut inside an uncompressed (or zip) grid loads
// with exit 0 and whatever part was there. Each grid's descriptor says where its data ends; a file shorter than
// that is refused, naming the grid. (Files without grid offsets, older than version 212, are not checked.)
void checkGridsComplete(const fs::path& path, const std::string& pre) {
    std::ifstream in(path, std::ios::binary);
    std::error_code ec;
    const auto size = int64_t(fs::file_size(path, ec));
    if (!in || ec) fail(pre, "VDB '", path.string(), "': cannot open: ", ec ? ec.message() : "unreadable");
    HeaderReader header;
    int32_t count = 0;
    try {
        // No grid offsets, or a version the open that follows refuses.
        if (!header.read(in) || header.fileVersion() > openvdb::OPENVDB_FILE_VERSION) return;
        openvdb::io::setVersion(in, header.libraryVersion(), header.fileVersion());
        openvdb::MetaMap().readMeta(in);
        in.read(reinterpret_cast<char*>(&count), sizeof(count));
    } catch (const std::exception&) {
        return;  // damaged headers are reported by the open that follows
    }
    if (!in || count < 0) return;
    for (int32_t i = 0; i < count; ++i) {
        openvdb::io::GridDescriptor gd;
        try {
            gd.read(in);
        } catch (const std::exception&) {
            if (in) return;  // not for want of bytes (e.g. an unknown grid type): the open that follows reports it
        }
        if (!in)
            fail(pre, "VDB '", path.string(), "': the file ends at byte ", size, ", inside the description of grid ",
                 i + 1, " of ", count, ": truncated");
        if (gd.getEndPos() > size)
            fail(pre, "grid '", gd.gridName(), "' in '", path.string(), "': the file ends at byte ", size,
                 ", before the end of the grid's data at byte ", gd.getEndPos(), ": the file is truncated");
        in.seekg(gd.getEndPos());
    }
}

// Opens a file, turning OpenVDB's exceptions (bad magic, truncated header, unknown version) into a message.
void openFile(openvdb::io::File& file, const fs::path& path, const std::string& pre) {
    if (!fs::exists(path)) fail(pre, "VDB '", path.string(), "': file not found");
    if (!fs::is_regular_file(path)) fail(pre, "VDB '", path.string(), "': not a regular file");
    checkGridsComplete(path, pre);
    try {
        file.open(/*delayLoad=*/false);
    } catch (const std::exception& e) {
        fail(pre, "VDB '", path.string(), "': not a readable OpenVDB file (", e.what(), ")");
    }
    // The magic number followed by junk opens with a nonsense version and no grids (OpenVDB only warns): say so,
    // rather than "grid not found (grids: none)".
    if (file.fileVersion() > openvdb::OPENVDB_FILE_VERSION)
        fail(pre, "VDB '", path.string(), "': not a readable OpenVDB file (its header gives file format version ",
             file.fileVersion(), "; this OpenVDB reads versions up to ", openvdb::OPENVDB_FILE_VERSION,
             ": the file is damaged or not a VDB file)");
}

std::vector<std::string> gridNamesOf(openvdb::io::File& file) {
    std::vector<std::string> names;
    for (auto it = file.beginName(); it != file.endName(); ++it) names.push_back(it.gridName());
    return names;
}

std::string joined(const std::vector<std::string>& names) {
    std::string s;
    for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
    return s.empty() ? "none" : s;
}

// The float grid to convert: float grids as they are (half storage is widened on read), doubles narrowed.
openvdb::FloatGrid::Ptr asFloatGrid(const openvdb::GridBase::Ptr& base, const std::string& what) {
    if (auto f = openvdb::gridPtrCast<openvdb::FloatGrid>(base)) return f;
    if (auto d = openvdb::gridPtrCast<openvdb::DoubleGrid>(base)) {
        auto f = openvdb::FloatGrid::create(float(d->background()));
        f->setTree(std::make_shared<openvdb::FloatTree>(d->tree(), float(d->background()), openvdb::TopologyCopy()));
        // TopologyCopy keeps only the topology; copy the values over it.
        auto acc = f->getAccessor();
        for (auto it = d->cbeginValueOn(); it; ++it) {
            if (it.isVoxelValue()) acc.setValue(it.getCoord(), float(*it));
            else f->tree().fill(it.getBoundingBox(), float(*it), true);
        }
        f->setTransform(d->transform().copy());
        f->setName(d->getName());
        return f;
    }
    fail(what, " holds ", base->valueType(), " values; expected a scalar grid (float or half)");
}

MajorantGrid buildMajorant(const openvdb::FloatGrid& grid, uint32_t brickSize, bool occupancyBits) {
    const openvdb::CoordBBox box = grid.evalActiveVoxelBoundingBox();
    const float background = grid.background();
    MajorantGrid majorant({box.min().x(), box.min().y(), box.min().z()}, {box.max().x(), box.max().y(), box.max().z()},
                          brickSize, background, occupancyBits);
    // Every stored value counts, active or not (an inactive voxel still answers lookups with its value).
    for (auto it = grid.tree().cbeginValueAll(); it; ++it) {
        if (it.isVoxelValue()) {
            const openvdb::Coord c = it.getCoord();
            majorant.addValue({c.x(), c.y(), c.z()}, {c.x(), c.y(), c.z()}, *it);
        } else {
            const openvdb::CoordBBox t = it.getBoundingBox();
            majorant.addValue({t.min().x(), t.min().y(), t.min().z()}, {t.max().x(), t.max().y(), t.max().z()}, *it);
        }
    }
    majorant.finishOccupancy();
    return majorant;
}

}  // namespace

std::string VdbFileInfo::gridNames() const {
    std::vector<std::string> names;
    for (const auto& g : grids) names.push_back(g.name);
    return joined(names);
}

VdbFileInfo readVdbFileInfo(const fs::path& path) {
    initializeOpenVdb();
    openvdb::io::File file(path.string());
    openFile(file, path, "");
    VdbFileInfo info;
    info.fileVersion = file.fileVersion();
    try {
        const openvdb::GridPtrVecPtr metadata = file.readAllGridMetadata();  // keep alive while iterating
        for (const auto& g : *metadata) {
            VdbGridInfo gi;
            gi.name = g->getName();
            gi.valueType = g->valueType();
            gi.gridClass = openvdb::GridBase::gridClassToString(g->getGridClass());
            gi.savedAsHalf = g->saveFloatAsHalf();
            gi.scalar = g->isType<openvdb::FloatGrid>() || g->isType<openvdb::DoubleGrid>();
            info.grids.push_back(gi);
        }
    } catch (const std::exception& e) {
        fail("VDB '", path.string(), "': cannot read grid metadata (", e.what(), ")");
    }
    file.close();
    return info;
}

VdbLoadResult loadVdbGrids(const fs::path& path, const std::vector<std::string>& gridNames,
                           const VdbLoadOptions& options) {
    initializeOpenVdb();
    const std::string pre = prefix(options);
    openvdb::io::File file(path.string());
    openFile(file, path, pre);
    const std::vector<std::string> present = gridNamesOf(file);

    VdbLoadResult result;
    for (const std::string& name : gridNames) {
        const std::string what = pre + "grid '" + name + "' in '" + path.string() + "'";
        if (std::find(present.begin(), present.end(), name) == present.end())
            fail(pre, "grid '", name, "' not found in '", path.string(), "' (grids: ", joined(present), ")");

        // Read the voxels (a truncated or corrupt file fails here).
        auto t0 = std::chrono::steady_clock::now();
        openvdb::GridBase::Ptr base;
        try {
            base = file.readGrid(name);
        } catch (const std::exception& e) {
            fail(what, ": cannot read voxel data, the file may be truncated or corrupt (", e.what(), ")");
        }
        openvdb::FloatGrid::Ptr grid = asFloatGrid(base, what);
        if (!grid->transform().isLinear())
            fail(what, ": uses a non-linear (", grid->transform().mapType(), ") transform; expected an affine one");
        result.readSeconds += secondsSince(t0);

        // Convert to a NanoVDB float grid in one host buffer.
        t0 = std::chrono::steady_clock::now();
        auto handle = std::make_shared<nanovdb::GridHandle<nanovdb::HostBuffer>>(nanovdb::openToNanoVDB(*grid));
        result.convertSeconds += secondsSince(t0);
        if (handle->size() > options.maxGridBytes) {
            fail(what, ": needs ", double(handle->size()) / double(1 << 20),
                 " MiB as a NanoVDB grid, over the device's storage-buffer limit of ",
                 double(options.maxGridBytes) / double(1 << 20),
                 " MiB (maxStorageBufferRange); use a coarser or smaller grid");
        }
        const uint8_t* data = handle->data();
        const uint64_t size = handle->size();
        result.grids.emplace_back(name, std::shared_ptr<void>(handle, handle.get()), data, size);

        if (name == options.majorantGrid && grid->activeVoxelCount() > 0) {
            t0 = std::chrono::steady_clock::now();
            result.majorant = buildMajorant(*grid, options.majorantBrickSize, options.occupancyBits);
            result.majorantSeconds += secondsSince(t0);
        }
    }
    file.close();
    return result;
}

}  // namespace ghost
