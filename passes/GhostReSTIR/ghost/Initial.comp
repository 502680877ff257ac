#version 460
// GhostReSTIR-Initial kernel: one null-scattering path per pixel from the shared sampler; every contribution event
// is a candidate in primary sample space with RIS weight w = luminance(F) (F with the roulette factor: the PSS
// source pdf of the event is the roulette's survival probability, so w = p_hat / p_source), kept by weighted
// reservoir sampling. The reservoir stores F without the roulette factor and W = w_sum / p_hat(Y) (M = 1).
// With pc.paths = N > 1 the pass dispatches N times, dispatch j tracing path j of the pixel (its own stream, whose
// key the reservoir keeps when it chooses one of its events): N identical techniques, each candidate's MIS weight
// 1 / N, so w = luminance(F) / N; the weighted reservoir sampling goes on across the dispatches (its weight sum and
// the candidates' summed F / N, the expected estimate, kept in gState between them), and M = N.
// It also finds the path's reconnection vertex x_k for the hybrid shift (GhostReservoir.glsl): the first k >= 2
// whose pair (x_{k-1}, x_k) is a reconnection pair, with this domain's side of the Jacobian; a chosen event
// reconnects there when x_k is before it (k <= the event's depth). With pc.cameraCopy it records how the camera
// segment ended (GhostReservoir.glsl `camera`: at a medium vertex x_1 at distance t_1, or with no real collision)
// and this domain's side of that shift's Jacobian; a sample whose event is emission at a tentative collision of the
// camera segment keeps random replay there. A chosen event past x_k caches its suffix, the factor of F past x_k
// (PathEvent.Fsuffix from x_k on: NullScatteringPath.glsl gPathSuffixDepth), except an emitter reached straight
// from x_k. Built with GHOST_REPLAY_STOCHASTIC (`lookup: stochastic`) the path's density lookups are stochastic,
// drawn from its walks' own streams so that every shift replays them (volume/Volume.glsl); the settings word tells
// the shifts.
#define GHOST_REPLAYABLE_LOOKUP
#ifndef GHOST_COLLISION_EMISSION
#define GHOST_SEGMENT_EMISSION  // one medium emission event per segment (path/NullScatteringPath.glsl)
#endif
#include "path/NullScatteringPath.glsl"
#include "restir/GhostReservoir.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, std430) buffer Reservoirs { GhostReservoir r[]; } gReservoirs;
// [0] paths, [1] discarded (non-finite) candidates, [2] majorant violations, [3] [4] tentative collisions (64-bit),
// [5 + b] paths cut by limits.glsl reason bit b, then the kept samples by reconnection index k (0, 2, 3, >= 4) and
// by camera word (kCameraReplay, kCameraToVolume, kCameraThrough), then of the k = 0 ones those whose event comes
// before a second vertex (no pair to reconnect: the rule cannot apply), and the samples with a cached suffix.
const uint kSampleStats = 5u + kCutCount;
layout(set = 0, binding = 1, std430) buffer Stats { uint counters[kSampleStats + 9u]; } gStats;
// pc.paths > 1: per pixel between the dispatches, the candidates' summed F / N (xyz) and their weights' sum (w).
layout(set = 0, binding = 2, std430) buffer State { vec4 s[]; } gState;
layout(push_constant) uniform Push {
    uvec2 size;
    uint frame;
    uint seed;
    uint maxBounces;
    uint misMode;
    uint shift;
    float nearField;
    float maxAbsG;
    float minRough;
    uint cameraCopy;  // 1: the camera segment shifts by keeping its end (cameraShift: copy)
    uint pathIndex;   // this dispatch's path, 0 .. paths - 1
    uint paths;
} pc;

ReservoirStream gStream = ReservoirStream(0.0, 0.0);
Rng gChoice;
GhostReservoir gR;
uint gDiscarded = 0u;
vec3 gSumF = vec3(0.0);  // the sum of the candidates' F / N (the paths' mean contribution: the expected estimate)
float gInvPaths = 1.0;
uvec4 gPathKey = uvec4(0u);  // the key of this dispatch's path

// The path's reconnection vertex so far (k = 0: none yet) and the vertex before the current one.
ReconnectionRule gRule;
uint gK = 0u, gNk = 0u;
bool gSurfaceK = false, gHaveWk = false, gPrevRough = false;
vec3 gXk = vec3(0.0), gWk = vec3(0.0), gPrevX = vec3(0.0);
float gJacK = 0.0, gPdfWk = 1.0;  // gJacK: log of the base's side of the Jacobian at x_k
// The camera segment as it ended at x_1 (gHaveX1): the camera word, t_1 and the log of its Jacobian side.
bool gHaveX1 = false;
uint gCamera = 0u;
float gT1 = 0.0, gJacCamera = 0.0;

// The camera word of a sample whose event is e (kCameraReplay without pc.cameraCopy), with t_1 and its Jacobian side.
uint cameraOf(PathEvent e, out float t1, out float jac) {
    t1 = gT1, jac = gJacCamera;
    if (pc.cameraCopy == 0u || gScene.volumeCount == 0u) return packCamera(kCameraReplay, 0u);
    if (gHaveX1) return gCamera;
    // The event ends the camera segment before any vertex: a light, an emissive surface or the environment seen
    // through the medium keep their open end; emission at a tentative collision of the segment is replayed.
    if (e.type == kPathCollisionEmission) return packCamera(kCameraReplay, 0u);
    t1 = 0.0, jac = e.logP_null;
    return packCamera(kCameraThrough, e.nulls);
}

void noteCameraSegment(PathEvent e) {
    gHaveX1 = true;
    if (e.vertex.surface) {
        gCamera = packCamera(kCameraThrough, e.nulls), gT1 = 0.0, gJacCamera = e.logP_null;
        return;
    }
    DensityLookup density = densityLookup(sceneVolume(0u));
    Rng path;
    path.key = gPathKey, path.counter = 0u;
    pathLookupWalk(path, 0u), densityLookupAt(e.nulls);  // the lookup the real collision x_1 drew
    gCamera = packCamera(kCameraToVolume, e.nulls), gT1 = distance(e.prevX, e.x);
    gJacCamera = e.logP_null + log(trackSigmaT(density, e.x));
}

void noteVertex(PathEvent e) {
    bool rough = reconnectionRough(gRule, e.vertex);
    if (gK == 0u && e.depth >= 2u && reconnectionPair(gRule, gPrevRough, gPrevX, rough, e.x)) {
        float d = distance(e.x, gPrevX);
        gK = e.depth, gXk = e.x, gNk = e.nulls, gSurfaceK = e.vertex.surface;
        gPathSuffixDepth = gK;  // the sampler tracks the throughput past x_k from here (PathEvent.Fsuffix)
        gJacK = log(e.dirPdf) + e.logP_null + log(gSurfaceK ? abs(dot(e.vertex.ng, e.dIn)) : e.mu_bar) - 2.0 * log(d);
    }
    gPrevX = e.x, gPrevRough = rough;
}

bool onPathEvent(PathEvent e) {
    // The direction out of x_k: the first event on segment k arrives along it.
    if (gK != 0u && !gHaveWk && e.segment == gK) gWk = e.dIn, gPdfWk = e.dirPdf, gHaveWk = true;
    if (e.type == kPathVertex) {
        if (e.depth == 1u && pc.cameraCopy != 0u && gScene.volumeCount > 0u) noteCameraSegment(e);
        noteVertex(e);
        return true;
    }
    if (!isFiniteVec(e.F)) {
        gDiscarded++;
        return true;
    }
    float w = ghostTargetPdf(e.F) * gInvPaths;
    // The expected estimate of the choice: sum_e w_e (e.F / p(e.F)) = sum_e e.F / N.
    if (w > 0.0) gSumF += e.F * gInvPaths;
    if (streamCandidate(gStream, w, rngNext(gChoice))) {
        gR.pathKey = gPathKey;
        gR.F = e.F / e.rrWeight;
        gR.event = packReservoirEvent(e.type, e.segment, e.depth, kReservoirValid);
        gR.collision = e.type == kPathCollisionEmission ? e.collision : 0u;
        gR.x = e.x;
        bool reconnects = gK != 0u && gK <= e.depth;
        bool pastXk = reconnects && e.segment >= gK;
        gR.recon = reconnects ? packReconnection(gK, pastXk, gNk) : 0u;
        gR.xk = reconnects ? gXk : vec3(0.0);
        gR.wk = pastXk ? gWk : vec3(0.0);
        float jacCamera;
        gR.camera = cameraOf(e, gR.t1, jacCamera);
        gR.jacobian = (reconnects ? gJacK + (pastXk ? log(gPdfWk) : 0.0) : 0.0) +
                      (reservoirCameraMode(gR) != kCameraReplay ? jacCamera : 0.0);
        setReservoirFlag(gR, kReservoirSurfaceXk, reconnects && gSurfaceK);
        // The suffix past x_k (not for an emitter reached straight from x_k: its MIS weight holds x_k's pdf).
        bool fromXk = e.segment == gK && (e.type == kPathEmitterHit || e.type == kPathEnvironment);
        bool cached = pastXk && !fromXk && isFiniteVec(e.Fsuffix);
        gR.suffix = cached ? e.Fsuffix : vec3(0.0);
        setReservoirFlag(gR, kReservoirCachedSuffix, cached);
    }
    return true;
}

void main() {
    uvec2 p = gl_GlobalInvocationID.xy;
    if (any(greaterThanEqual(p, pc.size))) return;
    uint index = p.y * pc.size.x + p.x;
    Rng path = pathStreamSalted(p, pc.frame, pc.pathIndex, pc.seed, kSaltReSTIRInitial);
    gChoice = rngSegment(pathStreamSalted(p, pc.frame, 0u, pc.seed, kSaltReSTIRReuse), pc.pathIndex);
    gPathKey = path.key;
    gInvPaths = 1.0 / float(max(pc.paths, 1u));
    if (pc.pathIndex == 0u) {
        gR = emptyReservoir();
        gR.pathKey = path.key;
        gR.settings = packReservoirSettings(pc.maxBounces, pc.misMode, pc.shift, pc.cameraCopy != 0u,
                                           gLookupStochastic, gCollisionEmission);
        gR.nearField = pc.nearField, gR.rough = packUnorm2x16(vec2(pc.maxAbsG, pc.minRough));
    } else {
        // The reservoir so far (the candidate chosen among the earlier paths' events) and its sums.
        gR = gReservoirs.r[index];
        vec4 state = gState.s[index];
        gSumF = state.xyz, gStream.wSum = state.w;
    }
    gRule = reservoirRule(gR);
    PathParams params = pathParams(pc.maxBounces, pc.misMode, false, true);
    PathCounters counters = pathCountersInit();
    traceNullScatteringPath(path, pathCameraRay(path, p, pc.size), params, counters);
    atomicAdd(gStats.counters[0], 1u);
    if (gDiscarded > 0u) atomicAdd(gStats.counters[1], gDiscarded);
    if (counters.violations > 0u) atomicAdd(gStats.counters[2], counters.violations);
    GHOST_ADD_COUNT64(gStats.counters, 3u, counters.collisions);
    GHOST_COUNT_CUTS(gStats.counters, 5u);
    if (pc.pathIndex + 1u < pc.paths) {
        gReservoirs.r[index] = gR;
        gState.s[index] = vec4(gSumF, gStream.wSum);
        return;
    }

    gR.M = float(max(pc.paths, 1u));
    gR.pHat = ghostTargetPdf(gR.F);
    if (gStream.wSum > 0.0 && gR.pHat > 0.0 && isFiniteVec(gR.F)) {
        gR.W = gStream.wSum / gR.pHat;
        setReservoirColour(gR, gSumF, true);  // the paths' whole contribution (GhostReservoir.glsl colour)
        setReservoirColourPaths(gR, gR.M);    // a mean over N paths
    } else {
        // No contribution: an empty sample that still counts as its paths (M = N).
        gR.F = vec3(0.0), gR.W = 0.0, gR.pHat = 0.0;
        gR.event = packReservoirEvent(0u, 0u, 0u, 0u);
        gR.recon = 0u, gR.jacobian = 0.0, gR.camera = 0u, gR.t1 = 0.0, gR.suffix = vec3(0.0);
    }
    gReservoirs.r[index] = gR;

    if (reservoirValid(gR)) {
        uint k = reservoirK(gR);
        atomicAdd(gStats.counters[kSampleStats + (k == 0u ? 0u : min(k, 4u) - 1u)], 1u);
        atomicAdd(gStats.counters[kSampleStats + 4u + min(reservoirCameraMode(gR), 2u)], 1u);
        if (k == 0u && reservoirPathLength(gR) < 2u) atomicAdd(gStats.counters[kSampleStats + 7u], 1u);
        if (reservoirHasSuffix(gR)) atomicAdd(gStats.counters[kSampleStats + 8u], 1u);
    }
}
