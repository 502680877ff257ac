#include <chrono>
#include <thread>

#include "GpuTestEnv.h"
#include "core/File.h"
#include "gpu/ComputePipeline.h"
#include "gpu/Reflection.h"
#include "gpu/ShaderCompiler.h"
#include "gpu/ShaderVars.h"

using namespace ghost;
using namespace ghost::test;
namespace fs = std::filesystem;

namespace {

const char* kGood = R"(#version 460
layout(local_size_x = 1) in;
layout(binding = 0, std430) buffer B { uint v[]; } gB;
void main() { gB.v[0] = 1u; }
)";

}  // namespace

TEST(ShaderCompiler, ErrorReportsFileAndLineAndCompilerSurvives) {
    fs::path dir = tempDir("shader_error");
    fs::path bad = dir / "bad.comp";
    writeTextFile(bad,
                  "#version 460\n"
                  "layout(local_size_x = 1) in;\n"
                  "layout(binding = 0, std430) buffer B { uint v[]; } gB;\n"
                  "void main() {\n"
                  "    gB.v[0] = 1u;\n"
                  "    gB.v[1] = undeclaredThing;\n"  // line 6
                  "}\n");
    gpu::ShaderCompiler compiler("");
    try {
        compiler.compile({bad});
        FAIL() << "expected a compile error";
    } catch (const gpu::ShaderCompileError& e) {
        ASSERT_FALSE(e.diagnostics().empty());
        const auto& d = e.diagnostics().front();
        EXPECT_NE(d.file.find("bad.comp"), std::string::npos) << d.file;
        EXPECT_EQ(d.line, 6);
        EXPECT_NE(d.message.find("undeclaredThing"), std::string::npos) << d.message;
        EXPECT_NE(std::string(e.what()).find("bad.comp:6:"), std::string::npos) << e.what();
    }
    EXPECT_EQ(compiler.stats().failures, 1u);
    // The compiler keeps working after a failure.
    fs::path good = dir / "good.comp";
    writeTextFile(good, kGood);
    auto out = compiler.compile({good});
    EXPECT_FALSE(out.spirv.empty());
}

TEST(ShaderCompiler, ErrorInAnIncludeNamesTheInclude) {
    fs::path dir = tempDir("shader_include_error");
    writeTextFile(dir / "helper.glsl", "float helper() {\n  return 1.0\n}\n");  // missing ';' -> error on line 3
    writeTextFile(dir / "main.comp",
                  "#version 460\n#include \"helper.glsl\"\nlayout(local_size_x = 1) in;\nvoid main() {}\n");
    gpu::ShaderCompiler compiler("");
    try {
        compiler.compile({dir / "main.comp"});
        FAIL() << "expected a compile error";
    } catch (const gpu::ShaderCompileError& e) {
        ASSERT_FALSE(e.diagnostics().empty());
        EXPECT_NE(e.diagnostics().front().file.find("helper.glsl"), std::string::npos) << e.what();
        EXPECT_EQ(e.diagnostics().front().line, 3) << e.what();
    }
}

TEST(ShaderCompiler, MissingIncludeAndMissingFileAreClearErrors) {
    fs::path dir = tempDir("shader_missing");
    writeTextFile(dir / "main.comp", "#version 460\n#include \"nowhere.glsl\"\nlayout(local_size_x = 1) in;\nvoid main() {}\n");
    gpu::ShaderCompiler compiler("");
    try {
        compiler.compile({dir / "main.comp"});
        FAIL();
    } catch (const gpu::ShaderCompileError& e) {
        EXPECT_NE(std::string(e.what()).find("nowhere.glsl"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("main.comp:2:"), std::string::npos) << e.what();
    }
    try {
        compiler.compile({dir / "absent.comp"});
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("absent.comp"), std::string::npos) << e.what();
    }
}

TEST(ShaderCompiler, SecondCompileIsACacheHitAndAnIncludeChangeIsAMiss) {
    fs::path dir = tempDir("shader_cache");
    fs::path cache = dir / "cache";
    writeTextFile(dir / "inc.glsl", "const uint kValue = 5u;\n");
    writeTextFile(dir / "main.comp",
                  "#version 460\n#include \"inc.glsl\"\nlayout(local_size_x = 1) in;\n"
                  "layout(binding = 0, std430) buffer B { uint v[]; } gB;\nvoid main() { gB.v[0] = kValue * X; }\n");
    gpu::ShaderSource src{dir / "main.comp", {{"X", "3u"}}, {}, true};
    gpu::CompiledShader first, second, third, fourth;
    {
        gpu::ShaderCompiler compiler(cache);
        first = compiler.compile(src);
        second = compiler.compile(src);
        EXPECT_FALSE(first.cacheHit);
        EXPECT_TRUE(second.cacheHit);
        EXPECT_EQ(compiler.stats().compiles, 1u);
        EXPECT_EQ(compiler.stats().cacheHits, 1u);
        EXPECT_EQ(first.spirv, second.spirv);
        EXPECT_EQ(second.dependencies.size(), 2u);
    }
    {
        // A new compiler (a new process) still hits the disk cache.
        gpu::ShaderCompiler compiler(cache);
        EXPECT_TRUE(compiler.compile(src).cacheHit);
        // A different define is a different program.
        gpu::ShaderSource other = src;
        other.defines[0].value = "4u";
        EXPECT_FALSE(compiler.compile(other).cacheHit);
        // Changing the include invalidates the entry.
        writeTextFile(dir / "inc.glsl", "const uint kValue = 6u;\n");
        third = compiler.compile(src);
        EXPECT_FALSE(third.cacheHit);
        EXPECT_NE(third.spirv, first.spirv);
        fourth = compiler.compile(src);
        EXPECT_TRUE(fourth.cacheHit);
        EXPECT_EQ(compiler.stats().compiles, 2u);
    }
}

// A damaged entry (bytes overwritten inside the SPIR-V, or the file cut short) is a cache miss with a warning that
// names the file, and is compiled and stored anew; before the content hash, overwritten SPIR-V was a "hit" that
// failed later in reflection or pipeline creation, naming neither the cache nor the file.
TEST(ShaderCompiler, DamagedCacheEntryIsAMissWithAWarningNamingTheFile) {
    fs::path dir = tempDir("shader_cache_damaged");
    fs::remove_all(dir / "cache");
    writeTextFile(dir / "main.comp", kGood);
    gpu::ShaderSource src{dir / "main.comp", {}, {}, true};
    const gpu::CompiledShader good = gpu::ShaderCompiler(dir / "cache").compile(src);
    std::vector<fs::path> entries;
    for (const auto& e : fs::directory_iterator(dir / "cache"))
        if (e.path().extension() == ".spvc") entries.push_back(e.path());
    ASSERT_EQ(entries.size(), 1u);
    const fs::path entry = entries[0];
    const std::vector<uint8_t> whole = readBinaryFile(entry);
    ASSERT_GT(whole.size(), 200u);

    auto damaged = [&](const char* what, std::vector<uint8_t> bytes) {
        SCOPED_TRACE(what);
        writeBinaryFileAtomic(entry, bytes.data(), bytes.size());
        testing::internal::CaptureStderr();
        gpu::ShaderCompiler compiler(dir / "cache");
        const gpu::CompiledShader again = compiler.compile(src);
        const std::string err = testing::internal::GetCapturedStderr();
        EXPECT_FALSE(again.cacheHit);
        EXPECT_EQ(again.spirv, good.spirv);
        EXPECT_NE(err.find("shader cache: '" + entry.string() + "' is damaged"), std::string::npos) << err;
        EXPECT_TRUE(gpu::ShaderCompiler(dir / "cache").compile(src).cacheHit) << "stored anew";
    };
    std::vector<uint8_t> overwritten = whole;
    for (size_t i = 0; i < 32; ++i) overwritten[whole.size() * 3 / 4 - 16 + i] ^= 0x5a;
    damaged("32 bytes overwritten", overwritten);
    damaged("truncated", std::vector<uint8_t>(whole.begin(), whole.begin() + long(whole.size() / 2)));
    std::vector<uint8_t> flipped = whole;
    flipped[whole.size() / 3] ^= 0x01;
    damaged("one bit flipped", flipped);
}

// Device defines (what the device supports, e.g. GHOST_DYNAMIC_BUFFER_INDEXING) reach every compile and its cache
// key: the same source compiled with and without one is two programs, each a cache hit afterwards.
TEST(ShaderCompiler, DeviceDefinesReachTheProgramAndTheCacheKey) {
    fs::path dir = tempDir("shader_device_defines");
    writeTextFile(dir / "main.comp",
                  "#version 460\nlayout(local_size_x = 1) in;\nlayout(binding = 0, std430) buffer B { uint v[]; } gB;\n"
                  "#ifdef GHOST_TEST_FEATURE\nconst uint kValue = 7u;\n#else\nconst uint kValue = 9u;\n#endif\n"
                  "void main() { gB.v[0] = kValue; }\n");
    gpu::ShaderSource src{dir / "main.comp", {}, {}, true};
    gpu::ShaderCompiler compiler(dir / "cache");
    gpu::CompiledShader without = compiler.compile(src);
    compiler.setDeviceDefines({{"GHOST_TEST_FEATURE", ""}});
    gpu::CompiledShader with = compiler.compile(src);
    EXPECT_FALSE(with.cacheHit) << "a device define must change the cache key";
    EXPECT_NE(with.spirv, without.spirv);
    EXPECT_TRUE(compiler.compile(src).cacheHit);
    compiler.setDeviceDefines({});
    gpu::CompiledShader again = compiler.compile(src);
    EXPECT_TRUE(again.cacheHit);
    EXPECT_EQ(again.spirv, without.spirv);
}

TEST(Reflection, ReadsBindingsMembersAndLocalSize) {
    auto compiled = gpuDevice()->shaderCompiler().compile(
        {testShaderDir() / "pattern.comp", {{"SCALE", "3u"}}, {testShaderDir() / "include"}, true});
    auto r = gpu::reflectSpirv(compiled.spirvReflect);
    EXPECT_EQ(r.localSize[0], 8u);
    EXPECT_EQ(r.localSize[1], 8u);
    EXPECT_EQ(r.localSize[2], 1u);
    const auto* out = r.find("gOutput");
    ASSERT_TRUE(out);
    EXPECT_EQ(out->kind, gpu::BindingKind::StorageImage);
    EXPECT_FALSE(out->readable);
    EXPECT_TRUE(out->writable);
    ASSERT_TRUE(out->imageFormat.has_value());
    EXPECT_EQ(*out->imageFormat, gpu::Format::RGBA32Float);
    const auto* values = r.find("gValues");
    ASSERT_TRUE(values);
    EXPECT_EQ(values->kind, gpu::BindingKind::StorageBuffer);
    EXPECT_FALSE(values->readable);
    EXPECT_EQ(r.find("Values"), values);  // by block type name too
    const auto* params = r.find("gParams");
    ASSERT_TRUE(params);
    EXPECT_EQ(params->kind, gpu::BindingKind::UniformBuffer);
    ASSERT_TRUE(params->block.find("seed"));
    EXPECT_EQ(params->block.find("size")->offset, 0u);
    EXPECT_EQ(params->block.find("offset")->offset, 8u);
    EXPECT_EQ(params->block.find("seed")->offset, 12u);
    ASSERT_TRUE(r.pushConstants.has_value());
    EXPECT_EQ(r.pushConstantName, "pc");
    EXPECT_EQ(r.pushConstants->size, 4u);
}

class Binding : public GpuTest {};

TEST_F(Binding, UnknownNamesAndWrongKindsAreClearErrors) {
    auto p = gpu::ComputePipeline::create(
        device, {testShaderDir() / "pattern.comp", {{"SCALE", "3u"}}, {testShaderDir() / "include"}, true});
    gpu::ShaderVars vars(p);
    auto expectError = [](const std::function<void()>& f, const std::vector<std::string>& parts) {
        try {
            f();
            ADD_FAILURE() << "expected an error";
        } catch (const Error& e) {
            for (const auto& part : parts) EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
        }
    };
    expectError([&] { vars["gOutptu"]; }, {"gOutptu", "gOutput", "gValues", "pattern.comp"});
    expectError([&] { vars["gParams"]["sead"] = 1u; }, {"sead", "seed"});
    expectError([&] { vars["gParams"]["seed"] = 1.0f; }, {"seed", "uint", "float"});
    expectError([&] { vars["gParams"]["size"] = 1u; }, {"size", "uvec2"});
    auto buf = device->createBuffer({64, gpu::MemoryType::DeviceLocal, "b"});
    expectError([&] { vars["gOutput"] = buf; }, {"gOutput", "storage image"});
    gpu::TextureDesc td;
    td.width = td.height = 4;
    td.format = gpu::Format::R32Float;
    td.name = "wrongFormat";
    auto tex = device->createTexture(td);
    expectError([&] { vars["gOutput"] = tex; }, {"rgba32f", "r32f", "wrongFormat"});
    td.type = gpu::TextureType::Texture3D;
    td.format = gpu::Format::RGBA32Float;
    td.name = "volume";
    auto vol = device->createTexture(td);
    expectError([&] { vars["gOutput"] = vol; }, {"2D", "3D"});
    // Dispatch with nothing bound names the missing variable.
    auto cmd = device->createCommandList("incomplete");
    expectError([&] { cmd->dispatch(vars, 1, 1, 1); }, {"gOutput", "not bound"});
}
