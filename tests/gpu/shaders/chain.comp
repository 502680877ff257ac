#version 460
// One step of a read -> write chain: dst = src * MUL + ADD (buffer) and the same on an image.
layout(local_size_x = 64) in;
layout(binding = 0, std430) readonly buffer Src { uint src[]; };
layout(binding = 1, std430) writeonly buffer Dst { uint dst[]; };
layout(binding = 2, r32f) uniform readonly image2D gSrcImage;
layout(binding = 3, r32f) uniform writeonly image2D gDstImage;
layout(push_constant) uniform Push { uint count; uint mul; uint add; uint width; } pc;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= pc.count) return;
    dst[i] = src[i] * pc.mul + pc.add;
    ivec2 p = ivec2(i % pc.width, i / pc.width);
    imageStore(gDstImage, p, vec4(imageLoad(gSrcImage, p).x * float(pc.mul) + float(pc.add)));
}
