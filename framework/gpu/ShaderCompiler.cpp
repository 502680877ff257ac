#include "gpu/ShaderCompiler.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>
#include <glslang/build_info.h>
#include <spirv-tools/libspirv.h>
#include <spirv-tools/optimizer.hpp>

#include <chrono>
#include <cstring>
#include <map>
#include <regex>
#include <sstream>

#include "core/ByteStream.h"
#include "core/File.h"
#include "core/Hash.h"
#include "core/Log.h"

namespace ghost::gpu {

namespace fs = std::filesystem;

namespace {

constexpr uint32_t kCacheMagic = 0x56505347;  // "GSPV"
constexpr uint32_t kCacheFormat = 2;  // 2: sealed with a content hash (ByteWriter::seal)

struct GlslangProcess {
    GlslangProcess() { glslang::InitializeProcess(); }
    ~GlslangProcess() { glslang::FinalizeProcess(); }
};

void ensureGlslang() { static GlslangProcess process; }

uint64_t hashFile(const fs::path& p) {
    std::string text = readTextFile(p);
    return Hasher().add(text).value();
}

fs::path canonicalOrSelf(const fs::path& p) {
    std::error_code ec;
    fs::path c = fs::weakly_canonical(p, ec);
    return ec ? p : c;
}

// "passes/PathTracer/PathTracer.comp" for a file of this source tree, the path itself otherwise.
std::string relativeToSource(const fs::path& file) {
    const std::string root = canonicalOrSelf(GHOST_SOURCE_DIR).string() + "/";
    const std::string s = file.string();
    return s.rfind(root, 0) == 0 ? s.substr(root.size()) : s;
}

// Resolves #include against the including file's folder (quoted form) and the search paths, recording every
// file it opens so the cache can check them.
class Includer : public glslang::TShader::Includer {
public:
    explicit Includer(std::vector<fs::path> searchPaths) : mSearchPaths(std::move(searchPaths)) {}

    IncludeResult* includeLocal(const char* header, const char* includer, size_t) override {
        fs::path dir = fs::path(includer).parent_path();
        if (auto r = tryOpen(dir / header)) return r;
        return includeSystem(header, includer, 0);
    }
    IncludeResult* includeSystem(const char* header, const char*, size_t) override {
        for (const auto& sp : mSearchPaths)
            if (auto r = tryOpen(sp / header)) return r;
        return nullptr;
    }
    void releaseInclude(IncludeResult* result) override {
        if (!result) return;
        delete static_cast<std::string*>(result->userData);
        delete result;
    }
    const std::vector<fs::path>& opened() const { return mOpened; }

private:
    IncludeResult* tryOpen(const fs::path& candidate) {
        std::error_code ec;
        if (!fs::is_regular_file(candidate, ec)) return nullptr;
        fs::path full = canonicalOrSelf(candidate);
        auto* text = new std::string(readTextFile(full));
        if (std::find(mOpened.begin(), mOpened.end(), full) == mOpened.end()) mOpened.push_back(full);
        return new IncludeResult(full.string(), text->data(), text->size(), text);
    }
    std::vector<fs::path> mSearchPaths;
    std::vector<fs::path> mOpened;
};

// glslang writes "ERROR: <file>:<line>: <message>"; turn each into a diagnostic.
std::vector<ShaderDiagnostic> parseLog(const std::string& log, const std::string& mainFile) {
    std::vector<ShaderDiagnostic> out;
    static const std::regex kLine(R"(^(ERROR|WARNING): (.*):(\d+): (.*)$)");
    std::istringstream in(log);
    std::string line;
    while (std::getline(in, line)) {
        std::smatch m;
        if (std::regex_match(line, m, kLine)) {
            out.push_back({m[2].str(), std::stoi(m[3].str()), m[4].str(), m[1].str() == "ERROR"});
        } else if (line.rfind("ERROR: ", 0) == 0 && line.find("compilation errors") == std::string::npos &&
                   line.find("No code generated") == std::string::npos) {
            out.push_back({mainFile, 0, line.substr(7), true});
        }
    }
    return out;
}

std::string formatDiagnostics(const std::vector<ShaderDiagnostic>& diags) {
    std::string s;
    for (const auto& d : diags) {
        if (!d.isError) continue;
        s += "\n  " + d.file + ":" + std::to_string(d.line) + ": " + d.message;
    }
    return s;
}

double msSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

std::vector<fs::path> ShaderCompiler::defaultSearchPaths() {
    std::vector<fs::path> paths{fs::path(GHOST_SOURCE_DIR) / "shaders"};
#ifdef GHOST_SHADER_EXTRA_INCLUDE_DIR
    paths.emplace_back(GHOST_SHADER_EXTRA_INCLUDE_DIR);
#endif
    return paths;
}

ShaderCompiler::ShaderCompiler(fs::path cacheDir, std::vector<fs::path> searchPaths)
    : mCacheDir(std::move(cacheDir)), mSearchPaths(std::move(searchPaths)) {}

std::string ShaderCompiler::versionString() {
    std::ostringstream os;
    os << "glslang " << GLSLANG_VERSION_MAJOR << "." << GLSLANG_VERSION_MINOR << "." << GLSLANG_VERSION_PATCH
       << GLSLANG_VERSION_FLAVOR << "; " << spvSoftwareVersionString() << "; cache format " << kCacheFormat;
    return os.str();
}

CompiledShader ShaderCompiler::compile(const ShaderSource& sourceIn) {
    std::lock_guard lock(mMutex);
    ShaderSource source = sourceIn;
    source.defines.insert(source.defines.end(), mDeviceDefines.begin(), mDeviceDefines.end());
    if (!fs::exists(source.file)) fail("shader '", source.file.string(), "': file not found");
    source.file = canonicalOrSelf(source.file);

    Hasher key;
    key.add(versionString()).add(source.file.string()).add(uint64_t(source.optimize));
    for (const auto& d : source.defines) key.add(d.name).add(d.value);
    for (const auto& p : source.includeDirs) key.add(p.string());
    for (const auto& p : mSearchPaths) key.add(p.string());
    const fs::path cacheFile = mCacheDir.empty() ? fs::path() : mCacheDir / (key.hex() + ".spvc");

    CompiledShader out;
    if (!cacheFile.empty() && loadCached(cacheFile, key.value(), out)) {
        mStats.cacheHits++;
        out.cacheHit = true;
        return out;
    }
    mStats.cacheMisses++;
    // A big kernel takes a while (the path tracer: tens of seconds on two cores); say why nothing else happens.
    if (!cacheFile.empty())
        log::info("compiling ", relativeToSource(source.file), " to SPIR-V (not in the shader cache yet; cached afterwards)...");
    try {
        out = compileUncached(source);
    } catch (...) {
        mStats.failures++;
        throw;
    }
    if (!cacheFile.empty()) {
        try {
            storeCached(cacheFile, key.value(), out);
        } catch (const Error& e) {
            log::warn("shader cache: ", e.what());  // a read-only cache slows us down but is not fatal
        }
    }
    return out;
}

CompiledShader ShaderCompiler::compileUncached(const ShaderSource& source) {
    ensureGlslang();
    auto t0 = std::chrono::steady_clock::now();
    const std::string text = readTextFile(source.file);
    const std::string name = source.file.string();

    std::string preamble = "#extension GL_GOOGLE_include_directive : require\n";
    for (const auto& d : source.defines) preamble += "#define " + d.name + (d.value.empty() ? "" : " " + d.value) + "\n";

    glslang::TShader shader(EShLangCompute);
    const char* strings[] = {text.c_str()};
    const int lengths[] = {int(text.size())};
    const char* names[] = {name.c_str()};
    shader.setStringsWithLengthsAndNames(strings, lengths, names, 1);
    shader.setPreamble(preamble.c_str());
    shader.setEntryPoint("main");
    shader.setEnvInput(glslang::EShSourceGlsl, EShLangCompute, glslang::EShClientVulkan, 100);
    shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_2);
    shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_5);

    std::vector<fs::path> search = source.includeDirs;
    search.insert(search.end(), mSearchPaths.begin(), mSearchPaths.end());
    Includer includer(search);
    const auto messages = static_cast<EShMessages>(EShMsgSpvRules | EShMsgVulkanRules);
    mStats.compiles++;
    if (!shader.parse(GetDefaultResources(), 460, false, messages, includer)) {
        auto diags = parseLog(shader.getInfoLog(), name);
        throw ShaderCompileError("shader '" + name + "' failed to compile:" + formatDiagnostics(diags), diags);
    }
    glslang::TProgram program;
    program.addShader(&shader);
    if (!program.link(messages)) {
        auto diags = parseLog(program.getInfoLog(), name);
        if (diags.empty()) diags.push_back({name, 0, program.getInfoLog(), true});
        throw ShaderCompileError("shader '" + name + "' failed to link:" + formatDiagnostics(diags), diags);
    }
    CompiledShader out;
    glslang::SpvOptions spvOptions;
    spvOptions.generateDebugInfo = false;
    spvOptions.disableOptimizer = true;
    spvOptions.validate = false;
    glslang::GlslangToSpv(*program.getIntermediate(EShLangCompute), out.spirvReflect, &spvOptions);
    out.compileMs = msSince(t0);

    if (source.optimize) {
        auto t1 = std::chrono::steady_clock::now();
        spvtools::Optimizer optimizer(SPV_ENV_VULKAN_1_2);
        std::string optimizerErrors;
        optimizer.SetMessageConsumer([&](spv_message_level_t level, const char*, const spv_position_t&, const char* m) {
            if (level <= SPV_MSG_ERROR) optimizerErrors += std::string("\n  ") + m;
        });
        optimizer.RegisterPerformancePasses();
        if (!optimizer.Run(out.spirvReflect.data(), out.spirvReflect.size(), &out.spirv))
            fail("shader '", name, "': the SPIR-V optimizer failed:", optimizerErrors);
        out.optimizeMs = msSince(t1);
    } else {
        out.spirv = out.spirvReflect;
    }
    out.dependencies.push_back(source.file);
    for (const auto& p : includer.opened())
        if (p != source.file) out.dependencies.push_back(p);
    return out;
}

bool ShaderCompiler::loadCached(const fs::path& file, uint64_t key, CompiledShader& out) const {
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) return false;
    std::vector<uint8_t> bytes;
    try {
        bytes = readBinaryFile(file);
    } catch (const Error&) {
        return false;
    }
    ByteReader r{bytes};
    if (r.u32() != kCacheMagic || r.u32() != kCacheFormat || !r.ok) return false;  // another format: a plain miss
    if (!sealIntact(bytes)) {
        log::warn("shader cache: '", file.string(),
                  "' is damaged (its content hash does not match; truncated or overwritten): compiling anew");
        return false;
    }
    if (r.u64() != key || !r.ok) return false;
    uint32_t deps = r.u32();
    if (!r.ok || deps > 4096) return false;
    CompiledShader s;
    for (uint32_t i = 0; i < deps; ++i) {
        fs::path p = r.str();
        uint64_t h = r.u64();
        if (!r.ok || !fs::is_regular_file(p, ec)) return false;
        if (hashFile(p) != h) return false;  // a source or include changed since
        s.dependencies.push_back(p);
    }
    s.spirvReflect = r.words();
    s.spirv = r.words();
    if (!r.ok || s.spirv.empty() || s.spirvReflect.empty()) return false;
    out = std::move(s);
    return true;
}

void ShaderCompiler::storeCached(const fs::path& file, uint64_t key, const CompiledShader& shader) const {
    ensureDirectory(file.parent_path());
    ByteWriter w;
    w.u32(kCacheMagic);
    w.u32(kCacheFormat);
    w.u64(key);
    w.u32(uint32_t(shader.dependencies.size()));
    for (const auto& p : shader.dependencies) {
        w.str(p.string());
        w.u64(hashFile(p));
    }
    w.words(shader.spirvReflect);
    w.words(shader.spirv);
    w.seal();
    writeBinaryFileAtomic(file, w.bytes.data(), w.bytes.size());
}

}  // namespace ghost::gpu
