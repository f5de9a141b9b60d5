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
#include "geometry/transform.h"
#include "util/vec3.h"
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

namespace {

// A diffuse surface through `at`, much larger than the view, lit by a point light and seen from
// `distance` through a 2 degree field (whitted, and a line spectrum: no noise at all). Over so
// small a field the image is all but uniform, so any dark pixel is a shadow ray that met the
// surface it left.
Scene lit_surface(const std::string& shape, std::array<double, 3> at, double distance) {
    const double a = 30 * M_PI / 180, d = distance;
    return support::scene_from_json(fmt::format(R"({{
      "camera": {{"position": [{0}, {1}, {2}], "look_at": [{3}, {4}, {5}], "fov": 2}},
      "film": {{"width": 32, "height": 32}},
      "render": {{"spp": 1, "integrator": "whitted"}},
      "materials": {{"white": {{"type": "lambert", "reflectance": 0.8}}}},
      "shapes": [{6}],
      "lights": [{{"type": "point", "position": [{7}, {8}, {9}], "spectrum": {{"lines": [[550, 1]]}}, "scale": {10}}}]}})",
        at[0], at[1] + d * std::sin(a), at[2] + d * std::cos(a), at[0], at[1], at[2], shape, at[0] + 0.3 * d,
        at[1] + 2 * d, at[2] + d, d * d));
}

// The surfaces, all through `at` and tilted off the axes (an axis-aligned surface keeps its hit
// points exact by luck): a sphere of radius 1000 d touching it, two triangles 2000 d across, a
// plane, a box and a prism.
std::vector<std::pair<std::string, std::string>> surfaces_through(std::array<double, 3> at, double d) {
    const Vec3 p{at[0], at[1], at[2]}, n = normalize(Vec3{0.2, 1, 0.3});
    const Vec3 u = normalize(cross(n, Vec3{0, 0, 1})), v = cross(n, u);
    const double r = 1000 * d, x = at[0], y = at[1], z = at[2];
    const Vec3 c = p - n * r;
    const Vec3 box_shift = p - Transform::rotate(Vec3{1, 0, 0.4}, 20).point(Vec3{0, r, 0});
    auto corner = [&](double a, double b) {
        const Vec3 q = p + u * (a * r) + v * (b * r);
        return fmt::format("[{:.17g}, {:.17g}, {:.17g}]", q.x, q.y, q.z);
    };
    return {{"sphere", fmt::format(R"({{"type": "sphere", "center": [{:.17g}, {:.17g}, {:.17g}], "radius": {}, "material": "white"}})",
                                   c.x, c.y, c.z, r)},
            {"mesh", fmt::format(R"({{"type": "mesh", "material": "white", "vertices": [{}, {}, {}, {}], "indices": [[0, 1, 2], [0, 2, 3]]}})",
                                 corner(-1, -1), corner(1, -1), corner(1, 1), corner(-1, 1))},
            {"plane", fmt::format(R"({{"type": "plane", "point": [{}, {}, {}], "normal": [{}, {}, {}], "material": "white"}})", p.x, p.y,
                                  p.z, n.x, n.y, n.z)},
            // A box 2000 d wide tilted by 20 degrees, its top face's centre at `at`, and a prism
            // turned over (by 200 degrees) with its base's centre there.
            {"box", fmt::format(R"({{"type": "box", "size": [{0}, {0}, {0}], "material": "white",
                                  "transform": {{"rotate": {{"axis": [1, 0, 0.4], "angle": 20}}, "translate": [{1:.17g}, {2:.17g}, {3:.17g}]}}}})",
                                2 * r, box_shift.x, box_shift.y, box_shift.z)},
            {"prism", fmt::format(R"({{"type": "prism", "apex": 60, "side": {0}, "length": {0}, "material": "white",
                                    "transform": {{"rotate": {{"axis": [1, 0, 0.4], "angle": 200}}, "translate": [{1}, {2}, {3}]}}}})",
                                  2 * r, x, y, z)}};
}

}  // namespace

TEST(Origins, SurfacesFarLargerThanTheirHitPointCastNoShadowOnThemselves) {
    // A point near the world origin on a sphere of radius R, or on a triangle with vertices R
    // away, carries rounding error of the size of R (from the centre, or the vertices it is made
    // of), not of |p|: its offset must come from those too, at every scale (before, the sphere
    // and the mesh were black here from 1e-3 to 1e3). The mesh's diagonal passes through `at`:
    // seen from 1e-3 it also found a crack there, where contracted multiply-adds had made the
    // two triangles' edge tests disagree (kernels/width/mesh.cl).
    for (const bool fp64 : {false, true})
    for (double distance : {1e-3, 1.0, 1e4})
        for (std::array<double, 3> at : {std::array<double, 3>{0, 0, 0}, std::array<double, 3>{0.37 * distance, 0, 0.13 * distance}})
            for (const auto& [name, shape] : surfaces_through(at, distance)) {
                RenderControls controls;
                controls.fp64 = fp64;
                const RenderResult r = render(support::device(), lit_surface(shape, at, distance), controls);
                double lo = 1e300, hi = 0;
                for (std::size_t i = 1; i < r.xyz.size(); i += 3) lo = std::min(lo, double(r.xyz[i])), hi = std::max(hi, double(r.xyz[i]));
                for (std::size_t i = 1; i < r.xyz.size(); i += 3)
                    if (r.xyz[i] < 0.9 * hi) std::printf("dark pixel %zu: %g of %g\n", i / 3, r.xyz[i], hi);
                EXPECT_GT(hi, 0) << name;
                EXPECT_GT(lo / hi, 0.9) << name << " through (" << at[0] << ", " << at[1] << ", " << at[2] << ") seen from "
                                        << distance << (fp64 ? " (fp64)" : "");
            }
}

namespace {

// A beam meets a glass slab (n = 1.5, 0.2 thick) whose front face passes through `at`, at
// `incidence` degrees, and lights a diffuse screen 0.3 behind it, which the camera sees from above
// the slab (light tracer: the image is what the screen receives, splatted).
Scene beam_through_slab(std::array<double, 3> at, double incidence, std::uint32_t seed) {
    const double a = incidence * M_PI / 180;
    const double x = at[0], y = at[1], z = at[2];
    return support::scene_from_json(fmt::format(R"({{
      "camera": {{"position": [{0}, {1}, {2}], "look_at": [{3}, {4}, {2}], "fov": 70}},
      "film": {{"width": 32, "height": 32}},
      "spectral": {{"range": [500, 600], "bins": 4}},
      "render": {{"spp": 64, "integrator": "light", "max_depth": 16, "seed": {5}}},
      "materials": {{"glass": {{"type": "dielectric", "ior": 1.5}}, "screen": {{"type": "lambert", "reflectance": 0.8}}}},
      "shapes": [{{"type": "box", "size": [0.2, 1, 4], "material": "glass", "transform": {{"translate": [{6}, {4}, {7}]}}}},
        {{"type": "rectangle", "corner": [{3}, {8}, {9}], "edge_u": [0, 2, 0], "edge_v": [0, 0, 4], "material": "screen"}}],
      "lights": [{{"type": "beam", "center": [{10}, {4}, {11}], "direction": [{12}, 0, {13}], "radius": 0.01, "spectrum": 1, "scale": 100}}]}})",
        x + 0.35, y + 1.2, z - 0.7, x + 0.5, y, seed, x + 0.1, z - 1, y - 1, z - 3, x - std::cos(a), z + std::sin(a), std::cos(a),
        -std::sin(a)));
}

}  // namespace

TEST(Origins, ABeamThroughASlabAtTheOriginTransmitsAsOneShiftedAway) {
    // The issue's case: a beam through a slab at the origin lost 6.0 % of its transmitted light at
    // 30 degrees, 1.6 % at Brewster's angle and 0.3 % at 70. The screen's light must equal the
    // same scene's shifted away from the origin, within 4 standard errors of the difference over
    // 8 seeds (the seeds' own spread).
    for (double incidence : {30.0, 56.31, 70.0}) {
        std::vector<double> at_origin, shifted;
        for (std::uint32_t seed = 1; seed <= 8; ++seed) {
            at_origin.push_back(mean_y(render(support::device(), beam_through_slab({0, 0, 0}, incidence, seed))));
            shifted.push_back(mean_y(render(support::device(), beam_through_slab({0.37, 0.21, 0.13}, incidence, seed + 100))));
        }
        auto mean_and_variance = [](const std::vector<double>& v) {
            double m = 0, q = 0;
            for (double x : v) m += x / v.size();
            for (double x : v) q += (x - m) * (x - m) / (v.size() - 1);
            return std::pair{m, q / v.size()};
        };
        const auto [a, va] = mean_and_variance(at_origin);
        const auto [b, vb] = mean_and_variance(shifted);
        ASSERT_GT(b, 0) << incidence << " degrees: the beam must reach the screen";
        EXPECT_NEAR(a / b, 1.0, 4 * std::sqrt(va + vb) / b) << incidence << " degrees";
        RecordProperty(fmt::format("incidence {}", incidence), fmt::format("{:.5f} +- {:.5f}", a / b, std::sqrt(va + vb) / b));
    }
}
