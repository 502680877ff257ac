#version 460
// Burns a little GPU time so timestamps have something to measure.
layout(local_size_x = 64) in;
layout(binding = 0, std430) buffer Data { float data[]; };
layout(push_constant) uniform Push { uint iterations; } pc;
void main() {
    uint i = gl_GlobalInvocationID.x;
    float x = data[i];
    for (uint k = 0; k < pc.iterations; ++k) x = sin(x) * 0.5 + cos(x * 1.3);
    data[i] = x;
}
