#version 460
// Blur kernel: normalized Gaussian weights over a (2r+1)^2 window, clamped at the image border.
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0) uniform sampler2D gInput;
layout(binding = 1, rgba32f) uniform writeonly image2D gOutput;
layout(push_constant) uniform Push { uvec2 size; uint radius; float sigma; } pc;

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(uvec2(p), pc.size))) return;
    ivec2 inSize = textureSize(gInput, 0);
    int r = int(pc.radius);
    vec4 sum = vec4(0.0);
    float wsum = 0.0;
    for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
            float w = exp(-float(dx * dx + dy * dy) / (2.0 * pc.sigma * pc.sigma));
            ivec2 q = clamp(p + ivec2(dx, dy), ivec2(0), inSize - 1);
            sum += w * texelFetch(gInput, q, 0);
            wsum += w;
        }
    imageStore(gOutput, p, sum / wsum);
}
