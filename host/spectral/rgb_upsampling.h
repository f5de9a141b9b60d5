// RGB -> smooth spectrum, after Jakob and Hanika, "A Low-Dimensional Function Space for Efficient
// Spectral Upsampling" (Eurographics 2019): s(lambda) = sigmoid(c0 t^2 + c1 t + c2), with t the
// wavelength mapped to [0, 1] over 360-830 nm. The three coefficients are solved on load by Newton's
// method so that the spectrum, seen under D65 by the CIE 1931 observer, reproduces the linear
// Rec.709 triple. The sigmoid keeps every value in (0, 1) and the curve smooth.
#pragma once

#include <array>
#include <cmath>

#include "spectral/cie.h"

namespace spectrace {

// 1/2 + x / (2 sqrt(1 + x^2)): (0, 1) over the reals, 0 and 1 at the infinities.
// Written as a select, so that a loop over many wavelengths vectorises (0.5 (x / s) is x / (2 s)
// exactly: halving is exact).
inline double sigmoid(double x) {
    const double r = x / std::sqrt(1.0 + x * x);  // NaN at the infinities, where the select takes the sign
    return 0.5 + 0.5 * (std::isinf(x) ? std::copysign(1.0, x) : r);
}

struct SigmoidPolynomial {
    std::array<double, 3> c{0, 0, 0};  // c0 t^2 + c1 t + c2
    // Inline: a pass evaluates every set's lanes in one loop (Spectrum::at over many wavelengths).
    double at(double nm) const {
        const double t = (nm - cie::kTableMinNm) / (cie::kTableMaxNm - cie::kTableMinNm);
        return sigmoid((c[0] * t + c[1]) * t + c[2]);
    }
};

// Fits a reflectance in (0, 1)^3 (linear Rec.709, D65 white). Grey triples give an exact constant;
// components are clamped into [1e-4, 1 - 1e-4] first (the sigmoid can reach neither end).
SigmoidPolynomial fit_reflectance_rgb(const std::array<double, 3>& rgb);

// The same, starting from the solution `near` of a nearby colour `near_rgb` (a table built node by
// node): a few Newton steps where the fit from grey takes many.
SigmoidPolynomial fit_reflectance_rgb_near(const std::array<double, 3>& rgb, const SigmoidPolynomial& near,
                                           const std::array<double, 3>& near_rgb);

// The linear Rec.709 colour of a reflectance spectrum under D65 (white = (1, 1, 1)).
std::array<double, 3> reflectance_to_rgb(const SigmoidPolynomial& s);

}  // namespace spectrace
