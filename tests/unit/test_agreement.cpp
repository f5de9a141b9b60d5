// The agreement helper (support::same_image) that the statistical tests compare estimates with:
// Student's t against published values, its false alarms on synthetic estimates of one image at
// the rate it promises, and failures where light is moved or recoloured.
#include <gtest/gtest.h>

#include <random>

#include "test_support.h"

using namespace spectrace;

namespace {

// `seeds` per-seed estimates of kBlocks^2 x 3 block values around `truth`, each with noise `sd`.
support::OverSeeds noisy(const std::vector<double>& truth, double sd, int seeds, std::mt19937& rng) {
    std::normal_distribution<double> noise(0.0, sd);
    std::vector<std::vector<double>> runs(static_cast<std::size_t>(seeds), truth);
    for (auto& r : runs)
        for (double& v : r) v += noise(rng);
    return support::over_seed_values(runs);
}

std::vector<double> flat_image(double value) { return std::vector<double>(support::kBlocks * support::kBlocks * 3, value); }

}  // namespace

TEST(Agreement, StudentTMatchesPublishedCriticalValues) {
    // Two-sided critical values of Student's t (e.g. NIST/SEMATECH e-Handbook, table 1.3.6.7.2).
    EXPECT_NEAR(support::student_t_two_sided_p(2.364624, 7), 0.05, 1e-6);
    EXPECT_NEAR(support::student_t_two_sided_p(3.499483, 7), 0.01, 1e-6);
    EXPECT_NEAR(support::student_t_two_sided_p(12.706205, 1), 0.05, 1e-6);
    EXPECT_NEAR(support::student_t_two_sided_p(1.959964, 1e7), 0.05, 1e-6);  // the normal limit
    EXPECT_NEAR(support::student_t_two_sided_quantile(0.001, 7), 5.407883, 1e-5);
    EXPECT_DOUBLE_EQ(support::student_t_two_sided_p(0, 7), 1.0);
}

TEST(Agreement, FalseAlarmsAreAsRareAsPromised) {
    // 2000 pairs of estimates of one image (8 seeds each, normal noise): the helper promises at
    // most 1e-3 false alarms per pair (Sidak over the blocks, the smallest Welch degrees of
    // freedom), so about 2 or fewer are expected; 8 or more would be a 1-in-3000 event.
    std::mt19937 rng(20261221);
    int alarms = 0;
    for (int trial = 0; trial < 2000; ++trial)
        alarms += !support::same_image(noisy(flat_image(100), 3, 8, rng), noisy(flat_image(100), 3, 8, rng));
    EXPECT_LT(alarms, 8);
}

TEST(Agreement, MovedOrRecolouredLightFails) {
    std::mt19937 rng(7);
    const std::vector<double> truth = flat_image(100);
    EXPECT_TRUE(support::same_image(noisy(truth, 0.5, 8, rng), noisy(truth, 0.5, 8, rng)));
    // A tenth of one block's light in its neighbour: the image's total is the same.
    std::vector<double> moved = truth;
    for (int c = 0; c < 3; ++c) {
        moved[static_cast<std::size_t>(c)] -= 10;
        moved[static_cast<std::size_t>(3 + c)] += 10;
    }
    EXPECT_FALSE(support::same_image(noisy(truth, 0.5, 8, rng), noisy(moved, 0.5, 8, rng)));
    // X up and Z down by 5 % everywhere, Y the same: a colour shift that the mean Y cannot see.
    std::vector<double> recoloured = truth;
    for (std::size_t i = 0; i < recoloured.size(); i += 3) {
        recoloured[i] *= 1.05;
        recoloured[i + 2] *= 0.95;
    }
    EXPECT_FALSE(support::same_image(noisy(truth, 0.5, 8, rng), noisy(recoloured, 0.5, 8, rng)));
    // Black everywhere on both sides agrees; light on one side only does not.
    EXPECT_TRUE(support::same_image(noisy(flat_image(0), 0, 8, rng), noisy(flat_image(0), 0, 8, rng)));
    EXPECT_FALSE(support::same_image(noisy(flat_image(0), 0, 8, rng), noisy(flat_image(1), 0, 8, rng)));
}
