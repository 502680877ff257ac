#version 460
// DensityPyramidDown: one level of one volume's density pyramid from the level before it, for the density and the
// conservative copy at once (framework/scene/DensityPyramid.h): per axis the average of 2 voxels, or of 3 with the
// weights (n - i, n, i + 1) / (2n + 1) for an odd size.
#include "DensityPyramidBuild.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 4) in;
layout(push_constant) uniform Push {
    ivec3 dimsIn; uint densityIn;    // the finer level and where it starts (words)
    ivec3 dimsOut; uint densityOut;  // this level
    vec3 oddWeightScale; uint conservativeIn;
    uint conservativeOut;
} pc;

void main() {
    ivec3 o = ivec3(gl_GlobalInvocationID);
    if (any(greaterThanEqual(o, pc.dimsOut))) return;
    PyramidTaps tx = pyramidTaps(pc.dimsIn.x, pc.dimsOut.x, o.x, pc.oddWeightScale.x);
    PyramidTaps ty = pyramidTaps(pc.dimsIn.y, pc.dimsOut.y, o.y, pc.oddWeightScale.y);
    PyramidTaps tz = pyramidTaps(pc.dimsIn.z, pc.dimsOut.z, o.z, pc.oddWeightScale.z);
    precise float density = 0.0, conservative = 0.0;
    for (int k = 0; k < tz.count; ++k)
        for (int j = 0; j < ty.count; ++j)
            for (int i = 0; i < tx.count; ++i) {
                precise float w = tx.w[i] * ty.w[j] * tz.w[k];
                uint at = pyramidIndex(pc.dimsIn, ivec3(tx.first + i, ty.first + j, tz.first + k));
                density += gPyramidDensity.values[pc.densityIn + at] * w;
                conservative += gPyramidConservative.values[pc.conservativeIn + at] * w;
            }
    uint at = pyramidIndex(pc.dimsOut, o);
    gPyramidDensity.values[pc.densityOut + at] = density;
    gPyramidConservative.values[pc.conservativeOut + at] = conservative;
}
