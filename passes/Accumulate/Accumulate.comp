#version 460
// Accumulate kernel: mean_n = mean_{n-1} + w * (x - mean_{n-1}) with w = 1/n; a non-finite sample is dropped
// (the mean stays) and counted.
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0) uniform sampler2D gInput;
layout(binding = 1, rgba32f) uniform readonly image2D gPrevious;
layout(binding = 2, rgba32f) uniform writeonly image2D gCurrent;
layout(binding = 3, rgba32f) uniform writeonly image2D gOutput;
layout(binding = 4, std430) buffer Discarded { uint discarded; };
layout(push_constant) uniform Push { uvec2 size; float weight; uint first; } pc;

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(uvec2(p), pc.size))) return;
    vec4 x = texelFetch(gInput, p, 0);
    vec4 mean = pc.first != 0u ? vec4(0.0) : imageLoad(gPrevious, p);
    bool finite = !any(isnan(x)) && !any(isinf(x));
    if (!finite) atomicAdd(discarded, 1u);
    if (pc.first != 0u) mean = finite ? x : vec4(0.0);
    else if (finite) mean += pc.weight * (x - mean);
    imageStore(gCurrent, p, mean);
    imageStore(gOutput, p, mean);
}
