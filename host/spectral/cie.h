// Colour matching: the CIE 1931 2-degree observer, integrated over wavelength intervals, and the
// standard illuminants. All integrals treat the 1 nm table as piecewise linear.
#pragma once

#include <array>

namespace spectrace::cie {

constexpr double kTableMinNm = 360.0;
constexpr double kTableMaxNm = 830.0;

// Integral of y-bar over the whole 360-830 nm table (trapezoidal, 1 nm). The renderer's Y is
// normalised by it, so an equal-energy radiance of 1 W m^-2 sr^-1 nm^-1 has Y = 1.
double y_integral_full();

// (x-bar, y-bar, z-bar) at lambda (nm), linearly interpolated; zero outside 360-830 nm.
std::array<double, 3> cmf_at(double nm);

// Integral of (x-bar, y-bar, z-bar) over [a, b] nm, exact for the piecewise-linear table.
std::array<double, 3> cmf_integral(double a, double b);

// D65 relative spectral power (100 at 560 nm), linear between the 5 nm samples, zero outside
// 300-830 nm.
double d65_at(double nm);

// CIE illuminant A: Planck's law at 2856 K (CIE 15's formula: 2848 K with c2 = 1.435e-2 m K), 100 at 560 nm.
double illuminant_a_at(double nm);

// CIE XYZ -> xy chromaticity.
std::array<double, 2> chromaticity(const std::array<double, 3>& xyz);

// CIE XYZ (D65) <-> linear Rec.709 / sRGB primaries (IEC 61966-2-1).
std::array<double, 3> xyz_to_linear_rec709(const std::array<double, 3>& xyz);
std::array<double, 3> linear_rec709_to_xyz(const std::array<double, 3>& rgb);

}  // namespace spectrace::cie
