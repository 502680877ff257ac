#version 460
// GhostReSTIR-Spatial kernel, method baseline (Lin et al. 2021, SpatialReuse.cs.slang): one round of spatial reuse
// over pc.neighbours + 1 taps, tap 0 the pixel itself and tap j > 0 at the offset radius * disk(R2_j) (one R2
// sequence per frame and round, the same offsets for every pixel, as the release), taps outside the image left
// out. The shift copies the sample's depth and light sample onto the tap pixel's camera ray (Jacobian 1). Talbot
// MIS over the taps: for tap i's sample y_i,
//   m_i = M_i p_i(y_i) / sum_j M_j p_j(y_i),   w_i = m_i p_0(y_i) W_i,   W_out = sum w / p_0(Y),  M_out = sum M_j
// with p_j the T~ target in tap j's domain (p_i(y_i) is the target tap i stored). Background pixels (no surface
// under the pixel and no volume on its camera ray) keep their reservoir.
// The host dispatches pc.phase = 0 .. pc.neighbours (tap `phase`: its sample in every other tap's domain, then its
// weight and the running choice); the last phase also writes W. The running choice is the output reservoir and
// gState (x = sum of weights so far).
#include "restir/BaselineTarget.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 2, std430) buffer State { vec4 s[]; } gState;
layout(set = 0, binding = 3) uniform sampler2D gPosW;
// [0] neighbour samples shifted here, [1] of them failed, [2] walks truncated, [3 + b] cuts (limits.glsl).
layout(set = 0, binding = 4, std430) buffer Stats { uint counters[3 + kCutCount]; } gStats;
layout(push_constant) uniform Push {
    uvec2 size;
    uint frame;
    uint seed;
    uint neighbours;  // taps - 1, 1 .. 8
    float radius;     // pixels
    uint round;
    uint phase;       // the tap whose sample this dispatch weighs
    uint tildeLevel;
    float tildeStep;
    uint maxBounces;  // the reservoirs' B (their stride)
} pc;
BASELINE_RESERVOIRS(0, Input, gInput, pc.maxBounces)
BASELINE_RESERVOIRS(1, Output, gOutput, pc.maxBounces)
const uint kSourceInput = 0u, kSourceOutput = 1u;
uvec3 baselineBounceWords(uint source, uint index, uint j) {
    return source == kSourceOutput ? gOutputBounceWords(index, j) : gInputBounceWords(index, j);
}

const uint kMaxTaps = 9u;

// Tap j of pixel p (tap 0: p), false outside the image.
bool tapPixel(uvec2 p, uint j, out uvec2 t) {
    t = p;
    if (j == 0u) return true;
    uint n = ((pc.frame * 2u + pc.round) % 1024u) * 16u + j;
    vec2 u = fract(vec2(0.754877669, 0.569840296) * float(n));
    float phi = 2.0 * kPi * u.y;
    ivec2 q = ivec2(p) + ivec2(pc.radius * sqrt(u.x) * vec2(cos(phi), sin(phi)));
    t = uvec2(q);
    return all(greaterThanEqual(q, ivec2(0))) && all(lessThan(q, ivec2(pc.size)));
}

// No surface under the pixel and no volume on its camera ray: nothing to reuse.
bool isBackground(uvec2 pixel, Ray cam) {
    return texelFetch(gPosW, ivec2(pixel), 0).w < 0.0 && !rayMeetsVolumeBounds(cam);
}

void main() {
    uvec2 p = gl_GlobalInvocationID.xy;
    if (any(greaterThanEqual(p, pc.size))) return;
    uint index = p.y * pc.size.x + p.x;
    uint taps = min(pc.neighbours + 1u, kMaxTaps);
    bool last = pc.phase + 1u == taps;
    if (isBackground(p, baselineCameraRay(p, pc.size, pc.frame, pc.seed, false))) {
        BaselineReservoir c = gInputLoad(index);
        if (last) {
            gOutputStore(index, c);
            gOutputCopyBounces(index, baselineExtraBounces(c), kSourceInput, index);
        }
        return;
    }
    // The taps' pixels and confidences (every dispatch finds the same ones).
    uvec2 t[kMaxTaps];
    float M[kMaxTaps];
    float M_sum = 0.0;
    for (uint j = 0u; j < taps; ++j) {
        M[j] = tapPixel(p, j, t[j]) ? gInputLoad(t[j].y * pc.size.x + t[j].x).M : 0.0;
        M_sum += M[j];
    }
    vec4 state = pc.phase == 0u ? vec4(0.0) : gState.s[index];
    ReservoirStream s = ReservoirStream(state.x, 0.0);
    uint truncations = 0u;

    // Tap i's sample in every tap's domain: the Talbot weight's denominator and its target here (p_0).
    uint i = pc.phase;
    uint yIndex = t[i].y * pc.size.x + t[i].x;
    BaselineReservoir y = gInputLoad(yIndex);
    if (M[i] > 0.0 && baselineValid(y)) {
        float denominator = M[i] * y.pHat, p0 = i == 0u ? y.pHat : 0.0;
        [[dont_unroll]] for (uint j = 0u; j < taps; ++j) {
            if (j == i || !(M[j] > 0.0)) continue;
            Ray cam = baselineCameraRay(t[j], pc.size, pc.frame, pc.seed, false);
            vec3 F = baselineContribution(y, uvec2(kSourceInput, yIndex), cam, baselineTTilde(pc.tildeLevel, pc.tildeStep, kPyramidDensity), truncations);
            float pj = isFiniteVec(F) ? baselineTarget(F) : 0.0;
            denominator += M[j] * pj;
            if (j == 0u) p0 = pj;
        }
        float m = M[i] * y.pHat / denominator;
        Rng choice = rngSegment(pathStreamSalted(p, pc.frame, 3u + pc.round, pc.seed, kSaltBaseline), i);
        if (streamCandidate(s, m * p0 * baselineW(y), rngNext(choice))) {
            BaselineReservoir chosen = y;
            chosen.pHat = p0;
            gOutputStore(index, chosen);
            gOutputCopyBounces(index, baselineExtraBounces(y), kSourceInput, yIndex);
        }
        if (i > 0u) {
            atomicAdd(gStats.counters[0], 1u);
            if (!(p0 > 0.0)) atomicAdd(gStats.counters[1], 1u);
        }
    }
    state.x = s.wSum;
    if (last) {
        BaselineReservoir chosen = emptyBaselineReservoir();
        if (state.x > 0.0) chosen = gOutputLoad(index);
        gOutputStore(index, baselineFinish(chosen, state.x, M_sum));
    } else {
        gState.s[index] = state;
    }
    if (truncations > 0u) atomicAdd(gStats.counters[2], truncations);
    GHOST_COUNT_CUTS(gStats.counters, 3u);
}
