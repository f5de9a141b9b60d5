// Sample patterns: sub-pixel multi-jitter per half.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "render/subpixel_schedule.h"

using namespace spectrace;

TEST(SubpixelSchedule, EachHalfIsMultiJittered) {
    for (std::uint32_t spp : {32u, 18u, 14u, 2u}) {
        const auto s = subpixel_schedule(spp, 5);
        ASSERT_EQ(s.size(), 2u * spp);
        for (std::uint32_t half = 0; half < 2; ++half) {
            const std::uint32_t n = (spp + 1 - half) / 2;
            const std::uint32_t m = static_cast<std::uint32_t>(std::sqrt(double(n))), k = (n + m - 1) / m;
            std::set<std::uint32_t> cells, fine_x, fine_y;
            for (std::uint32_t i = half; i < spp; i += 2) {
                const double x = s[2 * i], y = s[2 * i + 1];
                ASSERT_GE(x, 0.0);
                ASSERT_LT(x, 1.0);
                ASSERT_GE(y, 0.0);
                ASSERT_LT(y, 1.0);
                cells.insert(static_cast<std::uint32_t>(y * k) * m + static_cast<std::uint32_t>(x * m));
                fine_x.insert(static_cast<std::uint32_t>(x * m * k));
                fine_y.insert(static_cast<std::uint32_t>(y * m * k));
            }
            // No two samples of a half share a coarse cell or a fine 1-D stratum.
            EXPECT_EQ(cells.size(), n) << spp;
            EXPECT_EQ(fine_x.size(), n) << spp;
            EXPECT_EQ(fine_y.size(), n) << spp;
        }
    }
}

TEST(SubpixelSchedule, IsDeterministicAndSeedDependent) {
    EXPECT_EQ(subpixel_schedule(16, 3), subpixel_schedule(16, 3));
    EXPECT_NE(subpixel_schedule(16, 3), subpixel_schedule(16, 4));
}
