// Photon merging's radius schedule (render/merge_radius.h): Knaus and Zwicker's recursion
// r_{i+1}^2 = r_i^2 (i + alpha) / (i + 1), its i^((alpha - 1) / 2) fall, and the pass count at
// which a target error may first stop a render.
#include <gtest/gtest.h>

#include <cmath>

#include "render/merge_radius.h"

using namespace spectrace;

TEST(MergeRadius, FollowsKnausAndZwickersRecursionFromTheFirstPass) {
    EXPECT_DOUBLE_EQ(merge_radius(2.0, 0), 2.0);
    double r2 = 4.0;  // the recursion itself, in double
    for (std::uint64_t i = 1; i < 5000; ++i) {
        r2 *= (static_cast<double>(i) + kMergeAlpha) / (static_cast<double>(i) + 1);
        // lgamma's cancellation: about 1e-16 of ln Gamma(i + 1) (render/merge_radius.cpp).
        const double tolerance = (1e-14 + 1e-15 * std::lgamma(static_cast<double>(i) + 2)) * std::sqrt(r2);
        ASSERT_NEAR(merge_radius(2.0, i), std::sqrt(r2), tolerance) << "pass " << i + 1;
    }
}

TEST(MergeRadius, FallsAsTheSixthRootOfThePassesForAlphaTwoThirds) {
    // r_i / r_1 -> i^((alpha - 1) / 2) / sqrt(Gamma(1 + alpha)), Gamma(i + a) / Gamma(i + 1) ~ i^(a - 1).
    const double i = 1e8, expected = std::pow(i, (kMergeAlpha - 1) / 2) / std::sqrt(std::tgamma(1 + kMergeAlpha));
    EXPECT_NEAR(merge_radius(1.0, static_cast<std::uint64_t>(i) - 1), expected, 1e-6 * expected);
}

TEST(MergeRadius, PassesUntilARadiusAreTheFirstWhoseRadiusIsThatSmall) {
    const int n = passes_until_merge_radius(2.0, 1.0);
    EXPECT_LE(merge_radius(2.0, static_cast<std::uint64_t>(n - 1)), 1.0);
    EXPECT_GT(merge_radius(2.0, static_cast<std::uint64_t>(n - 2)), 1.0);
    EXPECT_EQ(n, 87);  // the default's, which README and `check` quote
    EXPECT_EQ(passes_until_merge_radius(1.0, 1.0), 1);
    EXPECT_EQ(passes_until_merge_radius(0.5, 1.0), 1);
}
