// SceneBindings: every scene resource a kernel can read, in descriptor set 1 with fixed names, so pass bindings
// (set 0) never collide. The host binds them with SceneGpu::bind(vars), which sets only what a kernel declares.
// Include this (directly or through the scene/volume/bvh/... headers) instead of declaring scene resources.
#ifndef GHOST_SCENE_BINDINGS_GLSL
#define GHOST_SCENE_BINDINGS_GLSL

#include "scene/SceneTypes.glsl"

// Number of NanoVDB grid slots (SceneGpu.h kSceneMaxGrids must match).
#define SCENE_MAX_GRIDS 6

layout(set = 1, binding = 0) uniform SceneParamsBlock { SceneParams gScene; };
layout(set = 1, binding = 1, std430) readonly buffer SceneVolumesBuffer { SceneVolume volumes[]; } gSceneVolumes;
// One NanoVDB float grid per slot (NanoVDB's own layout, read through volume/NanoVDB.glsl). Index with a
// constant only: the device need not support dynamic indexing of buffer arrays.
layout(set = 1, binding = 2, std430) readonly buffer SceneGridBuffer { uint words[]; } gSceneGrids[SCENE_MAX_GRIDS];
// Per volume: MajorantGridHeader {ivec3 origin; uint brickSize; uvec3 dims; float outside;} then float cells.
layout(set = 1, binding = 3, std430) readonly buffer SceneMajorantsBuffer { uint words[]; } gSceneMajorants;
layout(set = 1, binding = 4, std430) readonly buffer SceneBvhNodesBuffer { BVHNode nodes[]; } gSceneBvhNodes;
layout(set = 1, binding = 5, std430) readonly buffer SceneBvhTrianglesBuffer { BVHTriangle triangles[]; } gSceneBvhTriangles;
layout(set = 1, binding = 6, std430) readonly buffer SceneVerticesBuffer { Vertex vertices[]; } gSceneVertices;
layout(set = 1, binding = 7, std430) readonly buffer SceneIndicesBuffer { uint indices[]; } gSceneIndices;  // 3 per triangle
layout(set = 1, binding = 8, std430) readonly buffer SceneMaterialIdsBuffer { uint ids[]; } gSceneMaterialIds;
layout(set = 1, binding = 9, std430) readonly buffer SceneMaterialsBuffer { Material materials[]; } gSceneMaterials;
layout(set = 1, binding = 10, std430) readonly buffer SceneLightsBuffer { PackedLight lights[]; } gSceneLights;
// Light power CDF: cdf[0] = 0, cdf[lightCount] = 1.
layout(set = 1, binding = 11, std430) readonly buffer SceneLightCdfBuffer { float cdf[]; } gSceneLightCdf;
// Light index of each mesh triangle, or 0xffffffff.
layout(set = 1, binding = 12, std430) readonly buffer SceneTriangleLightsBuffer { uint lights[]; } gSceneTriangleLights;
// Environment radiance, lat-long RGBA32F, row 0 up; read with texelFetch (nearest, as sampled).
layout(set = 1, binding = 13) uniform sampler2D gSceneEnvMap;
// conditionalCdf[height][width + 1], then marginalCdf[height + 1] at offset height * (width + 1).
layout(set = 1, binding = 14, std430) readonly buffer SceneEnvCdfBuffer { float cdf[]; } gSceneEnvCdf;
// blackbodyRadiance(T) at T_i = blackbodyMaxKelvin * i / (blackbodyCount - 1), rgb.
layout(set = 1, binding = 15, std430) readonly buffer SceneBlackbodyBuffer { vec4 entries[]; } gSceneBlackbody;

#endif
