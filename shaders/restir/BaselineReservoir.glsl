// BaselineReservoir: the reservoir of the Baseline, Lin et al. 2021's volumetric ReSTIR (ALGORITHMS.md section 3,
// docs/baseline-notes.md section 4), in the release's representation: the running sum of resampling weights, not
// W, so that W = wSum / (pHat * M) (FinalShading.cs.slang). A sample is a single-scattering path of the pixel's
// domain, parameterized so that the reuse shift copies it with Jacobian 1: the distance `depth` of its first vertex
// along the domain's camera ray (kBaselineNoVertex: the vertex is where the camera ray ends, a surface, a light or
// the environment), and at that vertex either its own emission or one light sample, stored as the light's index and
// the two uniforms that picked the point on it (the release's lightUV). The two uniforms place the point
// independently of the vertex (area lights are sampled uniformly by area; the environment by its map), so the same
// light point is reached from any vertex.
//
// std430 layout, 32 bytes (the release's Reservoir without extra bounces):
//   offset  0  float wSum    running sum of resampling weights (release: runningSum)
//   offset  4  float M       confidence
//   offset  8  float depth   t of the first vertex on the camera ray; kBaselineNoVertex: the camera ray's end
//   offset 12  float pHat    the target of the sample in the owner's domain (T~ after the Initial pass)
//   offset 16  vec2  lightU  the uniforms that chose the light point
//   offset 24  uint  light   light index (gSceneLights), or kBaselineSelfEmission: the vertex's own emission
//   offset 28  uint  flags   bit 0 valid, bit 1 debug: the last shift into this pixel failed; bits 20-31: extra
//                            bounces (always 0: single scattering, the release's default mMaxBounces = 1)
#ifndef GHOST_RESTIR_BASELINE_RESERVOIR_GLSL
#define GHOST_RESTIR_BASELINE_RESERVOIR_GLSL

#include "restir/GhostReservoir.glsl"  // ReservoirStream, streamCandidate

const float kBaselineNoVertex = 3.402823466e38;  // FLT_MAX, as the release
const uint kBaselineSelfEmission = 0xfffffffdu;
const uint kBaselineValid = 1u, kBaselineShiftFailed = 2u;
// Random streams of the Baseline passes: pathStreamSalted(pixel, frame, index, seed, kSaltBaseline) with index 0
// the domain's camera ray (its sub-pixel position), 1 the candidates, 2 temporal and 3 + round spatial choices.
const uint kSaltBaseline = 0x424c494eu;

struct BaselineReservoir {
    float wSum;
    float M;
    float depth;
    float pHat;
    vec2 lightU;
    uint light;
    uint flags;
};

BaselineReservoir emptyBaselineReservoir() {
    BaselineReservoir r;
    r.wSum = 0.0, r.M = 0.0, r.depth = kBaselineNoVertex, r.pHat = 0.0, r.lightU = vec2(0.0);
    r.light = kBaselineSelfEmission, r.flags = 0u;
    return r;
}

bool baselineHasVertex(BaselineReservoir r) { return r.depth < kBaselineNoVertex; }
bool baselineValid(BaselineReservoir r) {
    return (r.flags & kBaselineValid) != 0u && r.M > 0.0 && r.wSum > 0.0 && r.pHat > 0.0;
}
// The unbiased contribution weight W = wSum / (pHat M) (0 for an empty reservoir).
float baselineW(BaselineReservoir r) { return baselineValid(r) ? r.wSum / (r.pHat * r.M) : 0.0; }

void setBaselineFlag(inout BaselineReservoir r, uint flag, bool on) { r.flags = on ? r.flags | flag : r.flags & ~flag; }

// Scattering vertices of the sample's path (debug view): 1 for a volume vertex or a surface lit by a light sample.
uint baselinePathLength(BaselineReservoir r) { return (baselineHasVertex(r) || r.light != kBaselineSelfEmission) ? 1u : 0u; }

// The result of resampling: `chosen` (its pHat the target in this domain) with W = pHatW / pHat(chosen) and
// confidence M (RIS over M candidates: pHatW = sum w / M; GRIS: pHatW = sum of the MIS-weighted w); an empty
// reservoir (confidence M) when nothing was chosen.
BaselineReservoir baselineFinish(BaselineReservoir chosen, float pHatW, float M) {
    BaselineReservoir r = chosen;
    r.M = M;
    if (!(pHatW > 0.0) || !(chosen.pHat > 0.0) || isinf(pHatW)) {
        r = emptyBaselineReservoir();
        r.M = M;
        return r;
    }
    r.wSum = pHatW * M;  // W = wSum / (pHat M) = pHatW / pHat
    setBaselineFlag(r, kBaselineValid, true);
    return r;
}

#endif
