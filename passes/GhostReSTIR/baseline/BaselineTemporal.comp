#version 460
// GhostReSTIR-Temporal kernel, method baseline (Lin et al. 2021, TemporalReuse.cs.slang): combines this frame's
// reservoir of each pixel with last frame's reservoir of the pixel its sample's first vertex reprojects to (with
// last frame's camera; a sample without a volume vertex reprojects by the G-buffer's motion vector). The shift
// copies the light sample and moves the vertex to this pixel's camera ray at the distance the previous vertex has
// from this frame's camera (the release's depth conversion; the Jacobian is taken as 1, exact for a static camera).
// Talbot MIS over {current, previous}, the previous confidence capped at pc.maxHistory x the current one:
//   m_c(y_c) = M_c p_c(y_c) / (M_c p_c(y_c) + M_p p_p(y_c')),  m_p(y_p) = M_p p_p(y_p) / (M_c p_c(y_p') + M_p p_p(y_p))
// where p_p is the target in last frame's domain: that pixel's camera ray under last frame's camera and last frame's
// density (the pyramid's previous copy; this is the history the Baseline must keep for animated volumes), and
// p_p(y_p) is the target the previous reservoir stored. Targets use T~ (pc.tildeLevel, pc.tildeStep).
#include "restir/BaselineTarget.glsl"
#include "restir/ResamplingMis.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 3) uniform sampler2D gMotion;
// [0] pixels with a previous sample, [1] shifts of the previous sample that failed, [2] walks truncated,
// [3 + b] pixels with a cut of limits.glsl reason bit b.
layout(set = 0, binding = 4, std430) buffer Stats { uint counters[3 + kCutCount]; } gStats;
layout(push_constant) uniform Push {
    uvec2 size;
    uint frame;
    uint seed;
    uint historyValid;
    float maxHistory;
    uint tildeLevel;
    float tildeStep;
    uint maxBounces;  // the reservoirs' B (their stride)
} pc;
BASELINE_RESERVOIRS(0, Current, gCurrent, pc.maxBounces)
BASELINE_RESERVOIRS(1, Previous, gPrevious, pc.maxBounces)
const uint kSourceCurrent = 0u, kSourcePrevious = 1u;
uvec3 baselineBounceWords(uint source, uint index, uint j) {
    return source == kSourcePrevious ? gPreviousBounceWords(index, j) : gCurrentBounceWords(index, j);
}

// The distance from `origin` of the first vertex of sample r on camera ray `from` (no vertex: none); its extra
// bounces are copied as they are.
float baselineDepthFrom(BaselineReservoir r, Ray from, vec3 origin) {
    return baselineHasVertex(r) ? length(from.o + r.depth * from.d - origin) : kBaselineNoVertex;
}

void main() {
    uvec2 p = gl_GlobalInvocationID.xy;
    if (any(greaterThanEqual(p, pc.size)) || pc.historyValid == 0u) return;
    uint index = p.y * pc.size.x + p.x;
    BaselineReservoir c = gCurrentLoad(index);
    Ray camC = baselineCameraRay(p, pc.size, pc.frame, pc.seed, false);

    // Reproject the first vertex (or follow the motion vector).
    vec2 prevPos;
    if (baselineHasVertex(c)) {
        float w;
        prevPos = cameraProjectToPixel(gScene.camera.prevViewProj, camC.o + c.depth * camC.d, gScene.camera.resolution, w) *
                  vec2(pc.size) / gScene.camera.resolution;
        if (!(w > 0.0)) return;
    } else {
        prevPos = vec2(p) + 0.5 + texelFetch(gMotion, ivec2(p), 0).xy;
    }
    ivec2 q = ivec2(floor(prevPos));
    if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, ivec2(pc.size)))) return;
    uint prevIndex = uint(q.y) * pc.size.x + uint(q.x);
    BaselineReservoir prev = gPreviousLoad(prevIndex);
    Ray camP = baselineCameraRay(uvec2(q), pc.size, pc.frame - 1u, pc.seed, true);
    float M_c = c.M, M_p = min(prev.M, pc.maxHistory * c.M);
    bool curValid = baselineValid(c), prevValid = baselineValid(prev);

    // Shifts: job 0 the previous sample into this domain, job 1 this sample into last frame's domain.
    BaselineReservoir yp = prev, yc = c;
    yp.depth = baselineDepthFrom(prev, camP, camC.o);
    yc.depth = baselineDepthFrom(c, camC, camP.o);
    float pc_yp = 0.0, pp_yc = 0.0;
    uint truncations = 0u;
    [[dont_unroll]] for (uint job = 0u; job < 2u; ++job) {
        if (!(job == 0u ? prevValid : curValid)) continue;
        BaselineTr m = baselineTTilde(pc.tildeLevel, pc.tildeStep, job == 0u ? kPyramidDensity : kPyramidPreviousDensity);
        uvec2 ref = job == 0u ? uvec2(kSourcePrevious, prevIndex) : uvec2(kSourceCurrent, index);
        vec3 F = baselineContribution(job == 0u ? yp : yc, ref, job == 0u ? camC : camP, m, truncations);
        float t = isFiniteVec(F) ? baselineTarget(F) : 0.0;
        if (job == 0u) pc_yp = t;
        else pp_yc = t;
    }

    // Talbot MIS, resampling weights m p_c W, and the choice.
    Rng choice = rngSegment(pathStreamSalted(p, pc.frame, 2u, pc.seed, kSaltBaseline), 0u);
    float w_c = curValid ? balanceWeight2(M_c, c.pHat, M_p, pp_yc) * c.pHat * baselineW(c) : 0.0;
    float w_p = prevValid ? balanceWeight2(M_p, prev.pHat, M_c, pc_yp) * pc_yp * baselineW(prev) : 0.0;
    ReservoirStream s = ReservoirStream(0.0, 0.0);
    BaselineReservoir chosen = c;
    streamCandidate(s, w_c, rngNext(choice));
    bool tookPrevious = streamCandidate(s, w_p, rngNext(choice));
    if (tookPrevious) {
        chosen = yp;
        chosen.pHat = pc_yp;
    }
    BaselineReservoir out_ = baselineFinish(chosen, s.wSum, M_c + M_p);
    bool failed = prevValid && !(pc_yp > 0.0);
    setBaselineFlag(out_, kBaselineShiftFailed, failed);
    if (tookPrevious) gCurrentCopyBounces(index, baselineExtraBounces(yp), kSourcePrevious, prevIndex);
    gCurrentStore(index, out_);

    if (prevValid) atomicAdd(gStats.counters[0], 1u);
    if (failed) atomicAdd(gStats.counters[1], 1u);
    if (truncations > 0u) atomicAdd(gStats.counters[2], truncations);
    GHOST_COUNT_CUTS(gStats.counters, 3u);
}
