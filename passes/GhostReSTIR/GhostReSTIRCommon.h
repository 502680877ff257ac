// GhostReSTIRCommon: what the four GhostReSTIR nodes (GhostReSTIR-Initial, -Temporal, -Spatial, -Shade) share,
// whichever method they run. A node declares the properties both methods have and holds one delegate per method,
// each with its kernels and properties in a folder of its own: ghost/ (this paper, docs/algorithms.md section 4)
// and baseline/ (Lin et al. 2021, docs/algorithms.md section 3). The node's `method` property picks the delegate
// (GhostPass::choose, the one place that reads it); the node binds the fields both methods' kernels have and
// dispatches, the delegate binds its own and counts. Here: that interface (StageMethod), the node's base (scene,
// counters), the kernels' folder and the scene check. Cut counters become metrics through passes/WalkCuts.h.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "WalkCuts.h"
#include "gpu/GpuReadback.h"
#include "graph/RenderPass.h"

namespace ghost {
class SceneGpu;
}

namespace ghost::passes::restir {

// The fields of the four nodes, by the names graph files use (the nodes and the delegates declare them, both bind
// them).
namespace field {
inline constexpr const char* kReservoirs = "reservoirs";          // every node
inline constexpr const char* kPrevReservoirs = "prevReservoirs";  // Temporal: last frame's (a history edge)
// Temporal, optional: last frame's reservoirs for frames whose shift is not the identity (a history edge)
inline constexpr const char* kPrevReservoirsMoving = "prevReservoirsMoving";
inline constexpr const char* kMotion = "motion";                  // Temporal
inline constexpr const char* kPosW = "posW";                      // Temporal (method ghost), Spatial
inline constexpr const char* kState = "state";                    // Temporal, Spatial: per pixel between dispatches
inline constexpr const char* kHistory = "history";                // Temporal
inline constexpr const char* kReused = "reused";                  // Spatial
inline constexpr const char* kFirstRound = "firstRound";          // Spatial: the first of two rounds
inline constexpr const char* kEstimate = "estimate";              // Spatial (out), Shade (optional in)
inline constexpr const char* kEstimateSum = "estimateSum";        // Spatial: per pixel between dispatches
inline constexpr const char* kShiftRecords = "shiftRecords";      // Spatial (method ghost): shifts between dispatches
inline constexpr const char* kVerifyState = "verifyState";        // Shade (verifyTarget)
}  // namespace field

// A kernel of passes/GhostReSTIR/: `file` relative to it (ghost/Initial.comp, baseline/BaselineShade.comp).
gpu::ComputePipelinePtr createGhostKernel(const gpu::DevicePtr& device, const std::string& file,
                                          std::vector<gpu::ShaderDefine> defines = {});

// How a plan's Ghost ReSTIR samples are drawn where the kernels that replay them must be built for it: their density
// lookup ("stochastic" or "trilinear"), camera shift ("copy" or "replay") and emission events ("segment" or
// "collision"), which GhostReSTIR-Initial publishes
// when the plan compiles (CompileData::published).
inline constexpr const char* kPublishedLookup = "GhostReSTIR.lookup";
inline constexpr const char* kPublishedCameraShift = "GhostReSTIR.cameraShift";
inline constexpr const char* kPublishedEmission = "GhostReSTIR.emission";
struct ReplaySettings {
    bool stochasticLookup = false;   // GHOST_REPLAY_STOCHASTIC (shaders/volume/Volume.glsl)
    bool cameraCopy = false;         // GHOST_SHIFT_CAMERA_COPY (shaders/path/NullScatteringPath.glsl)
    bool collisionEmission = false;  // GHOST_COLLISION_EMISSION (shaders/restir/GhostReservoir.glsl)
};
// What the plan's Initial pass published (trilinear lookups and replayed cameras when none of method ghost did).
ReplaySettings publishedReplaySettings(const graph::CompileData& cd);

// The scene on the GPU, or an error naming the pass; scenes with more than one volume are refused (the path
// sampler tracks volume 0).
SceneGpu& requireGhostScene(Scene* scene, const std::string& pass, const std::string& type);

// A 64-bit counter the kernels keep as two words (low, high).
inline double counter64(const uint32_t* words) { return double(uint64_t(words[0]) | (uint64_t(words[1]) << 32)); }

// One method's half of a node (ghost/Ghost<Stage>, baseline/Baseline<Stage>). Each frame the node asks for the
// number of dispatches, then for each the kernel's variables with what only this method binds; it binds the rest.
class StageMethod {
public:
    virtual ~StageMethod() = default;
    // After the node's properties are read: builds the kernels the method makes up front.
    virtual void load() {}
    // When a plan compiles (inside its kernel batch; only the delegate the node runs): builds the kernels that
    // depend on the plan.
    virtual void compile(const graph::CompileData&) {}
    // Bytes per pixel of the reservoirs the method's kernels read and write.
    virtual uint32_t reservoirBytes() const = 0;
    // The method's own fields, added at the place the node's reflect() calls it.
    virtual void reflect(graph::RenderPassReflection&) const {}
    // Starts this frame's work (per round for Spatial): how many dispatches it takes.
    virtual uint32_t begin(SceneGpu&) { return 1; }
    // The kernel's phase (push constant `phase`) of dispatch `index`: the index unless the method says otherwise.
    virtual uint32_t phase(uint32_t index) const { return index; }
    // The variables of dispatch `index` (0 .. begin() - 1).
    virtual gpu::ShaderVars vars(graph::RenderContext& ctx, const graph::RenderData& data, SceneGpu& scene,
                                 uint32_t index) = 0;
    // After the node's dispatches (`restarted`: the first frame since a compile).
    virtual void finish(graph::RenderContext&, const graph::RenderData&, SceneGpu&, bool /*restarted*/) {}
    virtual std::map<std::string, double> metrics() = 0;
    // The editor's line under the properties ("": the node's own).
    virtual std::string status() const { return {}; }
};

// What every GhostReSTIR node has: the scene, the `method` property, and counters its kernels add to since the
// last compile (read back without stalling a frame; one buffer sized for the larger of the two methods' counters).
// The delegates reach the node through the public part.
class GhostPass : public graph::RenderPass {
public:
    GhostPass(gpu::DevicePtr device, const std::string& type, uint32_t counters)
        : RenderPass(std::move(device)), mStats(mDevice, counters, type + ".stats") {}
    void compile(const graph::CompileData& cd) override {
        mResetStats = true;
        mActive->compile(cd);
    }
    void setScene(Scene* scene) override { mScene = scene; }
    std::map<std::string, double> metrics() override { return mActive->metrics(); }
    // The properties; a change may be to `method`, so the delegate is chosen again.
    bool renderUI(Ui& ui) override;

    // For the delegates:
    // Whether `method` is the delegate the node runs (a delegate's properties are shown only then).
    bool runs(const StageMethod& method) const { return mActive == &method; }
    // The scene on the GPU (requireGhostScene), with the counters zeroed on the first frame after a compile
    // (`restarted` then says so).
    SceneGpu& beginFrame(graph::RenderContext& ctx, bool* restarted = nullptr);
    // The last completed counters when `wait` is false (the UI), else the newest submitted ones (metrics).
    const std::vector<uint32_t>& counters(bool wait) const { return wait ? mStats.read().values : mStats.latest().values; }
    const gpu::BufferPtr& statsBuffer() const { return mStats.buffer(); }
    Scene* scene() const { return mScene; }
    Scene* const* sceneSlot() const { return &mScene; }  // for the defaults a property shows
    const gpu::DevicePtr& device() const { return mDevice; }
    void bindTexture(gpu::ShaderVars& vars, const std::string& name, const gpu::TexturePtr& texture) const {
        bindSampled(vars, name, texture);
    }
    void dispatch(graph::RenderContext& ctx, const graph::RenderData& data, gpu::ShaderVars& vars) const {
        dispatchOverOutput(ctx, data, vars);
    }

protected:
    StageMethod& active() const { return *mActive; }
    // The editor's line under the properties (by default the delegate's).
    virtual std::string status() const { return mActive->status(); }
    // The end of the node's constructor, after the properties both methods share: makes the delegates (each
    // declaring its properties, `method` between them), reads the properties, builds the kernels made up front and
    // chooses. `shared` is what the node passes both delegates beyond itself and its property list.
    template <typename Ghost, typename Baseline, typename... Shared>
    void makeMethods(const Properties& props, Shared&... shared) {
        mGhost = std::make_unique<Ghost>(*this, mProperties, shared...);
        declareMethod();
        mBaseline = std::make_unique<Baseline>(*this, mProperties, shared...);
        mProperties.read(props);
        mGhost->load();
        mBaseline->load();
        choose();
    }
    // Runs the frame's dispatches of the chosen delegate, each with `bind` adding the node's fields.
    template <typename Bind>
    void dispatchAll(graph::RenderContext& ctx, const graph::RenderData& data, SceneGpu& scene, Bind&& bind) {
        const uint32_t count = mActive->begin(scene);
        for (uint32_t i = 0; i < count; ++i) {
            gpu::ShaderVars vars = mActive->vars(ctx, data, scene, i);
            if (vars.has("Stats")) vars["Stats"] = mStats.buffer();  // a kernel that counts nothing has none
            bind(vars, i);
            dispatchOverOutput(ctx, data, vars);
        }
    }
    void recordStats(graph::RenderContext& ctx) { mStats.record(*ctx.cmd, ctx.globalFrame); }

    Scene* mScene = nullptr;
    gpu::GpuReadback<uint32_t> mStats;

private:
    // Adds `method` (ghost: this paper; baseline: Lin et al. 2021).
    void declareMethod();
    // The delegate `method` names: after the properties are read, and again when the editor changed one. The one
    // place that reads `method`.
    void choose() { mActive = mMethod == "baseline" ? mBaseline.get() : mGhost.get(); }

    std::string mMethod = "ghost";
    std::unique_ptr<StageMethod> mGhost, mBaseline;
    StageMethod* mActive = nullptr;
    bool mResetStats = true;
};

}  // namespace ghost::passes::restir
