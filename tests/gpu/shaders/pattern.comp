#version 460
// Writes a known pattern to an image and a buffer; SCALE comes from a host #define, patternValue from an include.
#include "pattern.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0, rgba32f) uniform writeonly image2D gOutput;
layout(binding = 1, std430) writeonly buffer Values { uint values[]; } gValues;
layout(binding = 2) uniform Params { uvec2 size; float offset; uint seed; } gParams;
layout(push_constant) uniform Push { float scale; } pc;

void main() {
    uvec2 p = gl_GlobalInvocationID.xy;
    if (any(greaterThanEqual(p, gParams.size))) return;
    uint v = patternValue(p, gParams.seed);
    imageStore(gOutput, ivec2(p), vec4(float(p.x), float(p.y), gParams.offset, pc.scale * float(v)));
    gValues.values[p.y * gParams.size.x + p.x] = v;
}
