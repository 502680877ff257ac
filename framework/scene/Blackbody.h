// Blackbody: temperature -> emitted radiance for temperature grids.
//
// A temperature grid value v maps to kelvin T = temperatureOffset + temperatureScale * v (VolumeDesc), and to
// emitted radiance Le = emissionScale * blackbodyRadiance(T) [* the emission grid value, when there is one].
// blackbodyRadiance integrates Planck's law against the CIE 1931 colour-matching functions (the analytic
// multi-lobe fit of Wyman, Sloan and Shirley 2013), converts XYZ to linear Rec.709 RGB (negatives clamped), and
// is scaled so that a 1500 K blackbody has luminance 1 (so 1000 K ~ 0.00035, 2000 K ~ 60, 3000 K ~ 3900, all
// relative). Below 400 K it is 0. On the GPU the same function is a lookup table (blackbodyTable).
#pragma once

#include <vector>

#include "scene/Math.h"

namespace ghost {

constexpr float kBlackbodyReferenceKelvin = 1500.f;

float3 blackbodyRadiance(float kelvin);

// `count` entries at T_i = maxKelvin * i / (count - 1), as float4 (rgb, 0) for std430; lerp between entries
// and clamp at the ends.
std::vector<float4> blackbodyTable(float maxKelvin, uint32_t count);

}  // namespace ghost
