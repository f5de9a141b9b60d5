// Sample patterns: progressive, stratified at every prefix of each batch.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "render/progressive_sequence.h"

using namespace spectrace;

TEST(ProgressiveSequence, EveryPowerOfTwoPrefixOfABatchIsANet) {
    // The first 2^k sub-pixel positions of each batch form a (0, k, 2)-net: one point in every
    // elementary interval of area 2^-k (for every split of k into 2^a x 2^b), at every k.
    for (int batch = 0; batch < kBatches; ++batch)
        for (int k = 0; k <= 8; ++k) {
            const int n = 1 << k;
            std::vector<std::array<float, 2>> p;
            for (int i = 0; i < n; ++i) p.push_back(subpixel_position(static_cast<std::uint32_t>(i * kBatches + batch), 5));
            for (int a = 0; a <= k; ++a) {
                std::set<std::pair<int, int>> cells;
                for (const auto& q : p) {
                    ASSERT_GE(q[0], 0.f);
                    ASSERT_LT(q[0], 1.f);
                    ASSERT_GE(q[1], 0.f);
                    ASSERT_LT(q[1], 1.f);
                    cells.insert({static_cast<int>(q[0] * (1 << a)), static_cast<int>(q[1] * (1 << (k - a)))});
                }
                EXPECT_EQ(cells.size(), static_cast<std::size_t>(n)) << "batch " << batch << ", 2^" << k << " points, 2^" << a;
            }
        }
}

TEST(ProgressiveSequence, BatchesAndSeedsAreIndependentScrambles) {
    EXPECT_EQ(subpixel_position(16, 3), subpixel_position(16, 3));
    EXPECT_NE(subpixel_position(16, 3), subpixel_position(16, 4));
    EXPECT_NE(subpixel_position(0, 3), subpixel_position(1, 3));  // batch 0 and batch 1, first points
    // Each point is uniform on its own: the mean of the first point over many seeds is 1/2.
    double sum = 0;
    for (std::uint32_t seed = 0; seed < 4000; ++seed) sum += subpixel_position(0, seed)[0];
    EXPECT_NEAR(sum / 4000, 0.5, 4 * std::sqrt(1.0 / 12 / 4000));
}
