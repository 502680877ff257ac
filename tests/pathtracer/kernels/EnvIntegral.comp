#version 460
// EnvIntegral: two unbiased estimates of the environment's integral over the sphere, per thread: importance
// sampled (envSample: L / pdf) and uniform (4 pi envEval of a uniform direction). Next-event estimation of the
// sky is only right when they agree.
#include "envmap.glsl"
#include "rng.glsl"

layout(local_size_x = 64) in;
layout(set = 0, binding = 0, std430) writeonly buffer Out { vec4 values[]; } gOut;  // 2 per thread
layout(push_constant) uniform Push { uint count; uint samples; } pc;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= pc.count) return;
    Rng rng = rngCreate(uvec2(i, 7u), 0u, 0u, 0u, 11u);
    vec3 importance = vec3(0.0), uniformSum = vec3(0.0);
    for (uint s = 0u; s < pc.samples; ++s) {
        vec3 L;
        float pdf;
        envSample(rngNext2(rng), L, pdf);
        if (pdf > 0.0) importance += L / pdf;
        vec2 u = rngNext2(rng);
        float z = 1.0 - 2.0 * u.x, r = sqrt(max(0.0, 1.0 - z * z)), phi = 2.0 * kPi * u.y;
        uniformSum += 4.0 * kPi * envEval(vec3(r * cos(phi), z, r * sin(phi)));
    }
    gOut.values[2u * i] = vec4(importance / float(pc.samples), 0.0);
    gOut.values[2u * i + 1u] = vec4(uniformSum / float(pc.samples), 0.0);
}
