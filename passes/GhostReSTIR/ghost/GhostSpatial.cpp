#include "GhostSpatial.h"

#include <algorithm>
#include <cmath>

#include "GhostReSTIR/GhostReSTIRSpatial.h"
#include "scene/SceneGpu.h"

namespace ghost::passes::restir {

GhostSpatial::GhostSpatial(GhostPass& node, PropertyList& list, SpatialSettings& settings)
    : GhostStage(node, "Spatial.comp", true), mSettings(settings) {
    list.add("pairing", mPairing, {"shared", "independent"},
             "method ghost: shared (neighbours are partners in random matchings of the pixels of tiles of side the "
             "power of two nearest the radius, so each pair's two shifts are traced once for both: k shifts per "
             "pixel), or independent (each pixel draws its neighbours on the disk of the radius and traces both "
             "shifts of each pair: 2k; ghost/SpatialReuse.glsl)");
    list.add("mis", mMis, {"pairwise", "defensive"},
             "method ghost: MIS weights, pairwise (each pair splits its share by the balance heuristic), or defensive (the "
             "pixel's own sample keeps its confidence share whatever the neighbours' targets; "
             "shaders/restir/ResamplingMis.glsl)");
    list.add("suffix", mSuffix, {"cached", "retrace"},
             "method ghost: past the reconnection vertex a shift multiplies by the sample's cached suffix "
             "(cached: one frame's scene, exact) or traces the path again (retrace: for comparison)");
    list.add("neighbourConfidence", mNeighbourConfidence,
             "method ghost: K > 0 counts a neighbour's confidence M as M K / (M + K) candidates of this pixel (its "
             "shift adds noise that a longer history does not average away; 0: M as it is; README, Reuse ablation)")
        .min(0.0)
        .slider(0.f, 32.f);
    list.add("colourVariance", mColourVariance,
             "method ghost, mis defensive, estimate expected: rho > 0, the variance of one path's colour relative to "
             "its luminance's, by which the pixel's estimate shares itself between the canonical's expected "
             "estimate (luminance of M_c paths, colour of the n its history averages, reservoirColourPaths) and the "
             "rest of the defensive estimator (the neighbours' luminance, one path's colour each), at the share of "
             "least variance; unbiased; the reservoirs keep the defensive estimate. 0: the share M_c / M_sum the "
             "resampling gives it (ghost/SpatialFinal.comp; README, Reuse ablation)")
        .min(0.0)
        .slider(0.f, 32.f);
    list.add("stillNeighbours", mStillNeighbours,
             "method ghost: neighbours per pixel and round in frames whose camera and medium did not change, "
             "past the first stillAfter of them (the temporal shift the identity, the history long and the Spatial "
             "output not fed back into it), where each neighbour's shift costs about a path and buys little; unset: "
             "`neighbours` in every frame (README, What a shift costs)")
        .range(1, 8);
    list.add("stillAfter", mStillAfter,
             "method ghost, with stillNeighbours: the first this many frames of a run of still frames keep "
             "`neighbours` (their temporal history is still short, and spatial reuse fills it in)")
        .range(0, 1000);
    list.add("estimate", mEstimate, {"expected", "sample"},
             "method ghost: the pixel's estimate written to the estimate output: the expected value of the last "
             "resampling's choice over its candidates (expected: the sum of their MIS-weighted contributions, "
             "with the canonical's share that colourVariance gives it; less colour noise than one sample's), or "
             "none (sample: Shade shades the chosen sample's F * W)");
}

uint32_t GhostSpatial::shiftDispatches() const { return 2 * mSettings.frameNeighbours; }

void GhostSpatial::compile(const graph::CompileData& cd) {
    // The shifting kernel holds only the pairing's code: on lavapipe a kernel costs all of its code per pixel
    // (README, What a kernel costs on lavapipe).
    std::vector<gpu::ShaderDefine> defines;
    if (mPairing == "independent") defines.push_back({"GHOST_SPATIAL_INDEPENDENT", ""});
    useReplay(publishedReplaySettings(cd), std::move(defines));
}

uint32_t GhostSpatial::phase(uint32_t index) const {
    // Shared: dispatches 2j (neighbour j's shift) and 2j + 1 (its combination) are phase j; independent: the index
    // (0 .. 2k - 1 the shifts, 2k the final dispatch).
    return mPairing == "shared" ? index / 2 : index;
}

uint32_t GhostSpatial::tileBits() const {
    return uint32_t(std::clamp(std::lround(std::log2(std::max(mSettings.radius, 1.f))), 1L, 6L));
}

void GhostSpatial::reflect(graph::RenderPassReflection& r) const {
    // pairing shared: two slots of three vec4 per pixel (ghost/SpatialReuse.glsl); else one unused element.
    const bool shared = mPairing == "shared";
    r.addInternal(field::kShiftRecords, "pairing shared: per pixel, its sample shifted to its partner (two slots)")
        .buffer(shared ? 96 : 16, shared ? 0 : 1);
}

uint32_t GhostSpatial::begin(SceneGpu&) {
    // stillRun: GhostReSTIRSpatial::execute (the frames of this still run so far, this one included).
    if (mStillNeighbours && mSettings.stillRun > mStillAfter) {
        mSettings.frameNeighbours = *mStillNeighbours;
        ++mStillNeighbourFrames;
    }
    return mPairing == "shared" ? shiftDispatches() : shiftDispatches() + 1;
}

void GhostSpatial::load() {
    GhostStage::load();
    mFinalKernel = createGhostKernel(mNode.device(), "ghost/SpatialFinal.comp");
}

gpu::ShaderVars GhostSpatial::vars(graph::RenderContext&, const graph::RenderData& data, SceneGpu& scene,
                                   uint32_t index) {
    // Pairing shared: even dispatches trace neighbour j's shifts, odd ones combine it (the last with the canonical
    // and the final weight) in a kernel without the path code; independent: dispatches 0 .. 2k - 1 trace and
    // combine, the last one (the canonical, the final weight) runs the kernel without the path code.
    const bool combining = mPairing == "shared" ? index % 2 == 1 : index == shiftDispatches();
    gpu::ShaderVars vars(combining ? mFinalKernel : mKernel);
    scene.bind(vars);
    vars["Shifts"] = data.buffer(field::kShiftRecords);
    vars["pc"]["pairing"] = mPairing == "shared" ? 1u : 0u;
    vars["pc"]["tileBits"] = tileBits();
    vars["pc"]["defensive"] = mMis == "defensive" ? 1u : 0u;
    vars["pc"]["retraceSuffix"] = mSuffix == "retrace" ? 1u : 0u;
    vars["pc"]["neighbourConfidence"] = mNeighbourConfidence;
    vars["pc"]["expected"] = mEstimate == "expected" ? 1u : 0u;
    vars["pc"]["colourVariance"] = mColourVariance;
    return vars;
}

std::map<std::string, double> GhostSpatial::metrics() {
    std::map<std::string, double> m = reuseShiftMetrics("neighbourShifts", mNode.counters(true));
    m["stillNeighbourFrames"] = double(mStillNeighbourFrames);  // frames (rounds) that took stillNeighbours
    return m;
}

}  // namespace ghost::passes::restir
