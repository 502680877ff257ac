// GhostShift: moves a Ghost ReSTIR sample into another domain (another pixel, or the previous frame's camera) and
// evaluates its target there with the hybrid shift of docs/algorithms.md section 4 (paper section 2.2):
// - Random replay of the prefix: the offset path draws the base path's random numbers (its stream key) from the
//   offset pixel's camera ray through the same sub-pixel position, with the same sampler
//   (path/NullScatteringPath.glsl). Per-segment streams make a different null count in one segment change no other
//   decision (those draws are the segment's ghost tail). Jacobian 1. A sample without a reconnection vertex
//   (GhostReservoir.glsl) is replayed whole.
// - Reconnection at x_k (k >= 2): vertex x'_{k-1} turns toward x_k; the segment is tracked with forced nulls on
//   the base segment's depth sequence with its real-collision depth merged into the first ghost depth (eq. 2); x_k
//   keeps the base's event uniform; past x_k the path leaves along the stored direction. A sample with a cached
//   suffix (GhostReservoir.glsl) stops there: F' = beta'_k suffix, with beta'_k the offset's throughput leaving
//   x_k (all the terms that depend on the way into x_k: the prefix, the reconnection segment's scatter weight, the
//   phase or BSDF value and pdf at x_k); otherwise (`retrace`, or no suffix cached) it draws the same streams
//   again up to the event. Jacobian (eq. 3): J = jacobian' / jacobian with jacobian = p(w|x_{k-1}) mu_bar(x_k)
//   prod P_null G [p(w_k|in_k)], the offset's side computed by the sampler, the base's stored in the reservoir
//   (both as logarithms).
// Light samples and environment directions need no reconnection of their own: lights are sampled by area and the
// environment by direction from the vertex stream alone, so replay reaches the same light point or direction.
// The shift fails (F = 0) when the offset path ends before the event or has another event there, when the
// reconnection is blocked or x_k is no longer a scatter, and when the offset would have chosen another
// reconnection vertex (a replayed pair that qualifies, or a last pair that does not): that keeps the map
// invertible, since the inverse shift applies the same rule to the offset path.
//
// Russian roulette is off in a replay: the target excludes the roulette factor (GhostReservoir.glsl).
// A kernel that includes this file gets its onPathEvent (it must not define another).
#ifndef GHOST_RESTIR_SHIFT_GLSL
#define GHOST_RESTIR_SHIFT_GLSL
// (The kernels include this file first, so the extension comes before any other token.)
#ifdef GHOST_LANE_STATS
#extension GL_KHR_shader_subgroup_arithmetic : require
#endif

// Density lookups as the sample drew them (its settings: trilinear, or stochastic from its walks' own streams),
// and the path code's reconnection (and, built with GHOST_SHIFT_CAMERA_COPY, camera-copy) segments, which kernels
// that only draw paths leave out (NullScatteringPath.glsl).
#define GHOST_REPLAYABLE_LOOKUP
#ifndef GHOST_COLLISION_EMISSION
#define GHOST_SEGMENT_EMISSION  // one medium emission event per segment (path/NullScatteringPath.glsl)
#endif
#define GHOST_SHIFT_PATHS
#include "path/NullScatteringPath.glsl"
#include "restir/GhostReservoir.glsl"

#include "restir/ShiftOutcome.glsl"

#ifdef GHOST_LANE_STATS
#define GHOST_COUNT_LANES(counters, first, pathCounters)                                                       \
    {                                                                                                       \
        uint ghostWork_ = (pathCounters).collisions + (pathCounters).segments;                              \
        uint ghostBusiest_ = subgroupMax(ghostWork_);                                                       \
        GHOST_ADD_COUNT64(counters, (first) + 3u, ghostWork_);                                              \
        if (subgroupElect()) GHOST_ADD_COUNT64(counters, (first) + 5u, ghostBusiest_ * gl_SubgroupSize);   \
    }
#else
#define GHOST_COUNT_LANES(counters, first, pathCounters)
#endif
#define GHOST_COUNT_SHIFT_COST(counters, first, pathCounters)                                                  \
    {                                                                                                       \
        GHOST_COUNT_LANES(counters, first, pathCounters)                                                    \
        if ((pathCounters).segments > 0u) {                                                                 \
            atomicAdd(counters[(first)], 1u);                                                               \
            GHOST_ADD_COUNT64(counters, (first) + 1u, (pathCounters).segments);                             \
        }                                                                                                   \
    }

// What a replay looks for and what it found.
uint gShiftType = 0u, gShiftSegment = 0u, gShiftCollision = 0u, gShiftDepth = 0u, gShiftK = 0u;
uint gShiftLastSegment = 0u;  // the last segment the offset path reported an event on
bool gShiftFound = false, gShiftInvalid = false, gShiftPrevRough = false;
vec3 gShiftF = vec3(0.0), gShiftFsuffix = vec3(0.0), gShiftX = vec3(0.0), gShiftXk = vec3(0.0), gShiftPrevX = vec3(0.0);
ReconnectionRule gShiftRule;

// The reconnection rule on the offset path: no replayed pair may qualify, the pair (x'_{k-1}, x_k) must.
bool shiftCheckVertex(PathEvent e) {
    uint j = e.depth;
    bool rough = reconnectionRough(gShiftRule, e.vertex);
    bool replayed = gShiftK == 0u ? j <= gShiftDepth : j < gShiftK;
    if (replayed && j >= 2u && reconnectionPair(gShiftRule, gShiftPrevRough, gShiftPrevX, rough, e.x)) return false;
    if (gShiftK != 0u && j + 1u == gShiftK && !reconnectionPair(gShiftRule, rough, e.x, true, gShiftXk)) return false;
    if (gShiftK != 0u && j == gShiftK && !rough) return false;
    gShiftPrevX = e.x, gShiftPrevRough = rough;
    return true;
}

bool onPathEvent(PathEvent e) {
    gShiftLastSegment = max(gShiftLastSegment, e.segment);
    if (e.type == kPathVertex && !shiftCheckVertex(e)) {
        gShiftInvalid = true;
        return false;
    }
    if (e.segment > gShiftSegment) return false;  // past the event's segment: it is not on this path
    if (e.segment < gShiftSegment || e.type != gShiftType) return true;
    if (e.type == kPathCollisionEmission && e.collision != gShiftCollision) return e.collision < gShiftCollision;
    gShiftFound = true, gShiftF = e.F / e.rrWeight, gShiftFsuffix = e.Fsuffix, gShiftX = e.x;
    return false;
}

// Shifts the sample `r` to `pixel` of an output of `size` pixels, with this frame's camera or (`previous`) the
// last frame's, with the sampler settings and reconnection rule the sample was drawn with; `retrace`: trace the
// path past x_k again even when the sample caches its suffix (the scene past x_k may differ between the domains).
// The kernel replays density lookups as it was built (GHOST_REPLAY_STOCHASTIC, volume/Volume.glsl): for the lookup
// the plan's Initial pass draws with, so that every sample of a plan has it (a new plan starts with no history); a
// sample drawn with the other one cannot be replayed here and its shift fails. So with its emission events
// (GHOST_COLLISION_EMISSION: one per tentative collision, `Initial.emission: collision`; else one per segment).
ShiftResult ghostShift(GhostReservoir r, uvec2 pixel, uvec2 size, bool previous, bool retrace,
                       inout PathCounters counters) {
    if (reservoirStochasticLookup(r) != gLookupStochastic) return noShift();
    if (reservoirCollisionEmission(r) != gCollisionEmission) return noShift();
#ifndef GHOST_SHIFT_CAMERA_COPY
    if (reservoirCameraMode(r) != kCameraReplay) return noShift();  // a kernel built for a plan of replayed cameras
#endif
    PathParams params = pathParams(reservoirMaxBounces(r), reservoirMisMode(r), false, false);
    gShiftK = reservoirK(r);
    if (gShiftK != 0u) {
        params.reconnectDepth = gShiftK, params.reconnectX = r.xk, params.reconnectDir = r.wk;
        params.reconnectHasDir = reservoirHasDirOut(r);
        params.reconnectSurface = (reservoirFlags(r) & kReservoirSurfaceXk) != 0u;
        params.reconnectNulls = reservoirBaseNulls(r);
        params.reconnectStop = reservoirHasSuffix(r) && !retrace;
    }
    params.cameraMode = reservoirCameraMode(r), params.cameraT = r.t1, params.cameraNulls = reservoirCameraNulls(r);
    gShiftType = reservoirEventType(r), gShiftSegment = reservoirSegment(r), gShiftCollision = r.collision;
    gShiftDepth = reservoirPathLength(r), gShiftXk = r.xk, gShiftRule = reservoirRule(r);
    gShiftFound = false, gShiftInvalid = false, gShiftPrevRough = false, gShiftLastSegment = 0u;
    gShiftF = vec3(0.0), gShiftFsuffix = vec3(0.0), gShiftX = vec3(0.0), gShiftPrevX = vec3(0.0);
    gPathSuffixDepth = gShiftK;
    Rng path;
    path.key = r.pathKey, path.counter = 0u;
    traceNullScatteringPath(path, pathCameraRayOf(path, pixel, size, previous), params, counters);

    ShiftResult s;
    s.F = vec3(0.0), s.x = gShiftX, s.jacobian = 0.0, s.J = 0.0;
    s.nulls = gReconnect.nulls, s.tauToEnd = gReconnect.tauToEnd, s.tauPastEnd = gReconnect.tauPastEnd;
    s.suffix = r.suffix;
    if (params.reconnectStop) {
        // Stopped after leaving x_k: the event is where the cached suffix says.
        gShiftFound = gReconnect.reached, gShiftF = gReconnect.betaOut * r.suffix, gShiftX = r.x;
    } else if (reservoirHasSuffix(r)) {
        s.suffix = gShiftFsuffix;  // retraced: the suffix as the offset domain has it
    }
    bool ok = gShiftFound && !gShiftInvalid && isFiniteVec(gShiftF);
    if (reservoirHasJacobian(r)) {
        s.jacobian = gReconnect.logJacobian;
        s.J = exp(gReconnect.logJacobian - r.jacobian);
        ok = ok && (gShiftK == 0u || gReconnect.reached) && s.J > 0.0 && !isinf(s.J) && !isnan(s.J) &&
             !isinf(s.jacobian);
    } else {
        s.J = 1.0;
    }
    if (ok) s.F = gShiftF;
    else s.J = 0.0;
    // Why it failed, first cause first.
    if (ok) s.outcome = kShiftSuccess;
    else if (gShiftInvalid) s.outcome = kShiftRuleChanged;
    else if (gReconnect.failure == kReconnectBlocked) s.outcome = kShiftBlocked;
    else if (gReconnect.failure == kReconnectNotScatter) s.outcome = kShiftNotScatter;
    else if (gReconnect.failure == kReconnectNoDirection) s.outcome = kShiftBadJacobian;
    else if (gShiftFound && isFiniteVec(gShiftF)) s.outcome = kShiftBadJacobian;
    else if (gShiftLastSegment < gShiftSegment) s.outcome = kShiftEndedEarly;
    else s.outcome = kShiftOtherEvent;
    return s;
}

#endif
