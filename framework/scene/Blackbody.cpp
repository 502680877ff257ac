// Blackbody: Planck's law through the CIE 1931 observer to linear Rec.709.
#include "scene/Blackbody.h"

#include <algorithm>
#include <cmath>

#include "core/Error.h"

namespace ghost {

namespace {

// One asymmetric Gaussian lobe of the Wyman-Sloan-Shirley colour-matching-function fit.
double lobe(double lambda, double mu, double sigmaLow, double sigmaHigh) {
    double t = (lambda - mu) / (lambda < mu ? sigmaLow : sigmaHigh);
    return std::exp(-0.5 * t * t);
}

// Planck spectral radiance at wavelength lambda (nm), temperature T (K), in W / (sr m^2 nm).
double planck(double lambdaNm, double T) {
    const double h = 6.62607015e-34, c = 2.99792458e8, kB = 1.380649e-23;
    double l = lambdaNm * 1e-9;
    return 2.0 * h * c * c / (l * l * l * l * l) / std::expm1(h * c / (l * kB * T)) * 1e-9;
}

// Unnormalized XYZ of a blackbody (1 nm steps over 360..830 nm).
void blackbodyXYZ(double T, double& X, double& Y, double& Z) {
    X = Y = Z = 0;
    for (double l = 360.0; l <= 830.0; l += 1.0) {
        double B = planck(l, T);
        X += B * (1.056 * lobe(l, 599.8, 37.9, 31.0) + 0.362 * lobe(l, 442.0, 16.0, 26.7) -
                  0.065 * lobe(l, 501.1, 20.4, 26.2));
        Y += B * (0.821 * lobe(l, 568.8, 46.9, 40.5) + 0.286 * lobe(l, 530.9, 16.3, 31.1));
        Z += B * (1.217 * lobe(l, 437.0, 11.8, 36.0) + 0.681 * lobe(l, 459.0, 26.0, 13.8));
    }
}

double referenceLuminance() {
    static const double Yref = [] {
        double X, Y, Z;
        blackbodyXYZ(kBlackbodyReferenceKelvin, X, Y, Z);
        return Y;
    }();
    return Yref;
}

}  // namespace

float3 blackbodyRadiance(float kelvin) {
    if (!(kelvin >= 400.f)) return {0, 0, 0};
    double X, Y, Z;
    blackbodyXYZ(kelvin, X, Y, Z);
    double s = 1.0 / referenceLuminance();
    X *= s, Y *= s, Z *= s;
    // XYZ -> linear Rec.709 (D65).
    float r = float(3.2404542 * X - 1.5371385 * Y - 0.4985314 * Z);
    float g = float(-0.9692660 * X + 1.8760108 * Y + 0.0415560 * Z);
    float b = float(0.0556434 * X - 0.2040259 * Y + 1.0572252 * Z);
    return {std::max(r, 0.f), std::max(g, 0.f), std::max(b, 0.f)};
}

std::vector<float4> blackbodyTable(float maxKelvin, uint32_t count) {
    GHOST_ASSERT(count >= 2 && maxKelvin > 0, "bad blackbody table size");
    std::vector<float4> table(count);
    for (uint32_t i = 0; i < count; ++i) {
        float3 c = blackbodyRadiance(maxKelvin * float(i) / float(count - 1));
        table[i] = {c.x, c.y, c.z, 0.f};
    }
    return table;
}

}  // namespace ghost
