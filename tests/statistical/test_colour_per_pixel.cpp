// Colour at the default sample count: a neutral scene's frame keeps its white. With every pixel of
// a pass on the same wavelengths, each frame's colour error was one draw, and lambert-d65 at 16 spp
// came out magenta or green (frame-mean CIEDE2000 mean 1.9, max 5.0 over 32 seeds). Each pixel now
// takes one of ST_WAVELENGTH_SETS sets.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "color/delta_e.h"
#include "render/renderer.h"
#include "scene/scene_loader.h"
#include "spectral/cie.h"
#include "test_support.h"

using namespace spectrace;

namespace {

// The XYZ of D65 over [a, b] nm through the CMFs (both piecewise linear in their tables: a
// 0.05 nm midpoint rule is exact to 1e-7), scaled to Y = 1.
std::array<double, 3> d65_white(double a, double b) {
    std::array<double, 3> w{0, 0, 0};
    const double h = 0.05;
    for (double nm = a + h / 2; nm < b; nm += h) {
        const auto c = cie::cmf_at(nm);
        for (int k = 0; k < 3; ++k) w[k] += c[k] * cie::d65_at(nm) * h;
    }
    return {w[0] / w[1], 1.0, w[2] / w[1]};
}

}  // namespace

TEST(ColourPerPixel, ANeutralFramesWhiteHoldsAtSixteenSamples) {
    Scene s = load_scene(SPECTRACE_SOURCE_DIR "/scenes/lambert-d65.json");
    s.film.width = 64;
    s.film.height = 43;
    ASSERT_EQ(s.render.spp, 16);
    ASSERT_EQ(s.spectral.bins, 16);
    const std::array<double, 3> white = d65_white(s.spectral.min_nm, s.spectral.max_nm);
    double sum = 0, worst = 0;
    const int seeds = 32;
    for (int seed = 1; seed <= seeds; ++seed) {
        s.render.seed = static_cast<std::uint32_t>(seed);
        const RenderResult r = render(support::device(), s);
        std::array<double, 3> mean{0, 0, 0};
        for (std::size_t i = 0; i < r.xyz.size(); ++i) mean[i % 3] += r.xyz[i];
        ASSERT_GT(mean[1], 0);
        const std::array<double, 3> xyz{mean[0] / mean[1], 1.0, mean[2] / mean[1]};
        const double de = delta_e2000(xyz_to_lab(xyz, white), xyz_to_lab(white, white));
        sum += de;
        worst = std::max(worst, de);
    }
    std::printf("lambert-d65 64x43, 16 spp, 16 bins, %d seeds: frame-mean CIEDE2000 mean %.3f, max %.3f\n", seeds,
                sum / seeds, worst);
    EXPECT_LE(sum / seeds, 0.3);
}
