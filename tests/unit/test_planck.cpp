// Planck's law against published values (tests/reference-values.md: spectralcalc via pbrt-v4).
#include <gtest/gtest.h>

#include <cmath>

#include "spectral/planck.h"
#include "spectral/spectrum.h"

using namespace spectrace;

TEST(Planck, MatchesPublishedRadiancePerMetre) {
    struct Case { double nm, kelvin, value; };
    for (const Case c : {Case{483, 6000, 3.1849e13}, Case{600, 6000, 2.86772e13}, Case{500, 3700, 1.59845e12},
                         Case{600, 4500, 7.46497e12}}) {
        const double v = planck_radiance_per_m(c.nm * 1e-9, c.kelvin);
        EXPECT_NEAR(v / c.value, 1.0, 1e-3) << c.nm << " nm, " << c.kelvin << " K";
    }
}

TEST(Planck, MatchesPublishedRadiancePerNanometre) {
    EXPECT_NEAR(planck_radiance_per_nm(456, 5000) / 10997.9, 1.0, 1e-3);
    EXPECT_NEAR(planck_radiance_per_nm(700, 5000) / 11812.0, 1.0, 1e-3);
}

TEST(Planck, AgreesWithTheExactRadiationConstants) {
    // Since the 2019 SI the radiation constants are exact: the first, for spectral radiance,
    // c1L = 2hc^2 = 1.191042972397188...e-16 W m^2 sr^-1, and the second, c2 = hc/k =
    // 1.438776877503934...e-2 m K (CODATA 2018 prints their first ten digits; these are the exact
    // products of h, c and k to 16). The law written with them must match the code's radiance to
    // double rounding: Planck's constant off in its 6th digit (the lecture notes' 6.62620e-34 with
    // its exponent mended) moves the radiance by 2e-5 and more.
    const double c1L = 1.191042972397188e-16, c2 = 1.438776877503934e-2;
    for (double nm : {360.0, 483.0, 555.0, 700.0, 830.0})
        for (double kelvin : {1000.0, 2856.0, 5000.0, 6504.0, 20000.0}) {
            const double m = nm * 1e-9;
            const double expect = c1L / std::pow(m, 5) / std::expm1(c2 / (m * kelvin));
            EXPECT_NEAR(planck_radiance_per_m(m, kelvin) / expect, 1.0, 1e-12) << nm << " nm, " << kelvin << " K";
        }
}

TEST(Planck, WienPeak) {
    EXPECT_NEAR(planck_peak_nm(5000), 579.554, 1e-3);
    EXPECT_NEAR(planck_peak_nm(5778), 501.52, 1e-2);
    // The peak is a maximum of the tabulated law itself.
    const double p = planck_peak_nm(5000);
    EXPECT_GT(planck_radiance_per_nm(p, 5000), planck_radiance_per_nm(p - 0.5, 5000));
    EXPECT_GT(planck_radiance_per_nm(p, 5000), planck_radiance_per_nm(p + 0.5, 5000));
}

TEST(Planck, BlackbodySpectrumIsNormalisedToItsPeak) {
    const Spectrum s(BlackbodySpectrum{5000});
    EXPECT_NEAR(s.at(planck_peak_nm(5000)), 1.0, 1e-12);
    EXPECT_NEAR(s.at(700) / s.at(456), 11812.0 / 10997.9, 1e-3);
}

TEST(Planck, StaysFiniteAtExtremes) {
    for (double t : {1.0, 100.0, 1e5, 1e6})
        for (double nm : {360.0, 830.0}) {
            const double v = planck_radiance_per_nm(nm, t);
            EXPECT_TRUE(std::isfinite(v) && v >= 0) << nm << " nm " << t << " K";
        }
}
