#include "BaselineInitial.h"

#include <algorithm>

#include "scene/DensityPyramid.h"

namespace ghost::passes::restir {

namespace {
const char* kPathScratch = "baselinePath";
}

BaselineInitial::BaselineInitial(GhostPass& node, PropertyList& list, const PathSettings& path)
    : BaselineStage(node, "BaselineInitial.comp"), mPath(path) {
    declareTilde(list);
    option(list, "candidates", mCandidates, 4, "Baseline: distance samples per pixel (release mInitialM: 4)")
        .range(1, 16);
    option(list, "starLevel", mStarLevel, 1, "Baseline: T* and distance sampling, conservative level (release: 1)")
        .range(0, 7);
    option(list, "neeLevel", mNeeLevel, 2, "Baseline: candidates' shadow-ray T~ level (release: 2)").range(0, 7);
    option(list, "neeStep", mNeeStep, 1.5f, "Baseline: candidates' shadow-ray step in voxels (release: 1.5)")
        .range(0.05, 16.0)
        .slider(0.25, 4.0, true);
    option(list, "pyramidLevels", mPyramidLevels, 4, "Baseline: density pyramid levels (release: 4 to 7)").range(1, 8);
    list.add("indirectLevel", mIndirectLevel,
             "Baseline: T* and distance sampling after a bounce, conservative level (default: starLevel + 1, "
             "the release's useCoarserGridForIndirectBounce)")
        .range(0, 7)
        .shownAs([this] { return double(indirectLevel()); })
        .visibleIf([this] { return shown(); });
    option(list, "rouletteFrom", mRouletteFrom, 3,
           "Baseline: Russian roulette in the medium from this vertex on (release: 3; 0: none)")
        .range(0, 1024);
}

void BaselineInitial::reflect(graph::RenderPassReflection& r) const {
    r.addInternal(kPathScratch, "method baseline: per pixel, the bounces of the path being traced")
        .buffer(reservoirBytes());
}

uint32_t BaselineInitial::indirectLevel() const {
    if (mIndirectLevel) return *mIndirectLevel;
    const uint32_t levels = mPyramidLevels.value_or(4), star = mStarLevel.value_or(1);
    return std::max(star, std::min(star + 1, levels - 1));
}

gpu::ShaderVars BaselineInitial::vars(graph::RenderContext& ctx, const graph::RenderData& data, SceneGpu& scene,
                                      uint32_t) {
    gpu::ShaderVars vars = kernelVars(ctx, scene, mPyramidLevels.value_or(4));
    vars["PathScratch"] = data.buffer(kPathScratch);
    vars["pc"]["indirectLevel"] = indirectLevel();
    vars["pc"]["rouletteFrom"] = mRouletteFrom.value_or(3);
    vars["pc"]["candidates"] = mCandidates.value_or(4);
    vars["pc"]["starLevel"] = mStarLevel.value_or(1);
    vars["pc"]["neeLevel"] = mNeeLevel.value_or(2);
    vars["pc"]["neeStep"] = mNeeStep.value_or(1.5f);
    setTilde(vars);
    return vars;
}

std::map<std::string, double> BaselineInitial::metrics() {
    const auto& v = mNode.counters(true);
    std::map<std::string, double> m = {{"pixels", double(v[0])},
                                       {"candidates", double(v[1])},
                                       {"discardedCandidates", double(v[2])},
                                       {"retargetLost", double(v[3])},
                                       {"truncatedWalks", double(v[4])},
                                       {"maxBounces", double(bounceCount())},
                                       {"reservoirBytesPerPixel", double(reservoirBytes())}};
    addCutMetrics(m, "Pixels", &v[5]);
    if (mPyramid)
        for (const auto& [k, x] : mPyramid->metrics()) m[k] = x;
    return m;
}

std::string BaselineInitial::status() const {
    const auto& v = mNode.counters(false);
    return "pixels " + std::to_string(v[0]) + ", truncated walks " + std::to_string(v[4]);
}

}  // namespace ghost::passes::restir
