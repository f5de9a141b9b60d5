// RGB -> spectrum: smooth, bounded, and round-tripping back to the same RGB.
#include <gtest/gtest.h>

#include "spectral/rgb_upsampling.h"
#include "spectral/spectrum.h"

using namespace spectrace;

TEST(RgbUpsampling, RoundTripsToTheSameRgb) {
    const std::array<double, 3> colours[] = {
        {0.5, 0.5, 0.5}, {0.8, 0.2, 0.1}, {0.1, 0.6, 0.2}, {0.05, 0.1, 0.7}, {0.9, 0.85, 0.2},
        {0.3, 0.02, 0.4}, {0.55, 0.55, 0.5}, {0.02, 0.025, 0.04}, {0.95, 0.95, 0.95}, {0.7, 0.08, 0.06},
    };
    for (const auto& c : colours) {
        const auto s = fit_reflectance_rgb(c);
        const auto back = reflectance_to_rgb(s);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(back[k], c[k], 1e-4) << c[0] << " " << c[1] << " " << c[2];
    }
}

TEST(RgbUpsampling, SpectraAreBoundedAndSmooth) {
    const auto s = fit_reflectance_rgb({0.8, 0.2, 0.1});
    double prev = s.at(360);
    for (double nm = 360; nm <= 830; nm += 1) {
        const double v = s.at(nm);
        EXPECT_GT(v, 0.0);
        EXPECT_LT(v, 1.0);
        EXPECT_LT(std::abs(v - prev), 0.05) << nm;  // no jumps between neighbouring nanometres
        prev = v;
    }
}

TEST(RgbUpsampling, GreyIsExactlyConstant) {
    const auto s = fit_reflectance_rgb({0.25, 0.25, 0.25});
    EXPECT_NEAR(s.at(400), 0.25, 1e-12);
    EXPECT_NEAR(s.at(700), 0.25, 1e-12);
}

TEST(RgbUpsampling, EmitterWhiteIsD65OfUnitLuminance) {
    const Spectrum white = Spectrum::from_rgb({1, 1, 1}, true);
    // Shape of D65: the ratio between two wavelengths matches the table's.
    EXPECT_NEAR(white.at(450) / white.at(560), 117.008 / 100.0, 2e-3);
    const Spectrum bright = Spectrum::from_rgb({4, 4, 4}, true);
    EXPECT_NEAR(bright.at(500) / white.at(500), 4.0, 1e-9);
}
