#include "GhostTemporal.h"

#include "scene/SceneGpu.h"

namespace ghost::passes::restir {

GhostTemporal::GhostTemporal(GhostPass& node, PropertyList& list) : GhostStage(node, "Temporal.comp", true) {
    list.add("previousVolume", mPreviousVolume, {"exact", "current"},
             "the volume the previous frame's domain is evaluated with when the medium changed: last frame's "
             "(exact) or this frame's (the paper's open option); static media: no difference");
    list.add("suffix", mSuffix, {"auto", "cached", "retrace"},
             "method ghost: past the reconnection vertex a shift multiplies by the sample's cached suffix "
             "(cached), traces the path again (retrace), or caches unless the medium changed since last frame "
             "(auto: exact under animation; shaders/restir/GhostReservoir.glsl)");
    list.add("staticShift", mStaticShift, {"identity", "replay"},
             "method ghost: in a frame whose camera and medium did not change, the previous pixel's domain is this "
             "pixel's, so the shift is the identity (J = 1, the stored targets are the offset's): identity takes it "
             "as that and traces no shift; replay traces both shifts as under motion (the same result up to float "
             "rounding, at the cost of two path replays per pixel)");
    list.add("mis", mMis, {"balance", "defensive"},
             "method ghost: in frames that shift (the camera moved or the medium changed), the two candidates' MIS "
             "weights: the balance heuristic, or defensive (the pixel's own sample keeps its confidence share M_c / "
             "(M_c + M_p) whatever the targets, which lets that share of the estimate take the canonical's expected "
             "estimate, the colour of all its paths; a shorter history where the targets agree; TemporalCombine.glsl)");
    list.add("estimate", mEstimate, {"expected", "sample"},
             "method ghost: what the output reservoirs hold as their pixel estimate: the expected value of the "
             "combination's choice (expected: the same luminance as F * W, its colour averaged; where nothing moved "
             "over the whole history, since the identity's weights do not depend on the samples), or F * W of the "
             "chosen sample (sample; TemporalCombine.glsl)");
}

void GhostTemporal::load() {
    GhostStage::load();
    mIdentityKernel = createGhostKernel(mNode.device(), "ghost/TemporalIdentity.comp");
}

void GhostTemporal::reflect(graph::RenderPassReflection& r) const {
    r.addInput(field::kPosW, "G-buffer world positions (w = -1: background, kept as it is)").texture2D();
}

uint32_t GhostTemporal::begin(SceneGpu& scene) {
    // Did the medium change since last frame (a sequence moved on)? Then the previous domain is evaluated with last
    // frame's volume buffers (exact), or re-evaluated with this frame's (previousVolume: current).
    const bool changed = scene.volumesChanged();
    // Nothing moved: the previous sample is already in this pixel's domain, and this one in the previous pixel's.
    mMoving = scene.frameMoved();
    mIdentity = mStaticShift == "identity" && !mMoving;
    mIdentityFrames += mIdentity ? 1 : 0;
    if (mIdentity) {
        mReevaluate = mRetrace = false;
        mPreviousVolumeBytes = 0;
        return 1;  // the combination only (ghost/TemporalIdentity.comp)
    }
    mReevaluate = changed && mPreviousVolume == "current";
    mChangedVolumeFrames += changed ? 1 : 0;
    mRetrace = mSuffix == "retrace" || (mSuffix == "auto" && changed);
    mRetracedSuffixFrames += mRetrace ? 1 : 0;
    mPreviousVolumeBytes = scene.previousVolumeBytes();
    // One dispatch per shift (Temporal.comp): the current sample to the previous pixel, the previous sample at its
    // own pixel (only when re-evaluating), then the previous sample here and the combination.
    return mReevaluate ? 3 : 2;
}

gpu::ShaderVars GhostTemporal::vars(graph::RenderContext&, const graph::RenderData& data, SceneGpu& scene,
                                    uint32_t index) {
    if (mIdentity) {  // the previous reservoirs, the current ones, the confidences: nothing of the scene
        gpu::ShaderVars vars(mIdentityKernel);
        mNode.bindTexture(vars, "gPosW", data.texture(field::kPosW));
        vars["pc"]["expected"] = mEstimate == "expected" ? 1u : 0u;
        return vars;
    }
    const uint32_t phase = mReevaluate || index == 0 ? index : 2;
    gpu::ShaderVars vars(mKernel);
    if (phase < 2 && !mReevaluate) scene.bindPrevious(vars);  // the previous domain as it was
    else scene.bind(vars);
    vars["State"] = data.buffer(field::kState);
    mNode.bindTexture(vars, "gPosW", data.texture(field::kPosW));
    vars["pc"]["reevaluatePrevious"] = mReevaluate ? 1u : 0u;
    vars["pc"]["phase"] = phase;
    vars["pc"]["retraceSuffix"] = mRetrace ? 1u : 0u;
    vars["pc"]["expected"] = mEstimate == "expected" ? 1u : 0u;
    vars["pc"]["defensive"] = mMis == "defensive" && mMoving ? 1u : 0u;  // a still frame replayed keeps balance
    return vars;
}

std::map<std::string, double> GhostTemporal::metrics() {
    std::map<std::string, double> m = reuseShiftMetrics("temporalSamples", mNode.counters(true));
    m["changedVolumeFrames"] = double(mChangedVolumeFrames);
    m["retracedSuffixFrames"] = double(mRetracedSuffixFrames);
    m["previousVolumeBytes"] = double(mPreviousVolumeBytes);
    m["identityFrames"] = double(mIdentityFrames);
    return m;
}

}  // namespace ghost::passes::restir
