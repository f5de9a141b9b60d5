// The transmitting and retro-reflective materials end to end: every integrator estimates the same
// image of them. Fixed seeds; tolerances from the estimators' own spread (standard errors over
// independent renders), never tuned until green.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "render/renderer.h"
#include "test_support.h"

using namespace spectrace;

namespace {

// `base` with every "KEY" replaced by its value.
std::string fill(std::string base, const std::vector<std::pair<std::string, std::string>>& keys) {
    for (const auto& [key, value] : keys)
        for (auto at = base.find(key); at != std::string::npos; at = base.find(key)) base.replace(at, key.size(), value);
    return base;
}

}  // namespace

TEST(Scattering, WhittedAndPathAgreeOnDirectLightThroughASheetAndOffARetroreflector) {
    // A point light above a diffusely transmitting sheet, seen from below, a retro-reflective
    // sphere lit by a light beside the camera, and a third light behind a mixed transmitter behind
    // the camera (its straight pass lets it light the floor and the sphere). With one interaction the path tracer's next-event estimation is whitted's
    // shadow-ray shading, lights behind the sheet and through the pass included, so the images
    // agree but for rounding.
    const Scene s = support::scene_from_json(R"({
      "camera": {"position": [0, -0.2, 3], "look_at": [0, 0.3, 0], "fov": 55},
      "film": {"width": 40, "height": 30},
      "render": {"integrator": "whitted", "spp": 4, "max_depth": 1},
      "materials": {"sheet": {"type": "diffuse_transmission", "reflectance": 0.25, "transmittance": {"rgb": [0.7, 0.5, 0.2]}},
                    "retro": {"type": "retroreflective", "diffuse": 0.1, "retro": 0.85, "exponent": 40},
                    "window": {"type": "mixed_transmission", "diffuse_transmittance": 0.2, "specular_transmittance": {"rgb": [0.3, 0.6, 0.5]}},
                    "floor": {"type": "lambert", "reflectance": 0.5}},
      "shapes": [{"type": "rectangle", "corner": [-1.5, 1, -1], "edge_u": [0, 0, 2], "edge_v": [3, 0, 0], "material": "sheet"},
                 {"type": "rectangle", "corner": [-2, -0.6, 3.6], "edge_u": [4, 0, 0], "edge_v": [0, 2.6, 0], "material": "window"},
                 {"type": "plane", "point": [0, -0.6, 0], "normal": [0, 1, 0], "material": "floor"},
                 {"type": "sphere", "center": [0.4, 0.2, 0], "radius": 0.35, "material": "retro"}],
      "lights": [{"type": "point", "position": [-0.5, 2.5, 0], "spectrum": {"illuminant": "D65"}, "scale": 4},
                 {"type": "point", "position": [0.3, -0.1, 3], "spectrum": {"blackbody": 4000}, "scale": 2},
                 {"type": "point", "position": [-0.4, 0.6, 4.5], "spectrum": {"blackbody": 6500}, "scale": 10}]})");
    const RenderResult w = render(support::device(), s);
    Scene shut = s;  // the window without its straight pass: the light behind it is gone
    for (auto& m : shut.materials)
        if (m.name == "window") m.as<ThinSheetMaterial>()->specular_transmittance = SurfaceSpectrum{Spectrum::constant(0)};
    EXPECT_LT(support::image_mean_luminance(render(support::device(), shut).xyz), 0.9 * support::image_mean_luminance(w.xyz));
    Scene p = s;
    p.render.integrator = Integrator::Path;
    const RenderResult r = render(support::device(), p);
    const double mw = support::image_mean_luminance(w.xyz), mp = support::image_mean_luminance(r.xyz);
    EXPECT_GT(mw, 0.0);
    EXPECT_NEAR(mp / mw, 1.0, 1e-3);
    EXPECT_EQ(w.stats.nonfinite + r.stats.nonfinite, 0u);
}

TEST(Scattering, PathAndLightAgreeWithTransmittingSheetsAndARetroreflector) {
    // An area light over two sheets, one transmitting diffusely and one a mixed transmitter
    // (diffuse and straight through), a Lambert floor and a retro-reflective sphere. The camera
    // sees the sheets from below but nothing through the straight pass (the light tracer cannot
    // splat through a specular surface). Both estimators are unbiased: means over 8 seeds agree
    // within four standard errors.
    const Scene base = support::scene_from_json(R"({
      "camera": {"position": [0, 0.6, 3.5], "look_at": [0, 0.4, 0], "fov": 50},
      "film": {"width": 32, "height": 24},
      "render": {"spp": 16, "max_depth": 6},
      "materials": {"floor": {"type": "lambert", "reflectance": 0.6},
                    "frosted": {"type": "diffuse_transmission", "reflectance": 0.3, "transmittance": {"rgb": [0.3, 0.5, 0.6]}},
                    "mixed": {"type": "mixed_transmission", "reflectance": 0.1, "diffuse_transmittance": 0.3, "specular_transmittance": 0.5},
                    "retro": {"type": "retroreflective", "diffuse": 0.2, "retro": 0.7, "exponent": 20},
                    "lamp": {"type": "emissive", "radiance": {"blackbody": 5000, "scale": 6}}},
      "shapes": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "floor"},
                 {"type": "rectangle", "corner": [-1.2, 1, -0.6], "edge_u": [0, 0, 1], "edge_v": [1, 0, 0], "material": "frosted"},
                 {"type": "rectangle", "corner": [0.1, 1, -0.6], "edge_u": [0, 0, 1], "edge_v": [1, 0, 0], "material": "mixed"},
                 {"type": "sphere", "center": [0, 0.3, 0.5], "radius": 0.3, "material": "retro"},
                 {"type": "rectangle", "corner": [-0.8, 1.6, -0.3], "edge_u": [1.6, 0, 0], "edge_v": [0, 0, 0.6], "material": "lamp"}]})");
    const auto path = support::over_seeds(base, Integrator::Path);
    const auto light = support::over_seeds(base, Integrator::Light);
    EXPECT_GT(light.mean, 0.0);
    EXPECT_TRUE(support::same_image(path, light)) << "path vs light";
}

TEST(Scattering, StraightPassesAreCrossedByShadowRaysAndCameraLinksAlike) {
    // A point light and an area light above a mixed transmitter, a floor below it, and a camera
    // above looking down through it. The straight pass does not bend rays, so the path tracer's
    // shadow rays (to both lights, with MIS against the BSDF sampling that passes the sheet) and
    // the light tracer's camera connections cross it with tau_s; hybrid leaves light whose first
    // bend is diffuse to the path tracer even behind a pass. All three agree over 8 seeds within
    // four standard errors, and the pass adds light that a sheet without it does not let through.
    const std::string base = R"({
      "camera": {"position": [0, 2.2, 2.2], "look_at": [0, 0, 0], "fov": 45},
      "film": {"width": 32, "height": 24},
      "render": {"spp": 16, "max_depth": 6},
      "materials": {"floor": {"type": "lambert", "reflectance": 0.7},
                    "lamp": {"type": "emissive", "radiance": {"blackbody": 4500, "scale": 3}},
                    "sheet": {"type": "mixed_transmission", "reflectance": 0.1, "diffuse_transmittance": 0.3, "specular_transmittance": PASS}},
      "shapes": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "floor"},
                 {"type": "rectangle", "corner": [-1.5, 1, -1.5], "edge_u": [0, 0, 3], "edge_v": [3, 0, 0], "material": "sheet"},
                 {"type": "rectangle", "corner": [-0.2, 1.5, -0.8], "edge_u": [1.0, 0, 0], "edge_v": [0, 0, 1.0], "material": "lamp"}],
      "lights": [{"type": "point", "position": [-0.3, 1.6, -0.2], "spectrum": {"illuminant": "D65"}, "scale": 0.5}]})";
    const Scene s = support::scene_from_json(fill(base, {{"PASS", "0.5"}}));
    const auto path = support::over_seeds(s, Integrator::Path);
    const auto light = support::over_seeds(s, Integrator::Light);
    const auto hybrid = support::over_seeds(s, Integrator::Hybrid);
    for (const auto& [name, other] : {std::pair{"light", light}, std::pair{"hybrid", hybrid}})
        EXPECT_TRUE(support::same_image(path, other)) << "path vs " << name;
    const auto opaque_pass = support::over_seeds(support::scene_from_json(fill(base, {{"PASS", "0"}})), Integrator::Path);
    EXPECT_GT(path.mean, opaque_pass.mean + 10 * std::hypot(path.standard_error, opaque_pass.standard_error));
    // With a mirror on the floor the hybrid light tracer has a share (the point light's L S D E,
    // which the path tracer cannot find): a straight pass before the mirror or before a diffuse
    // bend must not decide ownership, or hybrid would count L pass D E twice.
    std::string with_mirror = fill(base, {{"PASS", "0.5"}});
    with_mirror.replace(with_mirror.find(R"("shapes": [)"), 11,
                        R"("shapes": [{"type": "rectangle", "corner": [-0.9, 0.02, -0.9], "edge_u": [0.6, 0, 0], "edge_v": [0, 0.3, 0.4], "material": "mirror"}, )");
    with_mirror.replace(with_mirror.find(R"("materials": {)"), 14, R"("materials": {"mirror": {"type": "mirror", "reflectance": 0.9}, )");
    const Scene m = support::scene_from_json(with_mirror);
    const auto light_m = support::over_seeds(m, Integrator::Light);
    const auto hybrid_m = support::over_seeds(m, Integrator::Hybrid);
    EXPECT_TRUE(support::same_image(light_m, hybrid_m)) << "with a mirror: light vs hybrid";
}

TEST(Scattering, PathAndLightAgreeUnderAFrostedCeiling) {
    // All light reaches the floor through a diffusely transmitting ceiling, so every path has a
    // diffuse vertex after the light's own sampling: the light tracer's first bounce must be
    // independent of how the emission was sampled (it once reused the emission's random numbers
    // and lost half this image), and the path tracer's next-event estimation through the sheet
    // must match its BSDF sampling.
    const std::string base = R"({
      "camera": {"position": [0, 0.5, 2.0], "look_at": [0, 0, 0], "fov": 30},
      "film": {"width": 32, "height": 24},
      "render": {"spp": 16, "max_depth": 4},
      "materials": {"floor": {"type": "lambert", "reflectance": 0.6},
                    "frosted": {"type": "diffuse_transmission", "reflectance": 0.2, "transmittance": 0.5},
                    "lamp": {"type": "emissive", "radiance": 4}},
      "shapes": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "floor"},
                 {"type": "rectangle", "corner": [-3, 1, -3], "edge_u": [0, 0, 6], "edge_v": [6, 0, 0], "material": "frosted"},
                 LAMP]})";
    for (const char* lamp : {R"({"type": "rectangle", "corner": [-0.8, 1.6, -0.3], "edge_u": [1.6, 0, 0], "edge_v": [0, 0, 0.6], "material": "lamp"})",
                             R"({"type": "sphere", "center": [0, 1.6, 0], "radius": 0.3, "material": "lamp"})"}) {
        const Scene s = support::scene_from_json(fill(base, {{"LAMP", lamp}}));
        const auto path = support::over_seeds(s, Integrator::Path);
        const auto light = support::over_seeds(s, Integrator::Light);
        EXPECT_TRUE(support::same_image(path, light)) << lamp << ": path vs light";
    }
}

TEST(Scattering, ShadowRaysCrossUpToEightStackedStraightPasses) {
    // A floor lit by a point light above a stack of N clear sheets (straight pass 0.8, nothing
    // else), wide enough that every visible floor point sees the light through all of them:
    // whitted's shadow rays carry 0.8^N for N up to 8; a ninth sheet counts as opaque (the
    // documented limit of kernels/bsdf.cl).
    auto mean_with = [](int sheets) {
        std::string shapes = R"({"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "floor"})";
        for (int i = 0; i < sheets; ++i)
            shapes += fmt::format(R"(, {{"type": "rectangle", "corner": [-5, {}, -5], "edge_u": [0, 0, 10], "edge_v": [10, 0, 0], "material": "clear"}})",
                                  1.0 + 0.1 * i);
        const Scene s = support::scene_from_json(R"({
          "camera": {"position": [0, 0.8, 2], "look_at": [0, 0, 0], "fov": 30},
          "film": {"width": 24, "height": 16},
          "render": {"integrator": "whitted", "spp": 1},
          "materials": {"floor": {"type": "lambert", "reflectance": 0.8},
                        "clear": {"type": "mixed_transmission", "diffuse_transmittance": 0, "specular_transmittance": 0.8}},
          "shapes": [)" + shapes + R"(],
          "lights": [{"type": "point", "position": [0, 3, 0], "spectrum": 1}]})");
        return support::image_mean_luminance(render(support::device(), s).xyz);
    };
    const double open = mean_with(0);
    ASSERT_GT(open, 0.0);
    for (int n : {1, 2, 5, 8}) EXPECT_NEAR(mean_with(n) / open, std::pow(0.8, n), 1e-4) << n << " sheets";
    EXPECT_EQ(mean_with(9), 0.0);
}
