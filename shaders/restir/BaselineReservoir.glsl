// BaselineReservoir: the reservoir of the Baseline, Lin et al. 2021's volumetric ReSTIR (docs/algorithms.md section 3,
// docs/baseline-notes.md section 4), in the release's representation: the running sum of resampling weights, not
// W, so that W = wSum / (pHat * M) (FinalShading.cs.slang). A sample is a path of the pixel's domain,
// parameterized so that the reuse shift copies it with Jacobian 1: the distance `depth` of its first vertex along
// the domain's camera ray (kBaselineNoVertex: the vertex is where the camera ray ends, a surface, a light or the
// environment), its extra bounces (below), and at its last vertex either its own emission or one light sample,
// stored as the light's index and the two uniforms that picked the point on it (the release's lightUV). The two uniforms place the point
// independently of the vertex (area lights are sampled uniformly by area; the environment by its map), so the same
// light point is reached from any vertex.
//
// With multiple scattering (maxBounces B > 1) a sample may carry k <= B - 1 extra bounces after the first vertex:
// bounce j (1 .. k) is a direction (octahedral, two floats) and a distance along it (kBaselineNoVertex: where that
// ray ends, a surface), 12 bytes each, stored after the 36-byte head; the last vertex holds the light sample or its
// own emission, the vertices before it scatter. The shift copies the directions and distances (Jacobian 1).
//
// Targets are kept in a per-sample scale: pHat and F of a sample are divided by exp(logScale), logScale the log
// of its target where the Initial pass drew it. The target of a k-bounce path in the measure the shift copies
// (dt dw per bounce) grows as (sigma_t f_p)^k and leaves float range on long paths in dense media (the Disney
// cloud at 128 bounces), while everything the algorithm computes from targets is a ratio of one sample's targets
// (RIS weights over pdfs, the retargeting, MIS weights across domains, W = wSum / (pHat M) times F), so one factor
// per sample, copied with it by every shift, cancels exactly.
//
// std430 layout, 36 + 12 (B - 1) bytes per pixel (the release's Reservoir with its extraBounceStartId word, then
// its ExtraBounceReservoirs):
//   offset  0  float wSum    running sum of resampling weights (release: runningSum)
//   offset  4  float M       confidence
//   offset  8  float depth   t of the first vertex on the camera ray; kBaselineNoVertex: the camera ray's end
//   offset 12  float pHat    the target of the sample in the owner's domain (T~ after the Initial pass)
//   offset 16  vec2  lightU  the uniforms that chose the light point
//   offset 24  uint  light   light index (gSceneLights), or kBaselineSelfEmission: the vertex's own emission
//   offset 28  uint  flags   bit 0 valid, bit 1 debug: the last shift into this pixel failed; bits 20-31: k, the
//                            extra bounces (the release's encodeMaxIndirectBounces)
//   offset 32  float logScale  the sample's target scale (natural log)
//   offset 36 + 12 (j - 1)   bounce j: vec2 octahedral direction, float distance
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
    float logScale;
};

BaselineReservoir emptyBaselineReservoir() {
    BaselineReservoir r;
    r.wSum = 0.0, r.M = 0.0, r.depth = kBaselineNoVertex, r.pHat = 0.0, r.lightU = vec2(0.0);
    r.light = kBaselineSelfEmission, r.flags = 0u, r.logScale = 0.0;
    return r;
}

bool baselineHasVertex(BaselineReservoir r) { return r.depth < kBaselineNoVertex; }
bool baselineValid(BaselineReservoir r) {
    return (r.flags & kBaselineValid) != 0u && r.M > 0.0 && r.wSum > 0.0 && r.pHat > 0.0;
}
// The unbiased contribution weight W = wSum / (pHat M) (0 for an empty reservoir).
float baselineW(BaselineReservoir r) { return baselineValid(r) ? r.wSum / (r.pHat * r.M) : 0.0; }

void setBaselineFlag(inout BaselineReservoir r, uint flag, bool on) { r.flags = on ? r.flags | flag : r.flags & ~flag; }

uint baselineExtraBounces(BaselineReservoir r) { return r.flags >> 20u; }
void setBaselineExtraBounces(inout BaselineReservoir r, uint k) { r.flags = (r.flags & 0xfffffu) | (k << 20u); }

// Scattering vertices of the sample's path (debug view): the extra bounces' vertices before the last, and the last
// when it is a volume vertex or a surface lit by a light sample.
uint baselinePathLength(BaselineReservoir r) {
    uint k = baselineExtraBounces(r);
    bool lastScatters = r.light != kBaselineSelfEmission || (k == 0u && baselineHasVertex(r));
    return k + (lastScatters ? 1u : 0u);
}

// One extra bounce: the direction out of the previous vertex and the distance along it.
struct BaselineBounce {
    vec3 dir;
    float dist;  // kBaselineNoVertex: the vertex is where the ray ends (a surface)
};

// Octahedral map of unit vectors to [-1, 1]^2 and back (to float rounding; the Initial pass traces the decoded
// direction, so what a later pass decodes is exactly the path that was sampled).
vec2 baselineOctEncode(vec3 d) {
    vec2 p = d.xy / (abs(d.x) + abs(d.y) + abs(d.z));
    if (d.z < 0.0) p = (1.0 - abs(p.yx)) * vec2(p.x >= 0.0 ? 1.0 : -1.0, p.y >= 0.0 ? 1.0 : -1.0);
    return p;
}
vec3 baselineOctDecode(vec2 p) {
    vec3 d = vec3(p, 1.0 - abs(p.x) - abs(p.y));
    if (d.z < 0.0) d.xy = (1.0 - abs(d.yx)) * vec2(d.x >= 0.0 ? 1.0 : -1.0, d.y >= 0.0 ? 1.0 : -1.0);
    return normalize(d);
}

// 32-bit words per pixel for B = maxBounces: the head and B - 1 bounces.
uint baselineStrideWords(uint maxBounces) { return 9u + 3u * (max(maxBounces, 1u) - 1u); }

// A bounce from its stored words (the octahedral direction's two floats and the distance).
BaselineBounce baselineBounceOf(uvec3 w) {
    return BaselineBounce(baselineOctDecode(vec2(uintBitsToFloat(w.x), uintBitsToFloat(w.y))), uintBitsToFloat(w.z));
}

// The stored words of bounce j of the sample held by buffer `source` at pixel index `index`: each kernel defines
// it over its reservoir buffers (and the Initial pass's path scratch), so that F and the copies read any of them.
uvec3 baselineBounceWords(uint source, uint index, uint j);

// Declares the std430 buffer NAME (block BLOCK, binding BINDING of set 0) of Baseline reservoirs of maxBounces
// BOUNCES (an expression, the kernel's push constant), with accessors NAMELoad(i), NAMEStore(i, r) of the head,
// NAMEBounceWords(i, j), NAMEStoreBounceWords(i, j, w) of bounce j (1 .. B - 1), and NAMECopyBounces(i, k, source,
// index): bounces 1 .. k of the sample at (source, index) copied word for word (a shift never re-encodes them).
#define BASELINE_RESERVOIRS(BINDING, BLOCK, NAME, BOUNCES)                                                       \
    layout(set = 0, binding = BINDING, std430) buffer BLOCK { uint w[]; } NAME;                                  \
    BaselineReservoir NAME##Load(uint i) {                                                                       \
        uint b = i * baselineStrideWords(BOUNCES);                                                               \
        BaselineReservoir r;                                                                                     \
        r.wSum = uintBitsToFloat(NAME.w[b]), r.M = uintBitsToFloat(NAME.w[b + 1u]);                             \
        r.depth = uintBitsToFloat(NAME.w[b + 2u]), r.pHat = uintBitsToFloat(NAME.w[b + 3u]);                    \
        r.lightU = vec2(uintBitsToFloat(NAME.w[b + 4u]), uintBitsToFloat(NAME.w[b + 5u]));                      \
        r.light = NAME.w[b + 6u], r.flags = NAME.w[b + 7u], r.logScale = uintBitsToFloat(NAME.w[b + 8u]);        \
        return r;                                                                                                \
    }                                                                                                            \
    void NAME##Store(uint i, BaselineReservoir r) {                                                              \
        uint b = i * baselineStrideWords(BOUNCES);                                                               \
        NAME.w[b] = floatBitsToUint(r.wSum), NAME.w[b + 1u] = floatBitsToUint(r.M);                             \
        NAME.w[b + 2u] = floatBitsToUint(r.depth), NAME.w[b + 3u] = floatBitsToUint(r.pHat);                    \
        NAME.w[b + 4u] = floatBitsToUint(r.lightU.x), NAME.w[b + 5u] = floatBitsToUint(r.lightU.y);             \
        NAME.w[b + 6u] = r.light, NAME.w[b + 7u] = r.flags, NAME.w[b + 8u] = floatBitsToUint(r.logScale);        \
    }                                                                                                            \
    uvec3 NAME##BounceWords(uint i, uint j) {                                                                    \
        uint b = i * baselineStrideWords(BOUNCES) + 6u + 3u * j;                                                 \
        return uvec3(NAME.w[b], NAME.w[b + 1u], NAME.w[b + 2u]);                                                 \
    }                                                                                                            \
    void NAME##StoreBounceWords(uint i, uint j, uvec3 x) {                                                       \
        uint b = i * baselineStrideWords(BOUNCES) + 6u + 3u * j;                                                 \
        NAME.w[b] = x.x, NAME.w[b + 1u] = x.y, NAME.w[b + 2u] = x.z;                                             \
    }                                                                                                            \
    void NAME##CopyBounces(uint i, uint k, uint from, uint fromIndex) {                                          \
        for (uint j = 1u; j <= k; ++j) NAME##StoreBounceWords(i, j, baselineBounceWords(from, fromIndex, j));    \
    }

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
