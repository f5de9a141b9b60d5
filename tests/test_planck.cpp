// Planck's law against published values (../shared/reference/optics.md: spectralcalc via pbrt-v4).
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

TEST(Planck, UsesTheExactSiConstants) {
    EXPECT_EQ(kPlanck, 6.62607015e-34);
    EXPECT_EQ(kSpeedOfLight, 299792458.0);
    EXPECT_EQ(kBoltzmann, 1.380649e-23);
    // 2hc^2 and c2 = hc/k from the reference.
    EXPECT_NEAR(2 * kPlanck * kSpeedOfLight * kSpeedOfLight / 1.1910430e-16, 1.0, 1e-7);
    EXPECT_NEAR(kPlanck * kSpeedOfLight / kBoltzmann / 0.0143877688, 1.0, 1e-8);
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
