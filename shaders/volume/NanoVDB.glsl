// NanoVDB: reading the scene's NanoVDB float grids through NanoVDB's own GLSL header (nanovdb/PNanoVDB.h, 32-bit
// addressing). The header normally reads one global `pnanovdb_buf_data[]`; here a custom buffer type names a grid
// slot of gSceneGrids, and each read indexes the buffer array with the slot where the device allows it
// (GHOST_DYNAMIC_BUFFER_INDEXING), else picks the slot's buffer with a switch of constant indices. Voxel centres
// sit at integer index coordinates, as on the CPU (framework/scene/NanoGrid.h).
#ifndef GHOST_NANOVDB_GLSL
#define GHOST_NANOVDB_GLSL

#include "scene/SceneBindings.glsl"

#extension GL_EXT_control_flow_attributes : require

#define PNANOVDB_GLSL
#define PNANOVDB_ADDRESS_32
#define PNANOVDB_BUF_CUSTOM

struct pnanovdb_buf_t {
    uint slot;  // index into gSceneGrids
};

uint pnanovdb_buf_read_uint32(pnanovdb_buf_t buf, uint byte_offset) {
    uint w = byte_offset >> 2u;
#ifdef GHOST_DYNAMIC_BUFFER_INDEXING
    // The device indexes buffer arrays (Device.cpp): slots come from the volume records, dynamically uniform.
    // About 3x faster on lavapipe than the switch below (ghost-bench-pathtracer --levers).
    return gSceneGrids[buf.slot].words[w];
#else
    switch (buf.slot) {
        case 0u: return gSceneGrids[0].words[w];
        case 1u: return gSceneGrids[1].words[w];
        case 2u: return gSceneGrids[2].words[w];
        case 3u: return gSceneGrids[3].words[w];
        case 4u: return gSceneGrids[4].words[w];
        case 5u: return gSceneGrids[5].words[w];
    }
    return 0u;
#endif
}
uvec2 pnanovdb_buf_read_uint64(pnanovdb_buf_t buf, uint byte_offset) {
    return uvec2(pnanovdb_buf_read_uint32(buf, byte_offset), pnanovdb_buf_read_uint32(buf, byte_offset + 4u));
}
#define pnanovdb_grid_type_t uint
#define PNANOVDB_GRID_TYPE_GET(grid_typeIn, nameIn) pnanovdb_grid_type_constants[grid_typeIn].nameIn

#include <nanovdb/PNanoVDB.h>

#if SCENE_MAX_GRIDS != 6
#error "pnanovdb_buf_read_uint32 has one case per grid slot: update it with SCENE_MAX_GRIDS"
#endif

// A cached read accessor on one grid slot (reuse it for nearby lookups: it remembers the last leaf and nodes).
struct NanoAccessor {
    pnanovdb_buf_t buf;
    pnanovdb_readaccessor_t acc;
};

NanoAccessor nanoAccessor(uint slot) {
    NanoAccessor a;
    a.buf.slot = slot;
    pnanovdb_grid_handle_t grid;
    grid.address.byte_offset = 0u;
    pnanovdb_tree_handle_t tree = pnanovdb_grid_get_tree(a.buf, grid);
    pnanovdb_readaccessor_init(a.acc, pnanovdb_tree_get_root(a.buf, tree));
    return a;
}

// The voxel value at integer index coordinates (the background outside the active tree).
float nanoValue(inout NanoAccessor a, ivec3 ijk) {
    pnanovdb_address_t address = pnanovdb_readaccessor_get_value_address(PNANOVDB_GRID_TYPE_FLOAT, a.buf, a.acc, ijk);
    return pnanovdb_read_float(a.buf, address);
}

// Nearest voxel centre to a continuous index-space position.
float nanoSampleNearest(inout NanoAccessor a, vec3 indexPos) { return nanoValue(a, ivec3(floor(indexPos + 0.5))); }

// Trilinear between the 8 voxel centres around a continuous index-space position, weighted as
// NanoGrid::sampleTrilinear (lerp along x, then y, then z). One lookup site in a loop keeps the inlined code small.
float nanoSampleTrilinear(inout NanoAccessor a, vec3 indexPos) {
    vec3 base = floor(indexPos);
    vec3 f = indexPos - base;
    ivec3 i = ivec3(base);
    float v[8];
    [[dont_unroll]] for (int c = 0; c < 8; ++c) v[c] = nanoValue(a, i + ivec3(c & 1, (c >> 1) & 1, c >> 2));
    float c00 = v[0] * (1.0 - f.x) + v[1] * f.x;
    float c10 = v[2] * (1.0 - f.x) + v[3] * f.x;
    float c01 = v[4] * (1.0 - f.x) + v[5] * f.x;
    float c11 = v[6] * (1.0 - f.x) + v[7] * f.x;
    float c0 = c00 * (1.0 - f.y) + c10 * f.y;
    float c1 = c01 * (1.0 - f.y) + c11 * f.y;
    return c0 * (1.0 - f.z) + c1 * f.z;
}

// Stochastic trilinear: one of the 8 voxel centres around the position, corner (dx, dy, dz) drawn with its
// trilinear weight (per axis: the upper voxel with probability f, from the 24-bit uniforms of `r`), so the
// expected value is exactly nanoSampleTrilinear's and every value lies within the 8 (below any majorant of them).
float nanoSampleStochastic(inout NanoAccessor a, vec3 indexPos, uvec3 r) {
    vec3 base = floor(indexPos);
    vec3 u = vec3(r >> 8u) * (1.0 / 16777216.0);
    return nanoValue(a, ivec3(base) + ivec3(lessThan(u, indexPos - base)));
}

#endif
