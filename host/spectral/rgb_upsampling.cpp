#include "spectral/rgb_upsampling.h"

#include <algorithm>
#include <cmath>

#include "spectral/cie.h"

namespace spectrace {

namespace {

constexpr double kMinNm = cie::kTableMinNm;

// D65-weighted CMFs at 1 nm, normalised so a unit reflectance gives Y = 1.
struct WeightedObserver {
    std::array<std::array<double, 3>, 471> w{};
    WeightedObserver() {
        double ysum = 0;
        for (int i = 0; i < 471; ++i) {
            const double nm = kMinNm + i;
            const auto c = cie::cmf_at(nm);
            const double e = cie::d65_at(nm);
            for (int k = 0; k < 3; ++k) w[i][k] = c[k] * e;
            ysum += w[i][1];
        }
        std::array<double, 3> white{0, 0, 0};
        for (auto& r : w)
            for (int k = 0; k < 3; ++k) white[k] += (r[k] /= ysum);
        // The D65 table's white (x, y) = (0.312727, 0.329023) differs from the Rec.709 matrix's
        // rounded (0.3127, 0.3290) in the fifth digit; dividing by it makes a unit reflectance
        // exactly (1, 1, 1).
        white_rgb = cie::xyz_to_linear_rec709(white);
    }
    std::array<double, 3> white_rgb{1, 1, 1};
};

const WeightedObserver& observer() {
    static const WeightedObserver o;
    return o;
}

std::array<double, 3> rgb_of(const std::array<double, 3>& c) {
    SigmoidPolynomial s{c};
    return reflectance_to_rgb(s);
}

// Solves J dx = -f for a 3x3 system (Cramer's rule; J is small and well conditioned here).
bool solve3(const double J[3][3], const std::array<double, 3>& f, std::array<double, 3>& dx) {
    const double det = J[0][0] * (J[1][1] * J[2][2] - J[1][2] * J[2][1]) -
                       J[0][1] * (J[1][0] * J[2][2] - J[1][2] * J[2][0]) +
                       J[0][2] * (J[1][0] * J[2][1] - J[1][1] * J[2][0]);
    if (!(std::abs(det) > 1e-300)) return false;
    for (int col = 0; col < 3; ++col) {
        double M[3][3];
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) M[r][c] = (c == col) ? -f[r] : J[r][c];
        const double d = M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) -
                         M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
                         M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
        dx[col] = d / det;
    }
    return true;
}

}  // namespace

std::array<double, 3> reflectance_to_rgb(const SigmoidPolynomial& s) {
    const auto& o = observer();
    std::array<double, 3> xyz{0, 0, 0};
    for (int i = 0; i < 471; ++i) {
        const double v = s.at(kMinNm + i);
        for (int k = 0; k < 3; ++k) xyz[k] += v * o.w[i][k];
    }
    auto rgb = cie::xyz_to_linear_rec709(xyz);
    for (int k = 0; k < 3; ++k) rgb[k] /= o.white_rgb[k];
    return rgb;
}

namespace {

std::array<double, 3> clamped(const std::array<double, 3>& rgb) {
    std::array<double, 3> c;
    for (int k = 0; k < 3; ++k) c[k] = std::clamp(rgb[k], 1e-4, 1.0 - 1e-4);
    return c;
}

// Newton's method along `steps` targets from `from` (whose solution c is) to `to` (clamped):
// continuation keeps each step inside Newton's basin for saturated colours (the same strategy as
// Jakob and Hanika's optimiser, along one path).
SigmoidPolynomial continue_fit(std::array<double, 3> c, const std::array<double, 3>& from, const std::array<double, 3>& to,
                               int steps) {
    for (int step = 1; step <= steps; ++step) {
        const double a = static_cast<double>(step) / steps;
        std::array<double, 3> target;
        for (int k = 0; k < 3; ++k) target[k] = from[k] + a * (to[k] - from[k]);
        for (int it = 0; it < 30; ++it) {
            const auto cur = rgb_of(c);
            std::array<double, 3> f{cur[0] - target[0], cur[1] - target[1], cur[2] - target[2]};
            if (std::max({std::abs(f[0]), std::abs(f[1]), std::abs(f[2])}) < 1e-10) break;
            double J[3][3];
            for (int j = 0; j < 3; ++j) {
                auto cp = c;
                const double h = 1e-6 * std::max(1.0, std::abs(c[j]));
                cp[j] += h;
                const auto p = rgb_of(cp);
                for (int r = 0; r < 3; ++r) J[r][j] = (p[r] - cur[r]) / h;
            }
            std::array<double, 3> dx;
            if (!solve3(J, f, dx)) break;
            // Damp long steps: the sigmoid saturates and a full step can overshoot badly.
            const double len = std::sqrt(dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2]);
            const double damp = len > 20.0 ? 20.0 / len : 1.0;
            for (int j = 0; j < 3; ++j) c[j] += damp * dx[j];
        }
    }
    return SigmoidPolynomial{c};
}

}  // namespace

SigmoidPolynomial fit_reflectance_rgb(const std::array<double, 3>& rgb_in) {
    const std::array<double, 3> rgb = clamped(rgb_in);
    // A grey has the exact solution s = const: sigmoid(c2) = g.
    if (rgb[0] == rgb[1] && rgb[1] == rgb[2]) {
        const double g = rgb[0], x = (2 * g - 1) / (2 * std::sqrt(g * (1 - g)));
        return SigmoidPolynomial{{0, 0, x}};
    }
    return continue_fit({0, 0, 0}, {0.5, 0.5, 0.5}, rgb, 16);
}

SigmoidPolynomial fit_reflectance_rgb_near(const std::array<double, 3>& rgb, const SigmoidPolynomial& near,
                                           const std::array<double, 3>& near_rgb) {
    return continue_fit(near.c, clamped(near_rgb), clamped(rgb), 2);
}

}  // namespace spectrace
