#version 460
// TrackingTwin: the tracking primitives a shift mapping drives (shaders/volume/Tracking.glsl), per ray, for their
// CPU twins in TrackingTest.cpp. Segment stream: rngSegment(rngCreate((i, 0), 0, 0, 0, seed), 0).
//   out[0..7]   deltaTrack: event, t, nulls, P_null, collisions, emission (rgb)
//   out[8..11]  the same walk one collision at a time (deltaTrackNext): emission summed over collisions (rgb),
//               the first collision's emission (red)
//   out[12..15] forcedNullTrack from the same origin to the real collision with the ghost-merged sequence
//               (mergedAt = nulls, tau_n + tau_{n+1}): nulls, P_null, tauToEnd, tauPastEnd
//   out[16..19] the same from the offset origin offsets[i]: nulls, P_null, tauToEnd, tauPastEnd
//   out[20]     gWalkCuts
#include "pathStreams.glsl"
#include "volume/Tracking.glsl"

layout(local_size_x = 64) in;
struct RayIn { vec4 o; vec4 d; };  // o.w = tMin, d.w = tMax
layout(set = 0, binding = 0, std430) readonly buffer Rays { RayIn rays[]; } gRays;
layout(set = 0, binding = 1, std430) readonly buffer Offsets { vec4 offsets[]; } gOffsets;
layout(set = 0, binding = 2, std430) writeonly buffer Out { float values[]; } gOut;
layout(push_constant) uniform Push { uint count; uint seed; } pc;

const uint kStride = 24u;

void put(uint i, uint k, float v) { gOut.values[i * kStride + k] = v; }

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= pc.count) return;
    Ray r = makeRay(gRays.rays[i].o.xyz, gRays.rays[i].d.xyz, gRays.rays[i].o.w, gRays.rays[i].d.w);
    Rng stream = rngSegment(rngCreate(uvec2(i, 0u), 0u, 0u, 0u, pc.seed), 0u);

    Rng a = stream;
    DeltaTrackResult d = deltaTrack(0u, r, a);
    put(i, 0u, float(d.event)), put(i, 1u, d.t), put(i, 2u, float(d.nulls)), put(i, 3u, d.P_null);
    put(i, 4u, float(d.collisions)), put(i, 5u, d.emission.r), put(i, 6u, d.emission.g), put(i, 7u, d.emission.b);

    // One collision at a time.
    Rng b = stream;
    DeltaTracker dt = deltaTrackBegin(0u, r);
    vec3 sum = vec3(0.0);
    float first = -1.0;
    for (uint k = 0u; k < 4096u; ++k) {
        TentativeCollision c;
        if (!deltaTrackNext(dt, b, c)) break;
        if (k == 0u) first = c.emission.r;
        sum += c.emission;
        if (c.event != kTrackNull) break;
    }
    put(i, 8u, sum.r), put(i, 9u, sum.g), put(i, 10u, sum.b), put(i, 11u, first);

    // Forced nulls toward the real collision, from the same origin and from the offset origin.
    for (uint k = 12u; k < 20u; ++k) put(i, k, -1.0);
    if (d.event != kTrackEscaped) {
        uint n = d.nulls;
        Rng u = stream;
        rngSkipTo(u, 2u * n);
        float tau_n = -log(1.0 - rngNext(u));
        rngSkipTo(u, 2u * n + 2u);
        float tau_n1 = -log(1.0 - rngNext(u));
        vec3 xr = r.o + d.t * r.d;
        DepthSequence seq = depthSequence(stream, n, tau_n + tau_n1);
        Ray same = r;
        same.tMax = d.t;
        ForcedNullResult f = forcedNullTrack(0u, same, seq);
        put(i, 12u, float(f.nulls)), put(i, 13u, f.P_null), put(i, 14u, f.tauToEnd), put(i, 15u, f.tauPastEnd);

        vec3 o = gOffsets.offsets[i].xyz;
        float len = length(xr - o);
        Ray off = makeRay(o, (xr - o) / len, 0.0, len);
        DepthSequence seq2 = depthSequence(stream, n, tau_n + tau_n1);
        ForcedNullResult g = forcedNullTrack(0u, off, seq2);
        put(i, 16u, float(g.nulls)), put(i, 17u, g.P_null), put(i, 18u, g.tauToEnd), put(i, 19u, g.tauPastEnd);
    }
    put(i, 20u, float(gWalkCuts));
}
