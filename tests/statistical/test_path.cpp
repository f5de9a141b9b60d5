// The path integrator: a white furnace, agreement with whitted where both are exact, and a glass
// slab through stochastic Fresnel choices. Fixed seeds; tolerances from the estimator's own
// spread (the standard error of the mean over pixels), never tuned until green.
#include <gtest/gtest.h>

#include <cmath>

#include <fmt/format.h>

#include "render/renderer.h"
#include "scene/scene_loader.h"
#include "spectral/ior.h"
#include "test_support.h"
#include "util/errors.h"

using namespace spectrace;

TEST(Path, FurnaceInsideAnEmittingDiffuseSphere) {
    // A camera inside a closed sphere of albedo a and emission Le sees Le / (1 - a) everywhere.
    for (const auto& [a, le] : {std::pair{0.5, 0.5}, std::pair{0.8, 0.2}}) {
        const Scene s = support::scene_from_json(fmt::format(R"({{
          "camera": {{"position": [0.2, -0.1, 0.3], "look_at": [0, 0, -1], "fov": 90}},
          "film": {{"width": 24, "height": 24}},
          "render": {{"integrator": "path", "spp": 32, "max_depth": 1000, "seed": 3}},
          "materials": {{"wall": {{"type": "lambert", "reflectance": {}, "emission": {}}}}},
          "shapes": [{{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "wall"}}]}})", a, le));
        const RenderResult r = render(support::device(), s);
        const support::MeanAndError m = support::pixel_mean(r);
        const double expect = le / (1 - a);
        EXPECT_NEAR(m.mean / expect, 1.0, 0.025) << "albedo " << a;
        EXPECT_LT(std::abs(m.mean - expect), 4 * m.standard_error + 1e-9) << "albedo " << a << " se " << m.standard_error;
        EXPECT_EQ(r.stats.nonfinite, 0u);
    }
}

TEST(Path, DiffuseBounceLimitCutsTheFurnaceSeries) {
    // Inside the furnace the radiance is the series Le (1 + a + a^2 + ...), one term per diffuse
    // bounce; with max_diffuse_depth k (and a large max_depth) it stops after a^k: Le (1 - a^(k+1)) /
    // (1 - a). The cut must be consistent between next-event estimation and the emission the
    // paths find (MIS), or the last term would be counted only in part.
    const double a = 0.6, le = 0.5;
    for (int k : {0, 1, 3}) {
        const Scene s = support::scene_from_json(fmt::format(R"({{
          "camera": {{"position": [0.2, -0.1, 0.3], "look_at": [0, 0, -1], "fov": 90}},
          "film": {{"width": 24, "height": 24}},
          "render": {{"integrator": "path", "spp": 32, "max_depth": 1000, "max_diffuse_depth": {}, "seed": 5}},
          "materials": {{"wall": {{"type": "lambert", "reflectance": {}, "emission": {}}}}},
          "shapes": [{{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "wall"}}]}})", k, a, le));
        const support::MeanAndError m = support::pixel_mean(render(support::device(), s));
        const double expect = le * (1 - std::pow(a, k + 1)) / (1 - a);
        EXPECT_LT(std::abs(m.mean - expect), 4 * m.standard_error + 1e-6) << "k " << k << ": " << m.mean << " +- "
                                                                           << m.standard_error << " against " << expect;
    }
}

TEST(Path, AgreesWithWhittedWithoutSpecularChains) {
    // A Lambert plane under a point light: both integrators compute the direct light exactly the
    // same way (indirect light escapes to a black background), so their images agree in the mean.
    Scene s = load_scene(SPECTRACE_SOURCE_DIR "/scenes/lambert-d65.json");
    s.film.width = 48;
    s.film.height = 32;
    s.render.spp = 8;
    const RenderResult w = render(support::device(), s);
    s.render.integrator = Integrator::Path;
    const RenderResult p = render(support::device(), s);
    const support::MeanAndError mw = support::pixel_mean(w), mp = support::pixel_mean(p);
    EXPECT_NEAR(mp.mean / mw.mean, 1.0, 1e-3);
}

TEST(Path, GlassSlabTransmittanceThroughFresnelSampling) {
    // As the whitted slab test, but each interaction picks reflection or refraction by Fresnel
    // probability, with Russian roulette: the mean must still be T = 1 - 2 R0 / (1 + R0).
    const Scene s = support::scene_from_json(R"({
      "camera": {"position": [0, 0, 5], "look_at": [0, 0, 0], "fov": 0.5},
      "film": {"width": 16, "height": 16},
      "spectral": {"range": [500, 600], "bins": 16, "sampling": "centres"},
      "render": {"integrator": "path", "spp": 64, "max_depth": 64, "seed": 8},
      "materials": {"glass": {"type": "dielectric", "ior": 1.5}, "wall": {"type": "emissive", "radiance": 1}},
      "shapes": [{"type": "box", "size": [4, 4, 1], "material": "glass"},
                 {"type": "rectangle", "corner": [-5, -5, -3], "edge_u": [10, 0, 0], "edge_v": [0, 10, 0], "material": "wall"}]})");
    const RenderResult r = render(support::device(), s);
    const support::MeanAndError m = support::pixel_mean(r);
    const double expect = 1 - 2 * 0.04 / 1.04;
    EXPECT_LT(std::abs(m.mean - expect), 4 * m.standard_error + 1e-6) << m.mean << " +- " << m.standard_error;
    EXPECT_NEAR(m.mean, expect, 0.01);
}

TEST(Path, DispersiveGlassSplitsLanesAndKeepsEveryOne) {
    // All the light the camera sees comes through a slab of N-SF11 in front of a white emitter, so
    // it crosses a dispersive interface where the lanes part. Every bin must get the slab's
    // transmittance with all internal reflections, (1 - R) / (1 + R) at its own index: a lane
    // dropped for a hero wavelength would leave its bin dark, a lane counted twice too bright.
    Scene s = support::scene_from_json(R"({
      "camera": {"position": [0, 0, 5], "look_at": [0, 0, 0], "fov": 0.5},
      "film": {"width": 16, "height": 16},
      "spectral": {"range": [400, 720], "bins": 16, "sampling": "centres"},
      "render": {"integrator": "path", "spp": 64, "max_depth": 64, "seed": 3},
      "materials": {"glass": {"type": "dielectric", "ior": {"catalogue": "N-SF11"}}, "wall": {"type": "emissive", "radiance": 1}},
      "shapes": [{"type": "box", "size": [4, 4, 1], "material": "glass"},
                 {"type": "rectangle", "corner": [-5, -5, -3], "edge_u": [10, 0, 0], "edge_v": [0, 10, 0], "material": "wall"}]})");
    const RenderResult r = render(support::device(), s);
    EXPECT_GT(r.stats.lane_splits, 0u);
    EXPECT_EQ(r.stats.nonfinite, 0u);
    EXPECT_EQ(r.stats.dropped_branches, 0u);
    const auto glass = catalogue_glass("N-SF11");
    const std::size_t bins = 16, pixels = r.spectral.size() / bins;
    for (std::size_t b = 0; b < bins; ++b) {
        double m = 0, s2 = 0;
        for (std::size_t p = 0; p < pixels; ++p) m += r.spectral[p * bins + b] / double(pixels);
        for (std::size_t p = 0; p < pixels; ++p) s2 += std::pow(r.spectral[p * bins + b] - m, 2) / double(pixels - 1);
        const double se = std::sqrt(s2 / double(pixels));
        const double n = glass->at(r.bins.centre(static_cast<int>(b))), r0 = std::pow((n - 1) / (n + 1), 2);
        const double expect = (1 - r0) / (1 + r0);
        EXPECT_LT(std::abs(m - expect), 4 * se + 1e-4) << "bin " << b << ": " << m << " +- " << se << " against " << expect;
    }
}

TEST(Path, PhongIsRejectedWithAClearMessage) {
    try {
        parse_scene(R"({"camera": {"position": [0, 0, 1], "look_at": [0, 0, 0]}, "render": {"integrator": "path"},
                        "materials": {"p": {"type": "phong"}}, "shapes": []})", "p.json");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("/materials/p/type"), std::string::npos) << e.what();
    }
}
