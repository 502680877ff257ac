// VdbFile: reads OpenVDB files (file versions 222-224 and whatever else libopenvdb reads; half or float
// storage) and turns named scalar grids into NanoGrids, optionally building a MajorantGrid from one of them.
// OpenVDB stays inside VdbFile.cpp. Errors name the file and grid: a missing grid lists the grids the file has,
// a vector grid where a scalar is expected says so, a NanoVDB buffer over the storage-buffer limit names it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "scene/MajorantGrid.h"
#include "scene/Math.h"
#include "scene/NanoGrid.h"

namespace ghost {

struct VdbGridInfo {
    std::string name;
    std::string valueType;  // OpenVDB's name: "float", "double", "vec3s", ...
    std::string gridClass;  // "fog volume", "level set", "unknown", ...
    bool savedAsHalf = false;
    bool scalar = false;    // float or double values
};

struct VdbFileInfo {
    uint32_t fileVersion = 0;
    std::vector<VdbGridInfo> grids;
    std::string gridNames() const;  // "density, temperature"
};

// Lists the grids of a file from its metadata (fast; no voxel data is read).
VdbFileInfo readVdbFileInfo(const std::filesystem::path& path);

struct VdbLoadOptions {
    // Largest NanoVDB buffer allowed (the device's maxStorageBufferRange; lavapipe: 128 MiB).
    uint64_t maxGridBytes = uint64_t(128) << 20;
    // Grid to build the majorant from ("" = none) and its brick size in voxels.
    std::string majorantGrid;
    uint32_t majorantBrickSize = 4;
    bool occupancyBits = true;  // the majorant keeps its occupancy bits (MajorantGrid.h)
    // Prefixes error messages ("scene 'x': volume 'cloud'"); the file and grid are always named after it.
    std::string context;
};

struct VdbLoadResult {
    std::vector<NanoGrid> grids;  // in the order asked for
    std::optional<MajorantGrid> majorant;
    double readSeconds = 0, convertSeconds = 0, majorantSeconds = 0;
};

// Reads the named grids (each must exist and be scalar) and converts each to a NanoVDB float grid.
VdbLoadResult loadVdbGrids(const std::filesystem::path& path, const std::vector<std::string>& gridNames,
                           const VdbLoadOptions& options = {});

}  // namespace ghost
