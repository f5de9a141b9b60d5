// The table of RGB emitter coefficients (spectral/emitter_table.h) against the colours it stands
// for: every colour's spectrum, seen by the CIE observer under D65, gives back the colour.
#include <gtest/gtest.h>

#include <chrono>
#include <random>

#include "spectral/emitter_table.h"
#include "spectral/rgb_upsampling.h"

using namespace spectrace;

namespace {

// The linear Rec.709 colour of the spectrum the coefficients describe, as spectrum.h's RGB
// emitter: scale x sigmoid x D65 of unit luminance (which reflectance_to_rgb's white stands for).
std::array<double, 3> colour_of(const EmitterCoefficients& e) {
    const auto rgb = reflectance_to_rgb(SigmoidPolynomial{{e.c0, e.c1, e.c2}});
    return {e.scale * rgb[0], e.scale * rgb[1], e.scale * rgb[2]};
}

}  // namespace

TEST(EmitterTable, GivesBackEveryColourWithinAThousandthOfItsLargestComponent) {
    const auto t0 = std::chrono::steady_clock::now();
    emitter_coefficients({1, 0.5, 0.25});  // builds the table
    const double build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0, 1);
    double worst = 0;
    std::array<double, 3> worst_rgb{};
    for (int n = 0; n < 3000; ++n) {
        // Uniform, saturated (a component near 0) and dim colours, at HDR scales.
        std::array<double, 3> rgb{u(rng), u(rng), u(rng)};
        if (n % 3 == 1) rgb[static_cast<std::size_t>(n % 2)] *= 1e-3;
        const double scale = std::pow(10.0, 4 * u(rng) - 2);
        for (double& c : rgb) c *= scale;
        const double m = std::max({rgb[0], rgb[1], rgb[2]});
        const auto got = colour_of(emitter_coefficients(rgb));
        for (int k = 0; k < 3; ++k) {
            const double e = std::abs(got[k] - rgb[k]) / m;
            if (e > worst) worst = e, worst_rgb = {rgb[0] / m, rgb[1] / m, rgb[2] / m};
        }
    }
    std::printf("emitter table: built in %.2f s; worst colour error %.2e of the largest component at (%.4f, %.4f, %.4f)\n",
                build_s, worst, worst_rgb[0], worst_rgb[1], worst_rgb[2]);
    EXPECT_LT(worst, 1e-3);
}

TEST(EmitterTable, GreysAreExactlyD65AndBlackIsZero) {
    for (const double g : {1e-3, 0.18, 1.0, 250.0}) {
        const EmitterCoefficients e = emitter_coefficients({g, g, g});
        EXPECT_EQ(e.c0, 0.f);
        EXPECT_EQ(e.c1, 0.f);
        EXPECT_NEAR(e.c2, 0.f, 1e-6f);
        EXPECT_FLOAT_EQ(e.scale, static_cast<float>(2 * g));
    }
    const EmitterCoefficients black = emitter_coefficients({0, -1, 0});
    EXPECT_EQ(black.scale, 0.f);
}
