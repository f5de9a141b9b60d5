// RGB -> smooth spectrum, after Jakob and Hanika, "A Low-Dimensional Function Space for Efficient
// Spectral Upsampling" (Eurographics 2019): s(lambda) = sigmoid(c0 t^2 + c1 t + c2), with t the
// wavelength mapped to [0, 1] over 360-830 nm. The three coefficients are solved on load by Newton's
// method so that the spectrum, seen under D65 by the CIE 1931 observer, reproduces the linear
// Rec.709 triple. The sigmoid keeps every value in (0, 1) and the curve smooth.
#pragma once

#include <array>

namespace spectrace {

struct SigmoidPolynomial {
    std::array<double, 3> c{0, 0, 0};  // c0 t^2 + c1 t + c2
    double at(double nm) const;
};

// Fits a reflectance in (0, 1)^3 (linear Rec.709, D65 white). Grey triples give an exact constant;
// components are clamped into [1e-4, 1 - 1e-4] first (the sigmoid can reach neither end).
SigmoidPolynomial fit_reflectance_rgb(const std::array<double, 3>& rgb);

// The linear Rec.709 colour of a reflectance spectrum under D65 (white = (1, 1, 1)).
std::array<double, 3> reflectance_to_rgb(const SigmoidPolynomial& s);

}  // namespace spectrace
