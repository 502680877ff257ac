// NullScatteringPath: the one null-scattering path sampler every method calls (docs/algorithms.md sections 2 and 4):
// pbrt-v4's VolPathIntegrator with grey extinction (so r_u and r_l are scalars). Delta tracking over the majorant
// grid with per-segment streams (pathStreams.glsl), emission at every tentative collision, next-event estimation
// with ratio-tracked shadow rays under the null-scattering MIS against phase / BSDF sampling, quad lights,
// emissive triangles and the environment, Russian roulette after the second bounce. A regular-tracking mode
// (voxel DDA over the nearest-lookup density) is there for comparison.
//
// How a caller sees a path. The sampler reports every event to a function the including kernel defines:
//
//     bool onPathEvent(PathEvent e);   // return false to end the path there
//
// (declared here, defined by the kernel after the #include). Contribution events carry F, the event's RGB
// contribution already divided by the sampling pdf and weighted by its MIS weight, so the sum of F over a path
// is the path tracer's estimate; the PathTracer sums them, ReSTIR Initial runs weighted reservoir sampling over
// them, and a shift replays a stored path from another pixel and stops at the event it needs. kPathVertex events
// (F = 0) announce each real scattering vertex before it scatters, with the data of the segment that ended
// there, so a shift can stop at a vertex or check it. A callback was chosen over an event array because a path
// has no bound on its events (one per emitting tentative collision) and because a replay may stop early.
//
// Inputs are arguments only: the path's stream set (Rng path: every decision draws from a stream derived from
// it, so the same `path` from another pixel's camera ray is a random replay), the start ray, and PathParams.
// No push constants of any pass are read. Safety limits note their cuts in gWalkCuts (limits.glsl), and so does
// the driver's loop limit (checked after the nested loops of every segment and shadow ray).
#ifndef GHOST_NULL_SCATTERING_PATH_GLSL
#define GHOST_NULL_SCATTERING_PATH_GLSL

#include "camera.glsl"
#include "directLighting.glsl"
#include "path/CameraSegment.glsl"
#include "pathStreams.glsl"
#include "scene/Emission.glsl"
#include "scene/Surface.glsl"

// Segments one path may take (every segment but the last ends at a scattering vertex, so maxBounces bounds it
// first; kCutSegments when reached).
const uint kMaxPathSegments = 4096u;

// How to trace.
struct PathParams {
    uint maxBounces;  // real scattering vertices per path (volume or surface)
    uint misMode;     // kMisNee, kMisPhase or kMisBoth (directLighting.glsl)
    bool regular;     // regular tracking (voxel DDA, nearest density) instead of delta / ratio tracking
    bool roulette;    // Russian roulette after the second vertex (off for a shift's replay: the target excludes it)
    // Reconnection (a hybrid shift's offset path, docs/algorithms.md section 4; reconnectDepth 0: none). Segments before
    // reconnectDepth - 1 replay the path's streams; vertex reconnectDepth - 1 turns toward reconnectX instead of
    // sampling a direction; the segment to reconnectX is tracked with every collision forced null on the ghost-
    // reparameterized depth sequence of the stored segment (reconnectNulls: the base segment's null count, where
    // its real collision depth is merged into the first ghost depth; a surface end merges nothing); the vertex at
    // reconnectX is real (a volume vertex keeps the base's event uniform and the shift fails when that is no
    // longer a scatter); with reconnectHasDir it leaves along reconnectDir (the base's direction out of it).
    uint reconnectDepth;
    vec3 reconnectX;
    vec3 reconnectDir;
    bool reconnectHasDir;
    bool reconnectSurface;
    uint reconnectNulls;
    // With reconnectHasDir: the path ends once it has left x_k (the sample's cached suffix stands for the rest,
    // restir/GhostReservoir.glsl), with no NEE at x_k; gReconnect.betaOut has the throughput leaving x_k.
    bool reconnectStop;
    // The camera segment of a shifted sample (path/CameraSegment.glsl; kCameraReplay: traced as any segment):
    // cameraT is the base's distance of x_1 along the camera ray (kCameraToVolume), cameraNulls the base segment's
    // null count (where its real-collision depth is merged into the first ghost depth).
    uint cameraMode;
    float cameraT;
    uint cameraNulls;
};

// What the reconnection of a path found (set by traceNullScatteringPath when PathParams.reconnectDepth != 0).
struct PathReconnection {
    bool reached;      // the path arrived at the reconnection vertex (and, with a direction, left it)
    float logJacobian; // log of this domain's side of eq. 3: p(w'|x'_{k-1}) mu_bar(x_k) prod P_null' G' [p(w_k|in'_k)]
                       // (logarithms: null products and 1 / d^2 leave float's range in dense media)
    uint nulls;        // forced nulls on the offset segment
    float tauToEnd;    // the crossing element's part up to x_k (the offset's real-collision depth) and past it
    float tauPastEnd;
    uint failure;      // why the reconnection failed (kReconnect*)
    vec3 betaOut;      // the throughput leaving x_k along reconnectDir (0 until then)
};
PathReconnection gReconnect;
const uint kReconnectOk = 0u;          // reached x_k (or not tried)
const uint kReconnectBlocked = 1u;     // a surface or a quad light between x'_{k-1} and x_k (or a surface end missed)
const uint kReconnectNotScatter = 2u;  // the base's event uniform no longer picks a scatter at x_k
const uint kReconnectNoDirection = 3u; // x'_{k-1} (or x_k) cannot scatter toward x_k (or along the stored direction)

PathParams pathParams(uint maxBounces, uint misMode, bool regular, bool roulette) {
    PathParams p;
    p.maxBounces = maxBounces, p.misMode = misMode, p.regular = regular, p.roulette = roulette;
    p.reconnectDepth = 0u, p.reconnectX = vec3(0.0), p.reconnectDir = vec3(0.0), p.reconnectHasDir = false;
    p.reconnectSurface = false, p.reconnectNulls = 0u, p.reconnectStop = false;
    p.cameraMode = kCameraReplay, p.cameraT = 0.0, p.cameraNulls = 0u;
    return p;
}

// The density lookups of walk `walk` of a path (GHOST_REPLAYABLE_LOOKUP, volume/Volume.glsl): walk 2s is the flight
// of segment s, 2s + 1 the shadow ray of the vertex that ends it. Draw i of the walk's stream is its tentative
// collision i (forced-null walks: volume/Tracking.glsl depthSequenceLookup). Nothing to draw in a kernel of
// trilinear lookups.
void pathLookupWalk(Rng path, uint walk) {
#if defined(GHOST_REPLAYABLE_LOOKUP) && defined(GHOST_REPLAY_STOCHASTIC)
    gLookupRng = rngSegment(lookupStream(path), walk);
#endif
}

// Event types.
const uint kPathVertex = 0u;             // a real scattering vertex, about to scatter (no contribution)
const uint kPathNee = 1u;                // next-event estimation at a scattering vertex
const uint kPathCollisionEmission = 2u;  // volume emission at one tentative collision (GHOST_SEGMENT_EMISSION: all
                                         // of one segment's, below)
const uint kPathEmitterHit = 3u;         // a sampled ray reached a quad light or an emissive triangle
const uint kPathEnvironment = 4u;        // a sampled ray escaped to the environment
const uint kPathSurfaceEmission = 5u;    // an emissive surface outside the light list (no strategy to weigh)

struct PathEvent {
    uint type;
    uint depth;          // scattering vertices on the path up to the event (0: from the camera, before any)
    uint segment;        // the segment the event is on (NEE and vertex: the segment that ended at the vertex)
    uint collision;      // collision emission: tentative collision index in the segment; vertex: the real one's
    vec3 F;              // RGB contribution: beta * (emitted or NEE term) * MIS / pdf; 0 for kPathVertex
    vec3 Fsuffix;        // the factor of F past vertex gPathSuffixDepth: F without the throughput leaving that
                         // vertex and without roulette factors (events past it only)
    vec3 beta;           // path throughput at the event (after the vertex's scatter weight), roulette included
    float rrWeight;      // the Russian-roulette factor inside beta and F: prod 1 / (1 - q) (1 without roulette)
    vec3 x;              // vertex / collision / emitter hit point; NEE: the light point (environment: wi)
    vec3 dIn;            // direction the path arrived along at x (NEE: from the vertex to the light)
    vec3 prevX;          // the scattering vertex (or camera) the event's segment started from
    float dirPdf;        // solid-angle pdf of the direction the event's segment started along (0: camera ray)
    uint light;          // NEE and emitter hits: light index, else 0xffffffff
    float misWeight;     // the MIS weight inside F (1 where there is no other strategy)
    float lightPdf;      // NEE: the light strategy's solid-angle pdf; emitter hits: p_l of reaching it by NEE
    // Segment data (vertex events, and NEE events of that vertex): the flight that ended at the vertex.
    uint nulls;          // null collisions before the vertex
    float P_null;        // product of their null probabilities (regular tracking: T)
    float logP_null;     // its logarithm (no underflow)
    float mu_bar;        // the majorant at the vertex (regular tracking: sigma_t; surfaces: 0)
    ScatterVertex vertex;  // vertex and NEE events: the scattering vertex
};

bool onPathEvent(PathEvent e);

// The state of one path (Mitsuba style: the loop body updates it).
struct PathState {
    vec3 beta;       // throughput
    float r_u;       // unidirectional pdf, rescaled (1 with grey extinction)
    float r_l;       // light-strategy pdf relative to r_u, since the last scattering vertex
    vec3 prevX;      // last scattering vertex (for the light pdf of an emitter hit)
    uint depth;      // scattering vertices so far
    float rrWeight;  // prod 1 / (1 - q) of the roulette survived so far (inside beta)
    float dirPdf;    // solid-angle pdf of the direction the current segment started along (0: camera ray)
    vec3 betaSuffix; // the throughput since leaving vertex gPathSuffixDepth (no roulette factor)
};

// What one path cost and saw (the caller adds them to its statistics).
struct PathCounters {
    uint collisions;  // tentative collisions of flights and shadow rays (voxel steps with regular tracking)
    uint violations;  // tentative collisions with sigma_t > mu_bar
    uint segments;    // segments traced (each flight from a vertex or the camera, the reconnection's included)
};
PathCounters pathCountersInit() { return PathCounters(0u, 0u, 0u); }

// The vertex from which PathEvent.Fsuffix counts (set by the caller, e.g. in onPathEvent at that vertex's event,
// which comes before it scatters; 0: none). A suffix is tracked as a throughput of its own, not as F / beta: a
// channel that the path before the vertex absorbed is still known past it.
uint gPathSuffixDepth = 0u;

// Throughput factors: into beta and the suffix's throughput alike.
void pathScale(inout PathState s, vec3 w) { s.beta *= w, s.betaSuffix *= w; }
// An event's contribution from its factor c past the throughput.
void pathEventF(inout PathEvent e, PathState s, vec3 c) { e.F = s.beta * c, e.Fsuffix = s.betaSuffix * c; }

// The camera ray through `pixel` with the path's sub-pixel position (the camera stream), for an output of
// `outputSize` pixels (the camera's resolution may differ: continuous coordinates are scaled), from this frame's
// camera or (`previous`) last frame's.
Ray pathCameraRayOf(Rng path, uvec2 pixel, uvec2 outputSize, bool previous) {
    Rng cam = cameraStream(path);
    vec2 film = (vec2(pixel) + rngNext2(cam)) * gScene.camera.resolution / vec2(outputSize);
    return previous ? cameraRayPrevious(gScene.camera, film) : cameraRay(gScene.camera, film);
}
Ray pathCameraRay(Rng path, uvec2 pixel, uvec2 outputSize) { return pathCameraRayOf(path, pixel, outputSize, false); }

PathEvent pathEventInit(uint type, PathState s, uint segment, vec3 x, vec3 dIn) {
    PathEvent e;
    e.type = type, e.depth = s.depth, e.segment = segment, e.collision = 0u, e.F = vec3(0.0), e.Fsuffix = vec3(0.0);
    e.beta = s.beta;
    e.rrWeight = s.rrWeight, e.dirPdf = s.dirPdf;
    e.x = x, e.dIn = dIn, e.prevX = s.prevX, e.light = 0xffffffffu, e.misWeight = 1.0, e.lightPdf = 0.0;
    e.nulls = 0u, e.P_null = 1.0, e.logP_null = 0.0, e.mu_bar = 0.0;
    e.vertex = mediumVertex(x, dIn, 0.0);
    return e;
}

// Russian roulette on max(beta) after the second scattering vertex (never on the first). The draw is taken
// either way, so a replay without roulette consumes the same numbers.
bool pathRussianRoulette(inout PathState s, inout Rng vrng, bool enabled) {
    float u = rngNext(vrng);
    float m = maxComponent(s.beta / s.r_u);
    if (!enabled || s.depth < 2u || m >= 1.0) return true;
    float q = max(0.0, 1.0 - m);
    if (u < q) return false;
    s.beta /= 1.0 - q;
    s.rrWeight /= 1.0 - q;
    return true;
}

// Scatters at v, reached on `segment` after the flight `d`: the vertex event, NEE, then the next direction.
// Returns false when the path ends there (bounce limit, absorbed by the BSDF, roulette, or the caller).
bool pathScatterAt(inout PathState s, ScatterVertex v, DeltaTrackResult d, Rng path, uint segment, PathParams params,
                   inout PathCounters counters, inout Ray ray) {
    if (s.depth >= params.maxBounces) return false;
    s.depth++;
    PathEvent ev = pathEventInit(kPathVertex, s, segment, v.x, v.dIn);
    ev.collision = d.nulls, ev.nulls = d.nulls, ev.P_null = d.P_null, ev.logP_null = d.logP_null, ev.mu_bar = d.mu_bar;
    ev.vertex = v;
    if (!onPathEvent(ev)) return false;
#ifdef GHOST_SHIFT_PATHS
    bool toVertex = params.reconnectDepth != 0u && s.depth + 1u == params.reconnectDepth;
    bool outOfVertex = params.reconnectDepth != 0u && s.depth == params.reconnectDepth && params.reconnectHasDir;
#else
    const bool toVertex = false, outOfVertex = false;  // a kernel that draws paths never reconnects one
#endif

    // Sample direct lighting at the vertex (not at an x_k the path stops after: its event is past x_k).
    Rng vrng = vertexStream(path, segment);
    if (!(outOfVertex && params.reconnectStop)) {
        pathLookupWalk(path, 2u * segment + 1u);
        NeeSample nee = sampleDirectLight(v, params.misMode, params.regular, vrng, shadowStream(path, segment));
        counters.collisions += nee.collisions;
        checkDriverLoopLimit();  // after the shadow ray's nested loops (limits.glsl)
        if (nee.contribution != vec3(0.0)) {
            ev.type = kPathNee, ev.x = nee.p, ev.dIn = nee.wi, ev.light = nee.light;
            pathEventF(ev, s, nee.contribution);
            ev.misWeight = nee.misWeight, ev.lightPdf = nee.pdf;
            if (!onPathEvent(ev)) return false;
        }
    }

    // Sample the next direction from the phase function or BSDF (a reconnection fixes it: toward the reconnection
    // vertex, or the base's direction out of it; the three uniforms are drawn either way).
    vec3 wi, weight;
    float pdf;
    vec3 u = vec3(rngNext(vrng), rngNext2(vrng));
    if (toVertex || outOfVertex) {
        // Toward x_k from the ray origin the vertex's rays leave from (so that the identity shift finds the base
        // direction again to float precision, surfaces included).
        wi = toVertex ? normalize(params.reconnectX - scatterRayOrigin(v, normalize(params.reconnectX - v.x)))
                      : params.reconnectDir;
        pdf = scatterPdf(v, wi);
        vec3 f = scatterEval(v, wi);
        if (!(pdf > 0.0) || f == vec3(0.0)) {
            gReconnect.failure = kReconnectNoDirection;
            return false;
        }
        weight = f / pdf;
        gReconnect.logJacobian += log(pdf);
        if (outOfVertex) gReconnect.reached = true, gReconnect.betaOut = s.beta * weight / s.rrWeight;
    } else if (!scatterSample(v, u, wi, pdf, weight)) {
        return false;
    }
    s.beta *= weight;
    s.betaSuffix = s.depth == gPathSuffixDepth ? vec3(1.0) : s.betaSuffix * weight;
    if (outOfVertex && params.reconnectStop) return false;
    s.r_l = s.r_u / pdf;
    s.dirPdf = pdf;
    s.prevX = v.x;
    if (!pathRussianRoulette(s, vrng, params.roulette)) return false;
    ray = makeRay(scatterRayOrigin(v, wi), wi, 0.0, kInf);
    return true;
}

// Delta tracking of one segment with an event per emitting tentative collision. False when the caller ended
// the path at one of them. Built with GHOST_SEGMENT_EMISSION (Ghost ReSTIR's kernels unless `Initial.emission:
// collision`, restir/GhostReservoir.glsl) the segment's emission is one event instead, reported when its tracking
// ends: the sum over its tentative collisions (the real one included), at the first emitting one's position, with
// collision index 0. The sum is the same function of the segment's random numbers as the per-collision events'
// sum, so the pixel's estimate is unchanged; a replay finds the event wherever the offset segment's collisions fall
// (README, Reuse ablation: what one collision's emission as a candidate costs).
bool pathTrackSegment(inout PathState s, Ray toHit, Rng path, uint segment, PathParams params, inout PathCounters counters,
                      out DeltaTrackResult d) {
    Rng srng = segmentStream(path, segment);
    if (params.regular) {
        d = regularTrack(0u, toHit, srng);
        counters.collisions += d.collisions;
        if (s.depth < params.maxBounces && d.emission != vec3(0.0)) {
            PathEvent e = pathEventInit(kPathCollisionEmission, s, segment, toHit.o + d.t * toHit.d, toHit.d);
            pathEventF(e, s, d.emission / s.r_u);
            return onPathEvent(e);
        }
        return true;
    }
    d = deltaTrackResultInit(toHit.tMax);
    pathLookupWalk(path, 2u * segment);  // tentative collision i: draw i (deltaTrackNext makes one lookup each)
    DeltaTracker dt = deltaTrackBegin(0u, toHit);
#ifdef GHOST_SEGMENT_EMISSION
    vec3 segmentEmission = vec3(0.0), firstEmitting = vec3(0.0);
#endif
    uint i = 0u;
    bool done = false;
    for (; i < kMaxTentativeCollisions; ++i) {
        TentativeCollision c;
        if (!deltaTrackNext(dt, srng, c)) {
            done = true;
            break;
        }
        // Add emission at the tentative collision.
        if (s.depth < params.maxBounces && c.emission != vec3(0.0)) {
#ifdef GHOST_SEGMENT_EMISSION
            if (segmentEmission == vec3(0.0)) firstEmitting = c.x;
            segmentEmission += c.emission;
#else
            PathEvent e = pathEventInit(kPathCollisionEmission, s, segment, c.x, toHit.d);
            e.collision = i;
            pathEventF(e, s, c.emission / s.r_u);
            if (!onPathEvent(e)) {
                deltaTrackAdd(d, c);
                counters.collisions += d.collisions, counters.violations += d.majorantViolations;
                return false;
            }
#endif
        }
        if (deltaTrackAdd(d, c)) {
            done = true;
            break;
        }
    }
    if (!done) noteLoopCut(i, kMaxTentativeCollisions, kCutTentative);
    counters.collisions += d.collisions, counters.violations += d.majorantViolations;
#ifdef GHOST_SEGMENT_EMISSION
    if (segmentEmission != vec3(0.0)) {
        PathEvent e = pathEventInit(kPathCollisionEmission, s, segment, firstEmitting, toHit.d);
        e.collision = 0u;
        pathEventF(e, s, segmentEmission / s.r_u);
        return onPathEvent(e);
    }
#endif
    return true;
}

// An emitter reached by a sampled ray (quad light, emissive triangle or environment), with the null-scattering
// MIS weight against NEE. Returns what onPathEvent returned.
bool pathEmitterHit(PathState s, uint type, uint segment, vec3 x, vec3 d, uint light, vec3 Le, float p_l, PathParams params,
                    DeltaTrackResult flight) {
    PathEvent e = pathEventInit(type, s, segment, x, d);
    e.nulls = flight.nulls, e.P_null = flight.P_null, e.logP_null = flight.logP_null;
    float w = emitterHitWeight(params.misMode, s.depth == 0u, p_l, s.r_u, s.r_l);
    e.light = light, e.lightPdf = p_l, e.misWeight = w * s.r_u;
    pathEventF(e, s, Le * w);
    if (e.F == vec3(0.0)) return true;
    return onPathEvent(e);
}

// The reconnection segment of a hybrid shift's offset path (PathParams.reconnect*): from the vertex x'_{k-1} the
// ray left (`ray`, already turned toward reconnectX) to x_k. Fails (false) when a surface or a quad light is in the
// way, when a surface end is not where the ray meets its first surface, or when the base's event uniform is no
// longer a scatter at a volume end (the density there changed). The tentative collisions before x_k are forced
// nulls on the ghost-reparameterized depth sequence (docs/algorithms.md section 4, paper eq. 2): in F each has weight
// 1, their null probabilities go into the Jacobian (|de'/de|); emission at them is not reported (no sample that
// reconnects at x_k has its event before x_k). Then scatters at x_k as the sampler does.
bool pathReconnectSegment(inout PathState s, inout Ray ray, Rng path, uint segment, PathParams params,
                          inout PathCounters counters) {
    vec3 X = params.reconnectX;
    float dist = length(X - ray.o);
    float dJ = distance(X, s.prevX);  // vertex to vertex, as the base's side is measured (GhostReSTIR Initial)
    // Surfaces and quad lights on the way.
    Ray probe = ray;
    probe.tMax = params.reconnectSurface ? dist * 1.01 + 1e-3 : dist;
    TriangleHit hit;
    bool onSurface = bvhClosestHit(probe, hit);
    uint quad;
    gReconnect.failure = kReconnectBlocked;
    if (!isinf(quadLightsIntersect(probe, quad))) return false;
    if (params.reconnectSurface) {
        if (!onSurface || abs(hit.t - dist) > 1e-3 * dist + 1e-4) return false;
        dist = hit.t;
    } else if (onSurface) {
        return false;
    }
    gReconnect.failure = kReconnectOk;

    // Forced nulls on the reparameterized sequence up to x_k.
    Rng srng = segmentStream(path, segment);
    pathLookupWalk(path, 2u * segment);
    uint n = params.reconnectNulls;
    DepthSequence stored = depthSequence(srng, kNoMerge, 0.0);
    DepthSequence seq = params.reconnectSurface
        ? stored : depthSequence(srng, n, depthSequenceAt(stored, n) + depthSequenceAt(stored, n + 1u));
    DeltaTrackResult d = deltaTrackResultInit(dist);
    gReconnect.nulls = 0u, gReconnect.tauToEnd = 0.0, gReconnect.tauPastEnd = 0.0;
    float mu_bar = 0.0;
    if (gScene.volumeCount > 0u) {
        Ray seg = ray;
        seg.tMax = dist;
        ForcedNullResult fr = forcedNullTrack(0u, seg, seq);
        counters.collisions += fr.nulls + 1u;
        checkDriverLoopLimit();  // after the segment's walk (limits.glsl)
        d.nulls = fr.nulls, d.P_null = fr.P_null, d.logP_null = fr.logP_null, d.collisions = fr.nulls;
        gReconnect.nulls = fr.nulls, gReconnect.tauToEnd = fr.tauToEnd, gReconnect.tauPastEnd = fr.tauPastEnd;
        gReconnect.logJacobian += fr.logP_null;
        mu_bar = fr.mu_bar;
    }

    ScatterVertex v;
    if (params.reconnectSurface) {
        SurfaceHit sh = surfaceAt(ray, hit);
        v = surfaceVertex(sh.position, ray.d, sh.shadingNormal, sh.geometricNormal, sceneMaterial(sh.material));
        gReconnect.logJacobian += log(abs(dot(sh.geometricNormal, ray.d))) - 2.0 * log(dJ);
    } else {
        // The real event at x_k: the base's event uniform (draw 2n + 1 of the segment) must still pick a scatter.
        gReconnect.failure = kReconnectNotScatter;
        if (gScene.volumeCount == 0u || !(mu_bar > 0.0)) return false;
        SceneVolume vol = sceneVolume(0u);
        Rng er = srng;
        rngSkipTo(er, 2u * n + 1u);
        float e = rngNext(er);
        DensityLookup density = densityLookup(vol);
        densityLookupAt(n);  // the base's real collision n, merged away from the forced nulls' draws
        float sigma_t = trackSigmaT(density, X);
        vec3 albedo = vol.params.albedo, sigma_a = (1.0 - albedo) * sigma_t, sigma_s = albedo * sigma_t;
        float pAbsorb = (sigma_a.x + sigma_a.y + sigma_a.z) / (3.0 * mu_bar);
        float pScatter = (sigma_s.x + sigma_s.y + sigma_s.z) / (3.0 * mu_bar);
        if (!(e >= pAbsorb && e < pAbsorb + pScatter)) return false;
        gReconnect.failure = kReconnectOk;
        d.event = kTrackScattered, d.t = dist, d.mu_bar = mu_bar;
        pathScale(s, sigma_s / (pScatter * mu_bar));
        v = mediumVertex(X, ray.d, vol.params.anisotropy);
        gReconnect.logJacobian += log(mu_bar) - 2.0 * log(dJ);
    }
    if (!params.reconnectHasDir) gReconnect.reached = true;
    return pathScatterAt(s, v, d, path, segment, params, counters, ray);
}

// The camera segment of a shifted sample that keeps its end (PathParams.cameraMode, restir/GhostReservoir.glsl): the
// tentative collisions are forced nulls on the base segment's depth sequence, up to the medium vertex at distance
// cameraT along this ray (kCameraToVolume: the base's real-collision depth merged into the first ghost depth, paper
// eq. 2; the base's event uniform is remapped into the scatter interval there, so the vertex is a scatter wherever
// the medium is not empty) or up to where the ray leaves the medium or meets `toHit`'s end (kCameraThrough). In F
// each forced null has weight 1; this domain's side of the map's Jacobian, prod P_null (times sigma_t(x'_1) at a
// medium vertex: the majorant of dLambda/dt times the scatter interval's width), goes into gReconnect.logJacobian.
// Fills `d` as delta tracking would; false (gReconnect.failure says why) when a surface or light comes before x'_1 or
// the medium is empty there.
bool pathCameraSegment(Ray toHit, Rng path, PathParams params, inout PathCounters counters, inout DeltaTrackResult d) {
    bool toVolume = params.cameraMode == kCameraToVolume;
    Ray seg = toHit;
    if (toVolume) {
        if (!(params.cameraT < toHit.tMax)) {
            gReconnect.failure = kReconnectBlocked;
            return false;
        }
        seg.tMax = params.cameraT;
    } else {
        float t0, t1;
        if (!volumeClipRay(sceneVolume(0u), toHit, t0, t1)) return true;  // no medium on the way: no nulls
        seg.tMax = min(toHit.tMax, t1);
    }
    Rng srng = segmentStream(path, 0u);
    pathLookupWalk(path, 0u);
    uint n = params.cameraNulls;
    DepthSequence stored = depthSequence(srng, kNoMerge, 0.0);
    DepthSequence seq = toVolume ? depthSequence(srng, n, depthSequenceAt(stored, n) + depthSequenceAt(stored, n + 1u))
                                 : stored;
    ForcedNullResult fr = forcedNullTrack(0u, seg, seq);
    counters.collisions += fr.nulls + 1u;
    checkDriverLoopLimit();  // after the segment's walk (limits.glsl)
    d.nulls = fr.nulls, d.P_null = fr.P_null, d.logP_null = fr.logP_null, d.collisions = fr.nulls;
    gReconnect.logJacobian += fr.logP_null;
    if (!toVolume) {
        d.r_l_scale = 1.0 / max(fr.P_null, 1e-30);
        return true;
    }
    // The real collision at x'_1: a scatter whenever the medium is not empty there.
    SceneVolume vol = sceneVolume(0u);
    DensityLookup density = densityLookup(vol);
    densityLookupAt(n);  // as the base's real collision n
    float sigma_t = trackSigmaT(density, seg.o + params.cameraT * seg.d);
    vec3 albedo = vol.params.albedo;
    float meanAlbedo = (albedo.x + albedo.y + albedo.z) / 3.0;
    if (!(sigma_t > 0.0) || !(fr.mu_bar > 0.0) || !(meanAlbedo > 0.0)) {
        gReconnect.failure = kReconnectNotScatter;
        return false;
    }
    gReconnect.logJacobian += log(sigma_t);
    d.event = kTrackScattered, d.t = params.cameraT, d.mu_bar = fr.mu_bar, d.scatterWeight = albedo / meanAlbedo;
    return true;
}

// The state of a path before its first segment (and the reconnection record reset).
PathState pathStateBegin(Ray ray) {
    PathState s;
    s.beta = vec3(1.0), s.r_u = 1.0, s.r_l = 1.0, s.prevX = ray.o, s.depth = 0u, s.rrWeight = 1.0, s.dirPdf = 0.0;
    s.betaSuffix = vec3(1.0);
    gReconnect.reached = false, gReconnect.logJacobian = 0.0, gReconnect.nulls = 0u;
    gReconnect.tauToEnd = 0.0, gReconnect.tauPastEnd = 0.0, gReconnect.failure = kReconnectOk;
    gReconnect.betaOut = vec3(0.0);
    return s;
}

// One segment of a path: from `ray` to where it ends (a real collision, a surface, a quad light, or escaping),
// with the events on the way and the scattering at its end, which turns `ray` into the next segment's ray.
// Returns false when the path ended by its own rules or the caller's; true when segment + 1 follows.
bool pathSegment(inout PathState s, inout Ray ray, Rng path, uint segment, PathParams params, inout PathCounters counters) {
    counters.segments++;
    // A hybrid shift's reconnection segment.
#ifdef GHOST_SHIFT_PATHS
    if (params.reconnectDepth != 0u && segment + 1u == params.reconnectDepth)
        return pathReconnectSegment(s, ray, path, segment, params, counters);
#endif

    // Closest surface or quad light: the segment ends there.
    TriangleHit hit;
    bool onSurface;
    uint quad;
    Ray toHit = ray;
    toHit.tMax = closestSurfaceOrQuad(ray, hit, onSurface, quad);
    bool onQuad = quad != 0xffffffffu;
    float tQuad = toHit.tMax;

    // Delta (or regular) tracking through the medium: emission at tentative collisions, then absorb / scatter /
    // pass.
    DeltaTrackResult d = deltaTrackResultInit(toHit.tMax);
    if (gScene.volumeCount > 0u) {
#if defined(GHOST_SHIFT_PATHS) && defined(GHOST_SHIFT_CAMERA_COPY)
        bool more = segment == 0u && params.cameraMode != kCameraReplay
            ? pathCameraSegment(toHit, path, params, counters, d)
            : pathTrackSegment(s, toHit, path, segment, params, counters, d);
#else
        bool more = pathTrackSegment(s, toHit, path, segment, params, counters, d);
#endif
        checkDriverLoopLimit();  // after this segment's nested loops (limits.glsl)
        if (!more || d.event == kTrackAbsorbed) return false;
        if (d.event == kTrackScattered) {
            pathScale(s, d.scatterWeight);
            ScatterVertex v = mediumVertex(ray.o + d.t * ray.d, ray.d, sceneVolume(0u).params.anisotropy);
            return pathScatterAt(s, v, d, path, segment, params, counters, ray);
        }
        s.r_l *= d.r_l_scale;
    }

    if (gScene.volumeCount == 0u) checkDriverLoopLimit();

    // A quad light: its radiance (with MIS), and the path ends (quads are opaque).
    if (onQuad) {
        vec3 n, p = ray.o + tQuad * ray.d;
        vec3 Le = areaLightRadianceAlong(quad, ray.d, n);
        float p_l = lightChoicePdf(quad, s.prevX, p, n, ray.d);
        pathEmitterHit(s, kPathEmitterHit, segment, p, ray.d, quad, Le, p_l, params, d);
        return false;
    }

    // Escaped: the environment (with MIS).
    if (!onSurface) {
        float p_l = lightChoicePdf(gScene.environmentLight, s.prevX, vec3(0.0), vec3(0.0), ray.d);
        pathEmitterHit(s, kPathEnvironment, segment, ray.d, ray.d, gScene.environmentLight, envEval(ray.d), p_l, params, d);
        return false;
    }

    // A surface: emission of emissive triangles (with MIS), then scatter by the BSDF.
    SurfaceHit sh = surfaceAt(ray, hit);
    Material m = sceneMaterial(sh.material);
    vec3 Le, n;
    uint li = surfaceEmission(sh, m, ray.d, Le, n);
    if (li != 0xffffffffu) {
        float p_l = lightChoicePdf(li, s.prevX, sh.position, n, ray.d);
        if (!pathEmitterHit(s, kPathEmitterHit, segment, sh.position, ray.d, li, Le, p_l, params, d)) return false;
    } else if (maxComponent(Le) > 0.0) {
        PathEvent e = pathEventInit(kPathSurfaceEmission, s, segment, sh.position, ray.d);
        pathEventF(e, s, Le / s.r_u);
        e.nulls = d.nulls, e.P_null = d.P_null, e.logP_null = d.logP_null;
        if (!onPathEvent(e)) return false;
    }
    d.mu_bar = 0.0;
    ScatterVertex v = surfaceVertex(sh.position, ray.d, sh.shadingNormal, sh.geometricNormal, m);
    return pathScatterAt(s, v, d, path, segment, params, counters, ray);
}

// Traces one path from `ray` (usually pathCameraRay(path, pixel, size)) with the streams of `path`, reporting
// its events to onPathEvent. (The PathTracer runs pathSegment in a loop of its own, over several paths.)
void traceNullScatteringPath(Rng path, Ray ray, PathParams params, inout PathCounters counters) {
    PathState s = pathStateBegin(ray);
    bool ended = false;  // the path ended by its own rules or the caller's (not by a limit)
    uint segment = 0u;
    for (; segment < kMaxPathSegments; ++segment) {
        if (!pathSegment(s, ray, path, segment, params, counters)) {
            ended = true;
            break;
        }
    }
    if (!ended) noteLoopCut(segment, kMaxPathSegments, kCutSegments);
}

#endif
