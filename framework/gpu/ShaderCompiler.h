// ShaderCompiler: GLSL compute shaders -> SPIR-V at run time with the glslang library.
// - `#include "x.glsl"` resolves against the including file's folder, then the search paths (shaders/ first);
//   `#include <x.glsl>` against the search paths only.
// - Host `#define`s go in through the preamble, so line numbers in messages stay the file's own.
// - spirv-tools' performance passes run on the result (lavapipe's pipeline creation drops from ~20 s to ~0.1 s).
// - An on-disk cache keyed by the compiler versions, the main file, the defines and the search paths holds the
//   SPIR-V together with the content hash of every file the compile read; a hit requires all of them unchanged.
// - Errors throw ShaderCompileError with one "file:line: message" per diagnostic.
#pragma once

#include <cstdint>
#include <filesystem>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "core/Error.h"

namespace ghost::gpu {

struct ShaderDefine {
    std::string name;
    std::string value;  // "" defines the name with no value
};

struct ShaderSource {
    std::filesystem::path file;
    std::vector<ShaderDefine> defines;
    std::vector<std::filesystem::path> includeDirs;  // searched after the file's own folder, before the defaults
    bool optimize = true;
};

struct ShaderDiagnostic {
    std::string file;
    int line = 0;
    std::string message;
    bool isError = true;
};

class ShaderCompileError : public Error {
public:
    ShaderCompileError(const std::string& what, std::vector<ShaderDiagnostic> diagnostics)
        : Error(what), mDiagnostics(std::move(diagnostics)) {}
    const std::vector<ShaderDiagnostic>& diagnostics() const { return mDiagnostics; }

private:
    std::vector<ShaderDiagnostic> mDiagnostics;
};

struct CompiledShader {
    std::vector<uint32_t> spirv;         // what the pipeline runs (optimized unless optimize = false)
    std::vector<uint32_t> spirvReflect;  // unoptimized: every declared binding, with names, for reflection
    std::vector<std::filesystem::path> dependencies;  // the main file and every include it read
    bool cacheHit = false;
    double compileMs = 0.0;   // glslang front end and SPIR-V generation (0 on a cache hit)
    double optimizeMs = 0.0;  // spirv-tools passes (0 on a cache hit)
};

struct ShaderCompilerStats {
    uint64_t compiles = 0;     // glslang runs
    uint64_t cacheHits = 0;
    uint64_t cacheMisses = 0;  // lookups that had to compile (includes a cache disabled)
    uint64_t failures = 0;
};

class ShaderCompiler {
public:
    // <source>/shaders, then the folder that holds nanovdb/PNanoVDB.h when the build found one (CMake's
    // GHOST_NANOVDB_INCLUDE_DIR), so shaders/volume/NanoVDB.glsl can include NanoVDB's GLSL header.
    static std::vector<std::filesystem::path> defaultSearchPaths();
    // cacheDir "" disables the disk cache.
    explicit ShaderCompiler(std::filesystem::path cacheDir = GHOST_SHADER_CACHE_DIR,
                            std::vector<std::filesystem::path> searchPaths = defaultSearchPaths());
    CompiledShader compile(const ShaderSource& source);

    const ShaderCompilerStats& stats() const { return mStats; }
    // Defines added to every compile (after the source's own) and to its cache key: what the device supports,
    // e.g. GHOST_DYNAMIC_BUFFER_INDEXING (Device sets them once, before any compile).
    void setDeviceDefines(std::vector<ShaderDefine> defines) { mDeviceDefines = std::move(defines); }
    void addDeviceDefine(ShaderDefine define) { mDeviceDefines.push_back(std::move(define)); }
    const std::vector<ShaderDefine>& deviceDefines() const { return mDeviceDefines; }
    void setCacheDir(std::filesystem::path dir) { mCacheDir = std::move(dir); }
    const std::filesystem::path& cacheDir() const { return mCacheDir; }
    // glslang and spirv-tools versions plus the cache format, as keyed.
    static std::string versionString();

private:
    bool loadCached(const std::filesystem::path& file, uint64_t key, CompiledShader& out) const;
    void storeCached(const std::filesystem::path& file, uint64_t key, const CompiledShader& shader) const;
    CompiledShader compileUncached(const ShaderSource& source);

    std::filesystem::path mCacheDir;
    std::vector<std::filesystem::path> mSearchPaths;
    std::vector<ShaderDefine> mDeviceDefines;
    ShaderCompilerStats mStats;
    std::mutex mMutex;
};

}  // namespace ghost::gpu
