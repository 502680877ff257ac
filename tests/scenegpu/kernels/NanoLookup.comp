#version 460
// NanoLookup: NanoVDB lookups on the GPU for the CPU comparison: per point, the voxel value at round(p), nearest
// and trilinear at index-space p (grid slot pc.slot), and density / sigma_t / emission at world-space point w of
// volume pc.volume.
#include "volume/Volume.glsl"

layout(local_size_x = 64) in;
layout(set = 0, binding = 0, std430) readonly buffer Points { vec4 points[]; } gPoints;  // xyz index-space p
layout(set = 0, binding = 1, std430) readonly buffer WorldPoints { vec4 points[]; } gWorld;
layout(set = 0, binding = 2, std430) writeonly buffer Results { vec4 values[]; } gResults;
layout(push_constant) uniform Push { uint count; uint slot; uint volume; } pc;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= pc.count) return;
    vec3 p = gPoints.points[i].xyz;
    NanoAccessor a = nanoAccessor(pc.slot);
    float exact = nanoValue(a, ivec3(floor(p + 0.5)));
    float nearest = nanoSampleNearest(a, p);
    float tri = nanoSampleTrilinear(a, p);
    SceneVolume vol = sceneVolume(pc.volume);
    vec3 w = gWorld.points[i].xyz;
    float world = volumeDensity(vol, w, true);
    gResults.values[2u * i] = vec4(exact, nearest, tri, world);
    vec3 le = volumeEmission(vol, w);
    gResults.values[2u * i + 1u] = vec4(volumeSigmaT(vol, w), le);
}
