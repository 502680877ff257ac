// RenderPass: the unit of a render graph, after Falcor's. A pass is constructed from Properties (unknown keys
// are errors), declares its fields in reflect(), may build pipelines in compile(), records GPU work in
// execute() reading and writing graph resources by field name through RenderData, edits its properties in
// renderUI(), and returns them from properties() exactly as a graph file would hold them. A pass declares its
// properties once in mProperties (core/PropertyList.h), which drives properties(), renderUI() and
// propertyNames(); passes that keep their own may override the three instead.
#pragma once

#include <map>
#include <memory>
#include <string>

#include "core/Properties.h"
#include "core/PropertyList.h"
#include "core/Ui.h"
#include "gpu/Gpu.h"
#include "graph/RenderPassReflection.h"

namespace ghost {
class Scene;
}

namespace ghost::graph {

struct CompileData {
    uint32_t outputWidth = 0, outputHeight = 0;
    // The fields feeding each connected input, by input name (lets a pass adapt to its producer's format).
    std::map<std::string, const Field*> connectedInputs;
    // What the passes compiled before this one in the plan (in execution order) published for the later ones, by
    // key: a choice of a producer that its fields do not show and a consumer's kernels depend on (GhostReSTIR-Initial
    // publishes the density lookup its samples replay, and the reuse passes build their kernels for it). One map per
    // plan compile; null outside one.
    std::map<std::string, std::string>* published = nullptr;
};

struct RenderContext {
    gpu::DevicePtr device;
    gpu::CommandList* cmd = nullptr;
    uint64_t frame = 0;       // frames executed by this plan since it was compiled or reset, plus the runner's
                              // frame offset (GraphRunner::setFrameOffset): passes seed their random streams with it
    uint64_t globalFrame = 0; // frames rendered by the runner, across recompiles
    uint32_t seed = 0;        // the run's seed (ghost-render --seed); passes mix it into their random streams
    double time = 0.0;        // scene time in seconds
    Scene* scene = nullptr;
    // The view moved continuously since the last frame (the editor's camera, an animated scene): accumulating
    // passes restart, while temporal history stays valid (passes reproject it). A discontinuity is a reset instead.
    bool restartAccumulation = false;
};

// The resources of one pass for one frame, by field name.
class RenderData {
public:
    struct Entry {
        gpu::TexturePtr texture, historyTexture;
        gpu::BufferPtr buffer, historyBuffer;
    };
    RenderData(std::string passName, uint32_t width, uint32_t height, bool historyValid)
        : mPass(std::move(passName)), mWidth(width), mHeight(height), mHistoryValid(historyValid) {}

    bool has(const std::string& field) const { return mEntries.count(field) > 0; }
    gpu::TexturePtr texture(const std::string& field) const;
    gpu::BufferPtr buffer(const std::string& field) const;
    // Last frame's copy of a history field. Only meaningful when historyValid(). (An input fed by a history edge
    // needs none of this: texture() / buffer() of it already return the source's last-frame copy.)
    gpu::TexturePtr historyTexture(const std::string& field) const;
    gpu::BufferPtr historyBuffer(const std::string& field) const;
    // False on the first frame after a compile, a resize, a graph switch, or a reset (GraphRunner::resetHistory:
    // a camera or scene cut); last frame's copies then read as zeros.
    bool historyValid() const { return mHistoryValid; }
    uint32_t outputWidth() const { return mWidth; }
    uint32_t outputHeight() const { return mHeight; }

    void set(const std::string& field, Entry e) { mEntries[field] = std::move(e); }

private:
    const Entry& entry(const std::string& field, const char* what) const;
    std::string mPass;
    uint32_t mWidth, mHeight;
    bool mHistoryValid;
    std::map<std::string, Entry> mEntries;
};

class RenderPass {
public:
    explicit RenderPass(gpu::DevicePtr device) : mDevice(std::move(device)) {}
    virtual ~RenderPass() = default;
    RenderPass(const RenderPass&) = delete;
    RenderPass& operator=(const RenderPass&) = delete;

    virtual std::string type() const = 0;
    virtual RenderPassReflection reflect(const CompileData& data) const = 0;
    virtual void compile(const CompileData&) {}
    virtual void execute(RenderContext& ctx, const RenderData& data) = 0;
    // Returns true when a property changed (the graph then resets accumulation and history).
    virtual bool renderUI(Ui& ui) { return mProperties.renderUI(ui); }
    virtual void setScene(Scene*) {}
    virtual Properties properties() const { return mProperties.write(); }
    // The properties the pass accepts, for "unknown property" errors and --set; empty: not declared.
    virtual std::vector<std::string> propertyNames() const { return mProperties.names(); }
    // The declared properties with their types, defaults, bounds and descriptions (the pass reference).
    const PropertyList& propertyList() const { return mProperties; }
    // Scalars the pass measured on the last frame (e.g. ErrorMeasure's MAPE), by name; may wait for the GPU.
    // ghost-render prints them and writes them to the profile's metadata as "<Pass>.<name>".
    virtual std::map<std::string, double> metrics() { return {}; }
    // Passes with side effects (e.g. writing files) are never culled.
    virtual bool hasSideEffects() const { return false; }

    const std::string& name() const { return mName; }
    void setName(std::string name) { mName = std::move(name); }

protected:
    // A kernel beside the pass: passes/<type()>/<file>; its folder and shaders/ are on the include path.
    gpu::ComputePipelinePtr createKernel(const std::string& file, std::vector<gpu::ShaderDefine> defines = {}) const;
    // createKernel(file, defines), kept by file and defines: a pass that builds its kernel per plan (the scene's kind,
    // a property) in compile() builds each variant once.
    gpu::ComputePipelinePtr kernelFor(const std::string& file, std::vector<gpu::ShaderDefine> defines = {});
    // Binds a texture to a sampler2D/sampler3D variable with the pass's nearest-filter sampler (for texelFetch).
    void bindSampled(gpu::ShaderVars& vars, const std::string& name, const gpu::TexturePtr& texture) const;
    // Sets the push constant "pc.size" (uvec2) to the output resolution when the kernel declares it, and dispatches
    // one thread per output pixel.
    void dispatchOverOutput(RenderContext& ctx, const RenderData& data, gpu::ShaderVars& vars) const;

    gpu::DevicePtr mDevice;
    std::string mName;
    PropertyList mProperties;  // declared and read in the constructor

private:
    mutable gpu::SamplerPtr mNearest;
    gpu::PipelineVariants mKernels;  // kernelFor's
};

}  // namespace ghost::graph
