// GhostShift: moves a Ghost ReSTIR sample into another domain (another pixel, or the previous frame's camera) and
// evaluates its target there, by random replay in null-scattering primary sample space (ALGORITHMS.md section 4):
// the offset path draws exactly the base path's random numbers (its stream key), from the offset pixel's camera
// ray through the same sub-pixel position, with the same sampler (path/NullScatteringPath.glsl), and the sample
// is the offset path's event with the base event's identity (type, segment, tentative-collision index). Per-segment
// streams make a different null count in one segment change no other decision: those draws are the segment's
// ghost tail. The map is the identity on the random numbers, so its Jacobian is 1 and it is its own inverse.
// The shift fails (F = 0) when the offset path ends before that event or has another event there.
//
// Russian roulette is off in a replay: the target excludes the roulette factor (GhostReservoir.glsl).
// A kernel that includes this file gets its onPathEvent (it must not define another).
#ifndef GHOST_RESTIR_SHIFT_GLSL
#define GHOST_RESTIR_SHIFT_GLSL

#include "path/NullScatteringPath.glsl"
#include "restir/GhostReservoir.glsl"

// What a replay looks for and what it found.
uint gShiftType = 0u, gShiftSegment = 0u, gShiftCollision = 0u;
bool gShiftFound = false;
vec3 gShiftF = vec3(0.0), gShiftX = vec3(0.0);
uint gShiftPathLength = 0u;

bool onPathEvent(PathEvent e) {
    if (e.segment > gShiftSegment) return false;  // past the event's segment: it is not on this path
    if (e.segment < gShiftSegment || e.type != gShiftType) return true;
    if (e.type == kPathCollisionEmission && e.collision != gShiftCollision) return e.collision < gShiftCollision;
    gShiftFound = true, gShiftF = e.F / e.rrWeight, gShiftX = e.x, gShiftPathLength = e.depth;
    return false;
}

// Replays the sample `r` from `pixel` of an output of `size` pixels, with this frame's camera or (`previous`) the
// last frame's, with the sampler settings the sample was drawn with. Returns F in that domain (0 when the shift
// fails); `x` is where the event is.
vec3 ghostReplay(GhostReservoir r, uvec2 pixel, uvec2 size, bool previous, inout PathCounters counters, out vec3 x) {
    PathParams params;
    params.maxBounces = reservoirMaxBounces(r), params.misMode = reservoirMisMode(r);
    params.regular = false, params.roulette = false;
    gShiftType = reservoirEventType(r), gShiftSegment = reservoirSegment(r), gShiftCollision = r.collision;
    gShiftFound = false, gShiftF = vec3(0.0), gShiftX = vec3(0.0);
    Rng path;
    path.key = r.pathKey, path.counter = 0u;
    traceNullScatteringPath(path, pathCameraRayOf(path, pixel, size, previous), params, counters);
    x = gShiftX;
    if (!gShiftFound || !isFiniteVec(gShiftF)) return vec3(0.0);
    return gShiftF;
}

#endif
