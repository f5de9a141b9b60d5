// Ray origins at the world origin (#28): a hit point computed as o + t d carries rounding error of
// the size of |o| and t, not of |p|, so a point near (0, 0, 0) seen from afar was offset too little
// and its next ray met the same surface again. Hit points are now put back on their surface
// (surface_point, kernels/geometry.cl). Each scene here renders as it does shifted away from the
// origin, at every viewing distance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "render/renderer.h"
#include "test_support.h"

using namespace spectrace;

namespace {

double mean_y(const RenderResult& r) { return support::image_mean_luminance(r.xyz); }

double min_y(const RenderResult& r) {
    double m = 1e300;
    for (std::size_t i = 1; i < r.xyz.size(); i += 3) m = std::min(m, static_cast<double>(r.xyz[i]));
    return m;
}

// A glass slab whose front face passes through `at`, seen at 30 degrees from `distance` through a
// 2 degree field over an emitting wall (whitted: deterministic).
Scene slab(std::array<double, 3> at, double distance) {
    const double a = 30 * M_PI / 180, d = distance;
    return support::scene_from_json(fmt::format(R"({{
      "camera": {{"position": [{0}, {1}, {2}], "look_at": [{3}, {4}, {5}], "fov": 2}},
      "film": {{"width": 48, "height": 48}},
      "render": {{"spp": 2, "integrator": "whitted"}},
      "materials": {{"glass": {{"type": "dielectric", "ior": 1.5}}, "wall": {{"type": "emissive", "radiance": 1}}}},
      "shapes": [
        {{"type": "box", "size": [{6}, {6}, {7}], "material": "glass", "transform": {{"translate": [{3}, {4}, {8}]}}}},
        {{"type": "rectangle", "corner": [{9}, {10}, {11}], "edge_u": [{12}, 0, 0], "edge_v": [0, {12}, 0], "material": "wall"}}]}})",
        at[0], at[1] + d * std::sin(a), at[2] + d * std::cos(a), at[0], at[1], at[2], 2 * d, 0.04 * d, at[2] - 0.02 * d,
        at[0] - 50 * d, at[1] - 50 * d, at[2] - 0.6 * d, 100 * d));
}

}  // namespace

TEST(Origins, ASlabThroughTheOriginTransmitsAsOneShiftedAway) {
    // Before: 0.9 % of the light lost over the view and single pixels down to 43 % (at distance 5,
    // the issue's 6 % loss was a beam's at the origin itself).
    for (double distance : {1e-3, 1.0, 5.0, 1e4}) {
        const RenderResult origin = render(support::device(), slab({0, 0, 0}, distance));
        const RenderResult shifted = render(support::device(), slab({0.37 * distance, 0.21 * distance, 0.13 * distance}, distance));
        EXPECT_NEAR(mean_y(origin) / mean_y(shifted), 1.0, 1e-4) << "distance " << distance;
        EXPECT_NEAR(min_y(origin) / min_y(shifted), 1.0, 1e-3) << "distance " << distance;
        EXPECT_EQ(origin.stats.nonfinite, 0u);
    }
}

TEST(Origins, ThePlaneOfLambertD65HasNoDarkPixelAtTheOrigin) {
    // The shipped scene at its own size: pixel (240, 160) sees the plane at the origin, and read
    // 12.5 % darker than its neighbours (170 against 180 codes in the PNG).
    const Scene s = support::shipped_scene("lambert-d65", 480, 320, 16);
    const RenderResult r = render(support::device(), s);
    auto y = [&](int x, int yy) { return static_cast<double>(r.xyz[static_cast<std::size_t>((yy * r.width + x) * 3 + 1)]); };
    double around = 0;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
            if (dx || dy) around += y(240 + dx, 160 + dy) / 8;
    EXPECT_NEAR(y(240, 160) / around, 1.0, 0.01);
}
