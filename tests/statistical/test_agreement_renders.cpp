// The agreement helper on real renders: two independent sets of seeds of one scene agree; the same
// renders mirrored (light in the wrong place) or with X and Z swapped (a colour error) do not,
// although their mean luminance, the figure the tests once compared, is the same.
#include <gtest/gtest.h>

#include <algorithm>

#include "render/renderer.h"
#include "test_support.h"

using namespace spectrace;

namespace {

enum class Change { None, Mirror, SwapXZ };

// Block sums over seeds first..first+7 of cornell-spectral (path, 32x32, 4 spp), changed as asked.
support::OverSeeds cornell(std::uint32_t first, Change change, double* mean_y) {
    Scene s = support::shipped_scene("cornell-spectral", 32, 32, 4);
    std::vector<std::vector<double>> runs;
    *mean_y = 0;
    for (std::uint32_t k = first; k < first + 8; ++k) {
        s.render.seed = k;
        RenderResult r = render(support::device(), s);
        if (change == Change::Mirror)
            for (int y = 0; y < r.height; ++y)
                for (int x = 0; x < r.width / 2; ++x)
                    for (int c = 0; c < 3; ++c)
                        std::swap(r.xyz[static_cast<std::size_t>((y * r.width + x) * 3 + c)],
                                  r.xyz[static_cast<std::size_t>((y * r.width + r.width - 1 - x) * 3 + c)]);
        if (change == Change::SwapXZ)
            for (std::size_t i = 0; i < r.xyz.size(); i += 3) std::swap(r.xyz[i], r.xyz[i + 2]);
        *mean_y += support::image_mean_luminance(r.xyz) / 8;
        runs.push_back(support::block_sums(r));
    }
    return support::over_seed_values(runs);
}

}  // namespace

TEST(Agreement, FailsOnAMisplacedOrRecolouredRenderThatTheMeanLuminanceMisses) {
    double y_a = 0, y_b = 0, y_mirror = 0, y_swapped = 0;
    const support::OverSeeds a = cornell(1, Change::None, &y_a);
    const support::OverSeeds b = cornell(101, Change::None, &y_b);
    const support::OverSeeds mirrored = cornell(101, Change::Mirror, &y_mirror);
    const support::OverSeeds swapped = cornell(101, Change::SwapXZ, &y_swapped);
    EXPECT_TRUE(support::same_image(a, b));
    EXPECT_FALSE(support::same_image(a, mirrored));  // the red and green walls change sides
    EXPECT_FALSE(support::same_image(a, swapped));
    EXPECT_NEAR(y_mirror, y_b, 1e-6 * y_b);  // mirroring moves light, it does not change the mean
    EXPECT_EQ(y_swapped, y_b);
}
