#version 460
// Reads a 3D texture through a combined sampler and a storage buffer through a uniform-sized loop.
layout(local_size_x = 4, local_size_y = 4, local_size_z = 4) in;
layout(binding = 0) uniform sampler3D gVolume;
layout(binding = 1, std430) writeonly buffer Out { float result[]; };
layout(push_constant) uniform Push { uint size; } pc;
void main() {
    uvec3 p = gl_GlobalInvocationID;
    if (any(greaterThanEqual(p, uvec3(pc.size)))) return;
    vec3 uvw = (vec3(p) + 0.5) / float(pc.size);
    result[(p.z * pc.size + p.y) * pc.size + p.x] = texture(gVolume, uvw).x;
}
