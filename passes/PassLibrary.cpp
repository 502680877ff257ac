#include "PassLibrary.h"

#include "Accumulate/Accumulate.h"
#include "Blur/Blur.h"
#include "ErrorMeasure/ErrorMeasure.h"
#include "GBuffer/GBuffer.h"
#include "GhostReSTIR/GhostReSTIRInitial.h"
#include "GhostReSTIR/GhostReSTIRShade.h"
#include "GhostReSTIR/GhostReSTIRSpatial.h"
#include "GhostReSTIR/GhostReSTIRTemporal.h"
#include "ImageSource/ImageSource.h"
#include "PathTracer/PathTracer.h"
#include "SceneDebug/SceneDebug.h"
#include "TestPattern/TestPattern.h"
#include "ToneMapper/ToneMapper.h"

namespace ghost::passes {

void registerBuiltinPasses(graph::PassRegistry& r) {
    r.add<TestPattern>("TestPattern", "procedural test image (ramps, checkerboard, moving disc); no scene needed");
    r.add<Blur>("Blur", "Gaussian blur of a 2D texture");
    r.add<SceneDebug>("SceneDebug", "quick look at a scene: BVH surfaces, ray-marched volumes, environment");
    r.add<Accumulate>("Accumulate", "running mean over frames; resets with the graph's history");
    r.add<ToneMapper>("ToneMapper", "exposure, tone curve (linear, Reinhard, ACES) and sRGB to an 8-bit display image");
    r.add<GBuffer>("GBuffer", "primary surfaces through the BVH: position, normals, material id, view direction, motion");
    r.add<PathTracer>("PathTracer", "null-scattering volumetric path tracer (delta/ratio tracking, NEE/phase MIS): the reference");
    r.add<GhostReSTIRInitial>("GhostReSTIR-Initial", "Ghost ReSTIR candidates: one null-scattering path per pixel, its events resampled");
    r.add<GhostReSTIRTemporal>("GhostReSTIR-Temporal", "Ghost ReSTIR temporal reuse: last frame's sample shifted here (hybrid shift), generalized balance heuristic");
    r.add<GhostReSTIRSpatial>("GhostReSTIR-Spatial", "Ghost ReSTIR spatial reuse: neighbours' samples shifted here (hybrid shift), defensive pairwise MIS");
    r.add<GhostReSTIRShade>("GhostReSTIR-Shade", "Ghost ReSTIR final shading F * W, and reservoir debug images");
    r.add<ImageSource>("ImageSource", "an image from an EXR file or from code, e.g. to measure or tone-map it");
    r.add<ErrorMeasure>("ErrorMeasure", "per-pixel error against a reference, and MAPE / relative MSE");
}

}  // namespace ghost::passes
