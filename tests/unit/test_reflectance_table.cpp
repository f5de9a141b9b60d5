// The table of RGB reflectance coefficients (spectral/reflectance_table.h) against the colours it
// stands for: every colour's spectrum, seen by the CIE observer under D65, gives back the colour.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "color/delta_e.h"
#include "spectral/cie.h"
#include "spectral/reflectance_table.h"

using namespace spectrace;

namespace {

std::array<double, 3> colour_of(const ReflectanceCoefficients& r) {
    return reflectance_to_rgb(SigmoidPolynomial{{r.c0, r.c1, r.c2}});
}

// What the fit aims at: components held inside the sigmoid's open range (rgb_upsampling.h).
std::array<double, 3> target(const std::array<double, 3>& rgb) {
    return {std::clamp(rgb[0], 1e-4, 1 - 1e-4), std::clamp(rgb[1], 1e-4, 1 - 1e-4), std::clamp(rgb[2], 1e-4, 1 - 1e-4)};
}

}  // namespace

// Uniform, saturated and dark colours: the largest error of a component, and CIEDE2000 against
// D65 white. Jakob and Hanika's 64^3 table is the reference design; this 33^3 one, with nodes
// dense at both ends of each axis and brightness interpolated in the sigmoid's argument, measured
// worst 1.7e-3 and CIEDE2000 0.18 (mean 0.034): far below a just-noticeable difference (1).
TEST(ReflectanceTable, GivesBackEveryColourFarBelowAJustNoticeableDifference) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0, 1);
    const auto white = cie::linear_rec709_to_xyz({1, 1, 1});
    double worst = 0, worst_de = 0, mean_de = 0;
    std::array<double, 3> worst_rgb{};
    constexpr int kColours = 6000;
    for (int n = 0; n < kColours; ++n) {
        std::array<double, 3> rgb{u(rng), u(rng), u(rng)};
        if (n % 3 == 1) rgb[static_cast<std::size_t>(n % 2)] *= 1e-2;
        if (n % 5 == 0)
            for (double& c : rgb) c *= 0.05;
        const auto want = target(rgb);
        const auto got = colour_of(reflectance_coefficients(rgb));
        for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(got[k] - want[k]));
        const double de = delta_e2000(xyz_to_lab(cie::linear_rec709_to_xyz(got), white),
                                      xyz_to_lab(cie::linear_rec709_to_xyz(want), white));
        if (de > worst_de) worst_de = de, worst_rgb = rgb;
        mean_de += de / kColours;
    }
    std::printf("reflectance table: worst component error %.2e; CIEDE2000 worst %.2f at (%.4f, %.4f, %.4f), mean %.3f\n",
                worst, worst_de, worst_rgb[0], worst_rgb[1], worst_rgb[2], mean_de);
    EXPECT_LT(worst, 2.5e-3);
    EXPECT_LT(worst_de, 0.3);
    EXPECT_LT(mean_de, 0.05);
}

// The compiled-in table is the fit of today's code (a stale table would differ): nodes of a few
// slices fitted again here, on every face.
TEST(ReflectanceTable, IsTheFitOfItsNodes) {
    for (int face = 0; face < 3; ++face)
        for (const int k : {0, 5, kReflectanceSlices / 2, kReflectanceSlices - 1}) {
            const auto slice = fit_grid_slice(kReflectanceAxis, face, reflectance_slice_z(k));
            const float* stored = kReflectanceTable + ((static_cast<std::size_t>(face) * kReflectanceSlices + k) * kReflectanceSliceNodes) * 3;
            for (std::size_t n = 0; n < slice.size(); n += 37)
                for (int c = 0; c < 3; ++c) EXPECT_EQ(stored[3 * n + c], static_cast<float>(slice[n].c[c])) << face << " " << k << " " << n;
        }
}

TEST(ReflectanceTable, GreysAreFlatAndTheEndsAreHeld) {
    for (const double g : {0.0, 0.02, 0.18, 0.5, 0.9, 1.0}) {
        const ReflectanceCoefficients r = reflectance_coefficients({g, g, g});
        EXPECT_NEAR(r.c0, 0.f, 1e-5f) << g;
        EXPECT_NEAR(r.c1, 0.f, 1e-5f) << g;
        const auto rgb = colour_of(r);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(rgb[k], std::clamp(g, 1e-4, 1 - 1e-4), 2e-5) << g;
    }
    // Outside [0, 1] a component is clamped: an HDR texel is a white reflectance, not more.
    const auto over = colour_of(reflectance_coefficients({3, -1, 0.5}));
    const auto held = colour_of(reflectance_coefficients({1, 0, 0.5}));
    for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(over[k], held[k]);
}
