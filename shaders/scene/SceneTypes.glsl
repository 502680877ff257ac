// SceneTypes: GLSL mirrors of the host structs the scene uploads (framework/scene/*.h, SceneGpu.h). Each layout is
// documented and size-checked on the host; a change there must be made here too.
#ifndef GHOST_SCENE_TYPES_GLSL
#define GHOST_SCENE_TYPES_GLSL

// Camera.h: CameraGpuData (matrices column-major). 464 bytes in std140 and std430.
struct CameraGpuData {
    mat4 view, proj, viewProj, invViewProj, prevViewProj;
    vec3 position; float tanHalfFovY;
    vec3 right; float aspect;
    vec3 up; uint frameIndex;
    vec3 forward; float pad;
    vec2 jitter;      // pixels, in [-0.5, 0.5]
    vec2 resolution;  // pixels
    vec3 prevPosition; float prevTanHalfFovY;  // the previous frame's camera (equal to the above on frame 0)
    vec3 prevRight; float prevAspect;
    vec3 prevUp; float pad1;
    vec3 prevForward; float pad2;
};

// EnvMap.h: EnvMapGpuParams. 32 bytes.
struct EnvMapGpuParams {
    uint width, height;
    float rotateRadians;
    float integral;           // mean of f = luminance * sin(theta) over the texels: pdf_uv = f / integral
    vec3 constantRadiance;    // used when isConstant != 0
    uint isConstant;
};

// SceneGpu.h: SceneGpuParams (std140 uniform block member gScene). 576 bytes.
struct SceneParams {
    CameraGpuData camera;
    EnvMapGpuParams env;
    uint volumeCount, lightCount, triangleCount, environmentLight;  // environmentLight: light index or 0xffffffff
    vec3 boundsMin; float blackbodyMaxKelvin;                       // scene bounds (meshes and volumes)
    vec3 boundsMax; uint blackbodyCount;                            // blackbody table: entries at max * i / (count - 1)
    vec3 envAverage; uint frame;                                    // mean environment radiance; Scene::update's frame
    uint quadLightCount, pad0, pad1, pad2;                          // light-list entries [0, count) hold every quad
};

// BVH.h: BVHNode (32 bytes), BVHTriangle (48 bytes).
struct BVHNode {
    vec3 boundsMin; uint leftOrFirst;  // interior: children leftOrFirst, leftOrFirst + 1; leaf: first triangle
    vec3 boundsMax; uint triCount;     // 0 for interior nodes
};
struct BVHTriangle {
    vec3 v0; uint triangle;  // mesh triangle index
    vec3 e1; float pad0;
    vec3 e2; float pad1;
};

// Mesh.h: Vertex (32 bytes), Material (32 bytes).
struct Vertex {
    vec3 position; float u;
    vec3 normal; float v;
};
struct Material {
    vec3 baseColor; float metallic;
    vec3 emission; float roughness;  // emission is radiance
};

// Lights.h: PackedLight (80 bytes).
const uint kLightQuad = 0u, kLightTriangle = 1u, kLightPoint = 2u, kLightSpot = 3u, kLightEnvironment = 4u;
const uint kLightTwoSided = 1u;
struct PackedLight {
    vec3 position; uint type;  // quad: a corner; triangle: v0; point/spot: the position
    vec3 e1; float area;       // quad/triangle: first edge; spot: unit direction
    vec3 e2; uint flags;       // quad/triangle: second edge
    vec3 emission; float power;
    float cosFalloffStart, cosFalloffEnd;
    uint triangle; float pad;
};

// Volume.h: VolumeGpuParams (144 bytes) and SceneGpu.h: SceneVolume (224 bytes).
const uint kVolumeHasDensity = 1u, kVolumeHasEmission = 2u, kVolumeHasTemperature = 4u;
const uint kVolumeNoOccupancy = 0xffffffffu;  // VolumeGpuParams.occupancyOffset: no occupancy bits (MajorantGrid.h)
const uint kNoGrid = 0xffffffffu;
struct VolumeGpuParams {
    mat4 worldToIndex;  // density grid (or the first grid present)
    vec3 albedo; float densityScale;
    vec3 emissionColor; float emissionScale;
    float anisotropy, temperatureScale, temperatureOffset; uint flags;
    vec3 boundsMin; float majorantMax;  // world bounds; majorantMax = densityScale * max majorant cell
    vec3 boundsMax; uint occupancyOffset;  // the majorant's occupancy bits in gSceneMajorants, or kVolumeNoOccupancy
};
struct SceneVolume {
    VolumeGpuParams params;
    mat4 emissionWorldToIndex;                          // emission / temperature grid world -> index
    uint densityGrid, emissionGrid, temperatureGrid;    // slots of gSceneGrids, or kNoGrid
    uint majorantOffset;                                // word offset of its MajorantGridHeader in gSceneMajorants
};

#endif
