#version 460
// Transmittance: per ray of volume 0, the mean over pc.samples independent streams of three unbiased
// transmittance estimators from shaders/volume/Tracking.glsl (delta tracking (1 when the ray passes without a
// real collision), ratio tracking with Russian roulette (ratioTrack) and without (ratioTrackTransmittance)), and
// regular tracking's exact transmittance of the nearest-lookup density (volume/RegularTracking.glsl).
// Built with and without GHOST_STOCHASTIC_LOOKUP (the PathTracer's lookup: stochastic): with it, every density
// lookup of the trackers draws one voxel from the sample's lookup stream.
#include "pathStreams.glsl"
#include "volume/RegularTracking.glsl"

layout(local_size_x = 64) in;
struct RayIn { vec4 o; vec4 d; };  // o.w = tMin, d.w = tMax
layout(set = 0, binding = 0, std430) readonly buffer Rays { RayIn rays[]; } gRays;
layout(set = 0, binding = 1, std430) writeonly buffer Out { vec4 values[]; } gOut;
layout(push_constant) uniform Push { uint count; uint samples; uint seed; } pc;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= pc.count) return;
    Ray r = makeRay(gRays.rays[i].o.xyz, gRays.rays[i].d.xyz, gRays.rays[i].o.w, gRays.rays[i].d.w);
    vec4 sum = vec4(0.0);
    uint steps;
    float regular = regularTransmittance(0u, r, steps);
    for (uint s = 0u; s < pc.samples; ++s) {
        Rng path = pathStream(uvec2(i, 0u), 0u, s, pc.seed);
        Rng a = segmentStream(path, 0u), b = segmentStream(path, 1u), c = segmentStream(path, 2u);
#ifdef GHOST_STOCHASTIC_LOOKUP
        gLookupRng = lookupStream(path);
#endif
        DeltaTrackResult d = deltaTrack(0u, r, a);
        RatioTrackResult rt = ratioTrack(0u, r, b);
        sum += vec4(d.event == kTrackEscaped ? 1.0 : 0.0, rt.T, ratioTrackTransmittance(0u, r, c), regular);
    }
    gOut.values[i] = sum / float(pc.samples);
}
