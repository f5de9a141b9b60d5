#include "spectral/cie.h"

#include <algorithm>
#include <cmath>

#include "spectral/cie_tables.h"

namespace spectrace::cie {

namespace {

std::array<double, 3> row(std::size_t i) {
    const Cmf1931Row& r = kCmf1931[i];
    return {r.x, r.y, r.z};
}

// Integral over [a, b] inside one 1 nm cell [i, i+1] (table indices) of the linear interpolant.
std::array<double, 3> cell_integral(std::size_t i, double a, double b) {
    const auto lo = row(i), hi = row(i + 1);
    std::array<double, 3> out{};
    const double x0 = kCmfFirstNm + static_cast<double>(i);
    const double ta = a - x0, tb = b - x0;  // in [0, 1]
    for (int k = 0; k < 3; ++k) {
        const double slope = hi[k] - lo[k];
        out[k] = lo[k] * (tb - ta) + 0.5 * slope * (tb * tb - ta * ta);
    }
    return out;
}

}  // namespace

double y_integral_full() {
    static const double value = cmf_integral(kTableMinNm, kTableMaxNm)[1];
    return value;
}

std::array<double, 3> cmf_at(double nm) {
    if (!(nm >= kTableMinNm && nm <= kTableMaxNm)) return {0, 0, 0};
    const double f = nm - kCmfFirstNm;
    const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(f), kCmfCount - 2);
    const double t = f - static_cast<double>(i);
    const auto lo = row(i), hi = row(i + 1);
    return {lo[0] + t * (hi[0] - lo[0]), lo[1] + t * (hi[1] - lo[1]), lo[2] + t * (hi[2] - lo[2])};
}

std::array<double, 3> cmf_integral(double a, double b) {
    std::array<double, 3> sum{0, 0, 0};
    a = std::max(a, kTableMinNm);
    b = std::min(b, kTableMaxNm);
    if (!(b > a)) return sum;
    std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(a - kCmfFirstNm), kCmfCount - 2);
    while (i + 1 < kCmfCount) {
        const double x0 = kCmfFirstNm + static_cast<double>(i);
        const double lo = std::max(a, x0), hi = std::min(b, x0 + 1.0);
        if (hi > lo) {
            const auto c = cell_integral(i, lo, hi);
            for (int k = 0; k < 3; ++k) sum[k] += c[k];
        }
        if (x0 + 1.0 >= b) break;
        ++i;
    }
    return sum;
}

double d65_at(double nm) {
    const double f = (nm - kD65FirstNm) / kD65StepNm;
    if (!(f >= 0.0 && f <= static_cast<double>(kD65Count - 1))) return 0.0;
    const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(f), kD65Count - 2);
    const double t = f - static_cast<double>(i);
    return kD65[i] + t * (kD65[i + 1] - kD65[i]);
}

double illuminant_a_at(double nm) {
    // CIE 15:2004 eq. 1: S_A = 100 (560/lambda)^5 (exp(c2/(2848 * 560 nm)) - 1) / (exp(c2/(2848 lambda)) - 1)
    // with c2 = 1.435e-2 m K: the temperature of 2856 K on today's c2 = 1.4388e-2 m K scale.
    constexpr double c2 = 1.435e-2, t = 2848.0;
    const double lam = nm * 1e-9;
    return 100.0 * std::pow(560e-9 / lam, 5.0) * std::expm1(c2 / (t * 560e-9)) / std::expm1(c2 / (t * lam));
}

std::array<double, 2> chromaticity(const std::array<double, 3>& xyz) {
    const double s = xyz[0] + xyz[1] + xyz[2];
    return {xyz[0] / s, xyz[1] / s};
}

std::array<double, 3> xyz_to_linear_rec709(const std::array<double, 3>& c) {
    return {3.2409699419045226 * c[0] - 1.5373831775700939 * c[1] - 0.4986107602930034 * c[2],
            -0.9692436362808796 * c[0] + 1.8759675015077202 * c[1] + 0.0415550574071756 * c[2],
            0.0556300796969936 * c[0] - 0.2039769588889765 * c[1] + 1.0569715142428786 * c[2]};
}

std::array<double, 3> linear_rec709_to_xyz(const std::array<double, 3>& c) {
    return {0.4123907992659595 * c[0] + 0.3575843393838780 * c[1] + 0.1804807884018343 * c[2],
            0.2126390058715104 * c[0] + 0.7151686787677559 * c[1] + 0.0721923153607337 * c[2],
            0.0193308187155919 * c[0] + 0.1191947797946260 * c[1] + 0.9505321522496606 * c[2]};
}

}  // namespace spectrace::cie
