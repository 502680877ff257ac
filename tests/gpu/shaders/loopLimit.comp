#version 460
// loopLimit: a top-level loop of pc.outer iterations around an inner loop of pc.inner iterations, counting the
// inner iterations that ran and checking the driver's loop limit after each as the path sampler does
// (shaders/limits.glsl; LoopLimitTest.cpp).
#include "limits.glsl"

layout(local_size_x = 1) in;
layout(set = 0, binding = 0, std430) buffer Out { uint values[]; } gOut;
layout(push_constant) uniform Push { uint outer; uint inner; } pc;

void main() {
    uint total = 0u;
    for (uint o = 0u; o < pc.outer; ++o) {
        for (uint i = 0u; i < pc.inner; ++i) total += 1u;
        checkDriverLoopLimit();
    }
    gOut.values[0] = total;
    gOut.values[1] = gWalkCuts;
}
