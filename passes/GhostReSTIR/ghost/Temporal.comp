#version 460
// GhostReSTIR-Temporal kernel: combines this frame's reservoir of each pixel with last frame's reservoir of the
// pixel it reprojects to (the G-buffer's motion vector), shifted into this pixel's domain by the hybrid shift
// (restir/GhostShift.glsl; targets in another domain times the shift's Jacobian). Generalized balance heuristic over {current, previous} with confidences
// M_c and M_p = min(M_prev, cap * M_c):
//   m_c(y_c) = M_c p_c(y_c) / (M_c p_c(y_c) + M_p p_p(y_c') J'),  m_p(x_p) = M_p p_p(y_p) / (M_c p_c(x_p) J + M_p p_p(y_p))
// with x_p the previous sample shifted here under this frame's camera and y_c' the current one shifted to the
// previous pixel under last frame's camera. The previous domain's target p_p is evaluated by the host's choice
// (GhostReSTIRTemporal.h, previousVolume):
// - exact (default): phase 0 runs with last frame's volume buffers bound (SceneGpu::bindPrevious), so p_p(y_c') J'
//   is the previous domain's own, and p_p(y_p) and y_p's Jacobian side are the stored ones (computed last frame);
// - current (pc.reevaluatePrevious): this frame's volume stands in for last frame's (docs/algorithms.md section 4,
//   [open]); phase 1 replays p_p(y_p) and y_p's Jacobian side the same way, so both weights use the same p_p and
//   sum to one; the resampling weight's Jacobian keeps the side stored with x_p, the map's true base side. Where
//   the medium changed, p_p can then be non-zero for a y the previous frame could not produce, which credits the
//   previous technique with mass it never delivers (the bias GhostReSTIRTest measures).
// For a static volume both are the same and phase 1 is skipped.
// Under a still camera and medium (the host's staticShift: identity) the host runs ghost/TemporalIdentity.comp
// instead, which traces nothing.
// A background pixel (no surface and no medium on its camera ray: GBuffer.posW, gbuffer.glsl) sees the environment
// alone, so its own estimate has no variance (but for the environment's variation over the pixel): it reuses a
// previous sample only when that was stored at a background pixel too (kReservoirBackground, set here on every
// output), else keeps this frame's, since a medium pixel's sample would bring its W's noise in (under camera motion
// the previous pixel often saw the medium). Whether the previous technique exists is so a function of the two
// frames' geometry, never of a sample.
// The host dispatches the kernel once per shift (pc.phase); one call of the path code in the kernel.
#include "restir/GhostShift.glsl"
#include "gbuffer.glsl"
#include "TemporalCombine.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
// This frame's reservoirs, combined in place (each thread reads and writes its own pixel only).
layout(set = 0, binding = 0, std430) buffer Current { GhostReservoir r[]; } gCurrent;
layout(set = 0, binding = 1, std430) readonly buffer Previous { GhostReservoir r[]; } gPrevious;
layout(set = 0, binding = 3) uniform sampler2D gMotion;
layout(set = 0, binding = 5) uniform sampler2D gPosW;
// Per pixel between phases: x = p_p(y_c') J', y = p_p(y_p), z = log of y_p's Jacobian side (previous domain).
layout(set = 0, binding = 2, std430) buffer State { vec4 s[]; } gState;
// [0] pixels with a previous sample, [1] shifts of the previous sample that failed, [2] [3] collisions (64-bit),
// [4 + b] replays cut by limits.glsl reason bit b, [4 + kCutCount] previous samples that reconnect, [5 + kCutCount]
// of them failed; from 6 + kCutCount the outcomes of the previous samples shifted here (GHOST_COUNT_SHIFT,
// kShiftStatsWords words), then those of the current samples shifted to the previous pixel (the inverse shifts).
// Then the cost of the shifts from kReuseCost (GHOST_COUNT_SHIFT_COST: shifts traced, the segments they traced, lanes).
layout(set = 0, binding = 4, std430) buffer Stats { uint counters[kReuseStatsWords]; } gStats;
layout(push_constant) uniform Push {
    uvec2 size;
    uint frame;
    uint seed;
    uint historyValid;
    uint reevaluatePrevious;  // 1: replay p_p(y_p) (the volume changes between frames)
    float maxHistory;         // previous M capped at maxHistory * M_c
    uint phase;               // 0, 1 (only when reevaluatePrevious), 2
    uint retraceSuffix;       // 1: trace the path past x_k again (the medium changed, or suffix: retrace)
    uint expected;            // keep the expected estimate's colour (Temporal `estimate: expected`)
    uint defensive;           // Temporal `mis: defensive` (TemporalCombine.glsl)
} pc;

void main() {
    uvec2 p = gl_GlobalInvocationID.xy;
    if (any(greaterThanEqual(p, pc.size))) return;
    uint index = p.y * pc.size.x + p.x;
    bool background = gbufferIsBackground(texelFetch(gPosW, ivec2(p), 0).w);
    GhostReservoir c = gCurrent.r[index];
    vec2 prevPos = vec2(p) + 0.5 + texelFetch(gMotion, ivec2(p), 0).xy;
    ivec2 q = ivec2(floor(prevPos));
    bool onImage = all(greaterThanEqual(q, ivec2(0))) && all(lessThan(q, ivec2(pc.size)));
    GhostReservoir prev = emptyReservoir();
    if (pc.historyValid != 0u && onImage) prev = gPrevious.r[uint(q.y) * pc.size.x + uint(q.x)];
    // No previous technique: no history, the previous pixel off the image, or a background pixel whose previous
    // sample was not stored at one. This frame's sample stays, flagged as this pixel is.
    if (pc.historyValid == 0u || !onImage || (background && (reservoirFlags(prev) & kReservoirBackground) == 0u)) {
        if (pc.phase == 2u && pc.historyValid != 0u && !onImage)
            atomicAdd(gStats.counters[kReuseForwardShifts + kShiftNoNeighbour], 1u);
        if (pc.phase == 2u) setReservoirFlag(c, kReservoirBackground, background), gCurrent.r[index] = c;
        return;
    }
    PathCounters counters = pathCountersInit();

    // One shift per dispatch (a loop around several would itself be a top-level loop the driver's limit cuts,
    // limits.glsl): phase 0 the current sample to the previous pixel under last frame's camera (p_p(y_c') J');
    // phase 1, only when the volume changed, the previous sample at its own pixel under last frame's camera (the
    // previous domain's target and Jacobian side with this frame's volume); phase 2 the previous sample here, then
    // the weights. gState carries the first two results.
    bool prevValid = reservoirValid(prev), curValid = reservoirValid(c);
    vec4 state = pc.phase == 0u ? vec4(0.0, prev.pHat, prev.jacobian, 0.0) : gState.s[index];
    // The one call of the path code (each call site inlines a whole path).
    ShiftResult sh;
    sh.F = vec3(0.0), sh.J = 0.0, sh.jacobian = 0.0;
    if (pc.phase == 0u ? curValid : prevValid)
        sh = ghostShift(pc.phase == 0u ? c : prev, pc.phase < 2u ? uvec2(q) : p, pc.size, pc.phase < 2u,
                        pc.retraceSuffix != 0u, counters);
    if (pc.phase < 2u) {
        if (pc.phase == 0u) state.x = ghostTargetPdf(sh.F) * sh.J;
        else if (prevValid) state.y = ghostTargetPdf(sh.F), state.z = sh.jacobian;
        if (pc.phase == 0u && curValid) {
            GHOST_COUNT_SHIFT(gStats.counters, kReuseInverseShifts, sh.outcome, reservoirHasJacobian(c), c.pHat, state.x);
        }
        gState.s[index] = state;
        GHOST_ADD_COUNT64(gStats.counters, 2u, counters.collisions);
        GHOST_COUNT_CUTS(gStats.counters, 4u);
        GHOST_COUNT_SHIFT_COST(gStats.counters, kReuseCost, counters);
        return;
    }
    float pp_yc = state.x, pp_yp = state.y, jacobianPrev = state.z;  // jacobianPrev: a log, as stored
    ShiftResult s_p = sh;
    // p_c(T(x_p)) |J| for the resampling weight (J against the side stored when x_p was drawn), and for the MIS
    // weight against the previous domain's side evaluated as the canonical's inverse shift evaluates it.
    float pc_xp = ghostTargetPdf(s_p.F) * s_p.J;
    float J_mis = !reservoirHasJacobian(prev) || !(s_p.J > 0.0) ? s_p.J : exp(s_p.jacobian - jacobianPrev);
    float pc_xp_mis = ghostTargetPdf(s_p.F) * J_mis;

    // Resampling weights and the choice (TemporalCombine.glsl).
    gCurrent.r[index] = temporalCombine(c, prev, shiftedReservoir(prev, s_p), pc.maxHistory, pp_yc, pp_yp, pc_xp,
                                        pc_xp_mis, p, pc.frame, pc.seed, background, false, pc.expected != 0u,
                                        pc.defensive != 0u);

    bool failed = prevValid && !(pc_xp > 0.0);
    if (prevValid) {
        GHOST_COUNT_SHIFT(gStats.counters, kReuseForwardShifts, s_p.outcome, reservoirHasJacobian(prev), prev.pHat, pc_xp);
    }
    if (prevValid) atomicAdd(gStats.counters[0], 1u);
    if (failed) atomicAdd(gStats.counters[1], 1u);
    if (prevValid && reservoirK(prev) != 0u) {
        atomicAdd(gStats.counters[4u + kCutCount], 1u);
        if (failed) atomicAdd(gStats.counters[5u + kCutCount], 1u);
    }
    GHOST_ADD_COUNT64(gStats.counters, 2u, counters.collisions);
    GHOST_COUNT_CUTS(gStats.counters, 4u);
    GHOST_COUNT_SHIFT_COST(gStats.counters, kReuseCost, counters);
}
