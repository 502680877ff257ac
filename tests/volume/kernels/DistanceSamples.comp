#version 460
// DistanceSamples: free-flight distances from shaders/volume/ApproxTransmittance.glsl on pc.level of pc.copy of
// volume pc.volume, pc.count per traversal. pc.fromRng == 0: thread i inverts the four optical depths gTaus[i] along
// ray i. Otherwise thread i draws its own (ray i / pc.perRay, stream i of seed pc.seed).
#include "volume/ApproxTransmittance.glsl"

layout(local_size_x = 64) in;
struct RayIn { vec4 o; vec4 d; };
layout(set = 0, binding = 0, std430) readonly buffer Rays { RayIn rays[]; } gRays;
layout(set = 0, binding = 1, std430) readonly buffer Taus { vec4 taus[]; } gTaus;
struct Sample { vec4 t, pdf, T; uvec4 flags; };  // flags: escaped mask, truncated
layout(set = 0, binding = 2, std430) writeonly buffer Out { Sample samples[]; } gOut;
layout(push_constant) uniform Push { uint threads, volume, level, copy, count, fromRng, perRay, seed; } pc;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= pc.threads) return;
    uint ray = pc.fromRng != 0u ? i / pc.perRay : i;
    Ray r = makeRay(gRays.rays[ray].o.xyz, gRays.rays[ray].d.xyz, gRays.rays[ray].o.w, gRays.rays[ray].d.w);
    DistanceSamples d;
    if (pc.fromRng != 0u) {
        Rng rng = rngCreate(uvec2(i, ray), 0u, 0u, 0u, pc.seed);
        d = approxSampleDistances(pc.volume, r, pc.level, pc.copy, pc.count, rng);
    } else {
        d = approxDistancesForTau(pc.volume, r, pc.level, pc.copy, gTaus.taus[i], pc.count);
    }
    Sample s;
    s.t = d.t, s.pdf = d.pdf, s.T = d.T;
    s.flags = uvec4(d.escaped, d.truncated ? 1u : 0u, d.count, 0u);
    gOut.samples[i] = s;
}
