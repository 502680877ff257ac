#version 460
// ErrorMeasure kernel: per-pixel error terms, and per-workgroup sums of the MAPE and relMSE terms (over RGB)
// reduced in shared memory, one vec4 per workgroup (x: MAPE sum, y: relMSE sum, z: non-finite pixels).
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0) uniform sampler2D gInput;
layout(binding = 1) uniform sampler2D gReference;
layout(binding = 2, rgba32f) uniform writeonly image2D gError;
layout(binding = 3, std430) writeonly buffer Partials { vec4 partials[]; };
layout(push_constant) uniform Push { uvec2 size; } pc;

shared vec4 sSums[64];

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    vec4 terms = vec4(0.0);
    if (all(lessThan(uvec2(p), pc.size))) {
        vec3 x = texelFetch(gInput, p, 0).rgb, r = texelFetch(gReference, p, 0).rgb;
        vec3 ape = abs(x - r) / (r + 0.01);
        vec3 rse = (x - r) * (x - r) / (r * r + 0.01);
        bool finite = !any(isnan(x)) && !any(isinf(x));
        imageStore(gError, p, vec4(ape, (ape.x + ape.y + ape.z) / 3.0));
        terms = finite ? vec4(ape.x + ape.y + ape.z, rse.x + rse.y + rse.z, 0.0, 0.0) : vec4(0.0, 0.0, 1.0, 0.0);
    }
    sSums[gl_LocalInvocationIndex] = terms;
    barrier();
    for (uint stride = 32u; stride > 0u; stride >>= 1u) {
        if (gl_LocalInvocationIndex < stride) sSums[gl_LocalInvocationIndex] += sSums[gl_LocalInvocationIndex + stride];
        barrier();
    }
    if (gl_LocalInvocationIndex == 0u)
        partials[gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x] = sSums[0];
}
