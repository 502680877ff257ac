#include "graph/RenderPass.h"

#include <filesystem>

namespace ghost::graph {

const RenderData::Entry& RenderData::entry(const std::string& field, const char* what) const {
    auto it = mEntries.find(field);
    if (it == mEntries.end()) {
        std::string names;
        for (const auto& [k, v] : mEntries) names += (names.empty() ? "" : ", ") + k;
        fail("pass '", mPass, "': no ", what, " '", field, "' in its render data (fields: ", names, ")");
    }
    return it->second;
}

gpu::TexturePtr RenderData::texture(const std::string& field) const {
    const auto& e = entry(field, "texture");
    if (!e.texture) fail("pass '", mPass, "': field '", field, "' is a buffer, not a texture");
    return e.texture;
}

gpu::BufferPtr RenderData::buffer(const std::string& field) const {
    const auto& e = entry(field, "buffer");
    if (!e.buffer) fail("pass '", mPass, "': field '", field, "' is a texture, not a buffer");
    return e.buffer;
}

gpu::TexturePtr RenderData::historyTexture(const std::string& field) const {
    const auto& e = entry(field, "history texture");
    if (!e.historyTexture) fail("pass '", mPass, "': field '", field, "' has no history (flag it Field::History)");
    return e.historyTexture;
}

gpu::BufferPtr RenderData::historyBuffer(const std::string& field) const {
    const auto& e = entry(field, "history buffer");
    if (!e.historyBuffer) fail("pass '", mPass, "': field '", field, "' has no history (flag it Field::History)");
    return e.historyBuffer;
}

gpu::ComputePipelinePtr RenderPass::createKernel(const std::string& file, std::vector<gpu::ShaderDefine> defines) const {
    namespace fs = std::filesystem;
    fs::path path = fs::path(GHOST_SOURCE_DIR) / "passes" / type() / file;
    return gpu::ComputePipeline::create(mDevice, {path, std::move(defines), {}, true}, type() + "/" + file);
}

gpu::ComputePipelinePtr RenderPass::kernelFor(const std::string& file, std::vector<gpu::ShaderDefine> defines) {
    return mKernels.get(file, std::move(defines),
                        [&](std::vector<gpu::ShaderDefine> d) { return createKernel(file, std::move(d)); });
}

void RenderPass::bindSampled(gpu::ShaderVars& vars, const std::string& name, const gpu::TexturePtr& texture) const {
    if (!mNearest) mNearest = mDevice->createSampler({gpu::Filter::Nearest});
    vars[name] = texture;
    vars[name] = mNearest;
}

void RenderPass::dispatchOverOutput(RenderContext& ctx, const RenderData& data, gpu::ShaderVars& vars) const {
    if (vars.has("pc")) {
        const auto* block = &*vars.pipeline().reflection().pushConstants;
        if (block->find("size")) {
            uint32_t size[2] = {data.outputWidth(), data.outputHeight()};
            vars["pc"]["size"] = size;
        }
    }
    ctx.cmd->dispatchThreads(vars, data.outputWidth(), data.outputHeight());
}

}  // namespace ghost::graph
