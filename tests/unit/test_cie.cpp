// CIE 1931 tables and bin-integrated colour matching.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "render/wavelength_lanes.h"
#include "render/progressive_sequence.h"
#include "spectral/cie.h"
#include "spectral/cie_tables.h"

using namespace spectrace;

TEST(Cie, TableSumsMatchTheReference) {
    double sx = 0, sy = 0, sz = 0;
    for (const auto& r : cie::kCmf1931) {
        sx += r.x;
        sy += r.y;
        sz += r.z;
    }
    EXPECT_NEAR(sx, 106.8655, 1e-4);
    EXPECT_NEAR(sy, 106.8569, 1e-4);
    EXPECT_NEAR(sz, 106.8923, 1e-4);
}

TEST(Cie, TableSpotValues) {
    EXPECT_DOUBLE_EQ(cie::cmf_at(555)[1], 1.0);
    const auto c = cie::cmf_at(600);
    EXPECT_NEAR(c[0], 1.0622, 1e-4);
    EXPECT_NEAR(c[1], 0.631, 1e-4);
    EXPECT_NEAR(c[2], 0.0008, 1e-4);
}

TEST(Cie, IntegralOverTheTableIsTheTrapezoidSum) {
    const auto all = cie::cmf_integral(360, 830);
    const auto first = cie::cmf_at(360), last = cie::cmf_at(830);
    EXPECT_NEAR(all[1], 106.8569 - 0.5 * (first[1] + last[1]), 1e-4);
    // Integrals add over adjoining intervals with non-integer ends.
    const auto a = cie::cmf_integral(360, 512.37), b = cie::cmf_integral(512.37, 830);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[k] + b[k], all[k], 1e-10);
    // Over a sub-nanometre interval the integral is the value times the width.
    const auto small = cie::cmf_integral(555.0, 555.001);
    EXPECT_NEAR(small[1] / 0.001, 1.0, 1e-4);
}

TEST(Cie, EqualEnergyWhitePoint) {
    const auto xy = cie::chromaticity(cie::cmf_integral(360, 830));
    EXPECT_NEAR(xy[0], 0.33331, 1e-4);
    EXPECT_NEAR(xy[1], 0.33329, 1e-4);
}

TEST(Cie, D65WhitePointFromItsTable) {
    std::array<double, 3> xyz{0, 0, 0};
    for (int nm = 360; nm <= 830; ++nm) {
        const auto c = cie::cmf_at(nm);
        for (int k = 0; k < 3; ++k) xyz[k] += c[k] * cie::d65_at(nm);
    }
    const auto xy = cie::chromaticity(xyz);
    EXPECT_NEAR(xy[0], 0.31271, 1e-4);
    EXPECT_NEAR(xy[1], 0.32902, 1e-4);
    EXPECT_NEAR(100 * xyz[0] / xyz[1], 95.047, 1e-2);
    EXPECT_NEAR(100 * xyz[2] / xyz[1], 108.883, 1e-2);
    EXPECT_NEAR(cie::d65_at(560), 100.0, 1e-9);
}

TEST(Cie, IlluminantAIsPlanckAt2856K) {
    EXPECT_NEAR(cie::illuminant_a_at(560), 100.0, 1e-9);
    // CIE 15 table for A: 380 nm -> 9.7951, 780 nm -> 241.675.
    EXPECT_NEAR(cie::illuminant_a_at(380), 9.7951, 1e-3);
    EXPECT_NEAR(cie::illuminant_a_at(780), 241.675, 1e-2);
}

TEST(Cie, Rec709MatrixMatchesThePublishedOneAndInverts) {
    const auto r = cie::xyz_to_linear_rec709({1, 0, 0});
    EXPECT_NEAR(r[0], 3.2406, 1e-3);
    EXPECT_NEAR(r[1], -0.9689, 1e-3);
    EXPECT_NEAR(r[2], 0.0557, 1e-3);
    const auto back = cie::linear_rec709_to_xyz(cie::xyz_to_linear_rec709({0.3, 0.5, 0.2}));
    EXPECT_NEAR(back[0], 0.3, 1e-12);
    EXPECT_NEAR(back[1], 0.5, 1e-12);
    EXPECT_NEAR(back[2], 0.2, 1e-12);
}

TEST(Bins, WeightsAreBinIntegralsAndSumToTheRange) {
    for (int n : {1, 3, 16, 20, 64}) {
        const WavelengthLanes bins(380, 780, n);
        EXPECT_EQ(bins.lanes() % 16, 0);
        EXPECT_EQ(static_cast<int>(bins.xyz_weights().size()), n);
        EXPECT_EQ(static_cast<int>(bins.lane_xyz_weights().size()), bins.lanes());
        std::array<double, 3> sum{0, 0, 0};
        for (const auto& w : bins.xyz_weights())
            for (int k = 0; k < 3; ++k) sum[k] += w[k];
        const auto expect = cie::cmf_integral(380, 780);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(sum[k], expect[k] / cie::y_integral_full(), 1e-6) << n;
        for (int l = n; l < bins.lanes(); ++l) EXPECT_EQ(bins.lane_xyz_weights()[static_cast<std::size_t>(l)][1], 0.f);
    }
}

TEST(Bins, EveryPowerOfTwoPrefixOfABatchIsStratifiedInsideEachBin) {
    // Sample s belongs to batch s % kBatches as its (s / kBatches)-th: within each batch the
    // first 2^k wavelengths of every bin take each of the bin's 2^k strata exactly once, at every
    // k, so a render stopped at any power of two keeps every bin stratified.
    const WavelengthLanes bins(400, 700, 5);
    for (int batch = 0; batch < kBatches; ++batch)
        for (int count : {1, 2, 4, 8, 16, 32}) {
            for (int b = 0; b < 5; ++b) {
                std::vector<int> strata(static_cast<std::size_t>(count), 0);
                for (int i = 0; i < count; ++i) {
                    const auto s = sample_wavelengths(bins, static_cast<std::uint32_t>(i * kBatches + batch), 9, true);
                    const double u = (s[static_cast<std::size_t>(b)] - 400 - b * bins.width()) / bins.width();
                    ASSERT_GE(u, 0.0);
                    ASSERT_LT(u, 1.0);
                    strata[static_cast<std::size_t>(u * count)]++;
                }
                for (int k : strata) EXPECT_EQ(k, 1) << count;
            }
        }
    const auto centres = sample_wavelengths(bins, 3, 9, false);
    EXPECT_FLOAT_EQ(centres[2], static_cast<float>(bins.centre(2)));
    EXPECT_NE(sample_wavelengths(bins, 3, 9, true), sample_wavelengths(bins, 3, 10, true));
}

TEST(Bins, ImportanceSamplingKeepsEveryBinUnbiasedAndFindsANarrowPeak) {
    // A 2 nm wide emission peak inside a 20 nm bin. The bin's mean of f = the peak is estimated by
    // sum of f(nm) * weight over the schedule's samples: with the density set to the peak the
    // estimate must stay unbiased (over 400 seeds, within four standard errors of the exact mean,
    // as with uniform jitter) and its spread must shrink.
    auto peak = [](double nm) { return std::exp(-0.5 * std::pow((nm - 551.3) / 1.0, 2)) + 0.02; };
    double exact = 0;
    for (int i = 0; i < 200000; ++i) exact += peak(540 + (i + 0.5) * 20.0 / 200000) / 200000;
    auto estimate = [&](const WavelengthLanes& bins, std::uint32_t seed, int spp) {
        double sum = 0;
        for (int i = 0; i < spp; ++i) {
            const double nm = sample_wavelengths(bins, static_cast<std::uint32_t>(i), seed, true)[1];
            EXPECT_GE(nm, 540.0);
            EXPECT_LT(nm, 560.0);
            sum += peak(nm) * bins.lane_weight(1, nm);
        }
        return sum / spp;
    };
    WavelengthLanes uniform(520, 580, 3), importance(520, 580, 3);
    importance.set_sampling_density(peak);
    ASSERT_TRUE(importance.importance_sampled());
    EXPECT_EQ(uniform.lane_weight(1, 550), 1.0);
    std::array<double, 2> mean{}, var{};
    const int seeds = 400, spp = 4;
    std::array<std::vector<double>, 2> values;
    for (std::uint32_t seed = 1; seed <= seeds; ++seed) {
        values[0].push_back(estimate(uniform, seed, spp));
        values[1].push_back(estimate(importance, seed, spp));
    }
    for (int k = 0; k < 2; ++k) {
        for (double v : values[k]) mean[k] += v / seeds;
        for (double v : values[k]) var[k] += (v - mean[k]) * (v - mean[k]) / (seeds - 1);
        EXPECT_LT(std::abs(mean[k] - exact), 4 * std::sqrt(var[k] / seeds)) << (k ? "importance" : "uniform");
    }
    // Measured about 6x at 4 samples per pixel; each variance is known to 7 % from 400 seeds.
    EXPECT_LT(var[1], var[0] / 4) << "variance " << var[1] << " vs uniform " << var[0];
    // The weights are bounded by the uniform half of the density.
    for (double nm = 540.01; nm < 560; nm += 0.1) EXPECT_LE(importance.lane_weight(1, nm), 2.0 + 1e-12);
}
