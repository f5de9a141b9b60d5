// The transmitting and retro-reflective materials end to end: every integrator estimates the same
// image of them. Fixed seeds; tolerances from the estimators' own spread (standard errors over
// independent renders), never tuned until green.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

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

struct MeanAndError {
    double mean, standard_error;
};

MeanAndError over_seeds(Scene s, Integrator integrator) {
    s.render.integrator = integrator;
    const auto st = support::over_seeds(s);
    return {st.mean, st.standard_error};
}

}  // namespace

TEST(Scattering, WhittedAndPathAgreeOnDirectLightThroughASheetAndOffARetroreflector) {
    // A point light above a diffusely transmitting sheet, seen from below, and a retro-reflective
    // sphere lit by a light beside the camera. With one interaction the path tracer's next-event
    // estimation is whitted's shadow-ray shading, lights behind the sheet included, so the images
    // agree but for rounding.
    const Scene s = support::scene_from_json(R"({
      "camera": {"position": [0, -0.2, 3], "look_at": [0, 0.3, 0], "fov": 55},
      "film": {"width": 40, "height": 30},
      "render": {"integrator": "whitted", "spp": 4, "max_depth": 1},
      "materials": {"sheet": {"type": "diffuse_transmission", "reflectance": 0.25, "transmittance": {"rgb": [0.7, 0.5, 0.2]}},
                    "retro": {"type": "retroreflective", "diffuse": 0.1, "retro": 0.85, "exponent": 40}},
      "shapes": [{"type": "rectangle", "corner": [-1.5, 1, -1], "edge_u": [0, 0, 2], "edge_v": [3, 0, 0], "material": "sheet"},
                 {"type": "sphere", "center": [0.4, 0.2, 0], "radius": 0.35, "material": "retro"}],
      "lights": [{"type": "point", "position": [-0.5, 2.5, 0], "spectrum": {"illuminant": "D65"}, "scale": 4},
                 {"type": "point", "position": [0.3, -0.1, 3], "spectrum": {"blackbody": 4000}, "scale": 2}]})");
    const RenderResult w = render(support::device(), s);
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
    const auto path = over_seeds(base, Integrator::Path);
    const auto light = over_seeds(base, Integrator::Light);
    EXPECT_GT(light.mean, 0.0);
    EXPECT_LT(std::abs(path.mean - light.mean), 4 * std::hypot(path.standard_error, light.standard_error) + 1e-3 * path.mean)
        << path.mean << " +- " << path.standard_error << " vs " << light.mean << " +- " << light.standard_error;
}

TEST(Hybrid, CountsLightThroughAMixedTransmittersStraightPassOnce) {
    // A point light above a mixed transmitter over a floor. Light that passes straight through and
    // then lights the floor (L S D E) is the light tracer's; light the sheet transmits diffusely
    // is the path tracer's (next-event estimation from the sheet's underside). Hybrid must equal
    // the light tracer, which finds everything here, and the path tracer alone must miss the
    // straight part.
    const std::string base = R"({
      "camera": {"position": [0, 0.5, 3], "look_at": [0, 0, 0], "fov": 50},
      "film": {"width": 32, "height": 24},
      "render": {"spp": 16, "max_depth": 6},
      "materials": {"floor": {"type": "lambert", "reflectance": 0.7},
                    "sheet": {"type": "mixed_transmission", "reflectance": 0.1, "diffuse_transmittance": DIFFUSE, "specular_transmittance": PASS}},
      "shapes": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "floor"},
                 {"type": "rectangle", "corner": [-1.5, 1, -1.5], "edge_u": [0, 0, 3], "edge_v": [3, 0, 0], "material": "sheet"}],
      "lights": [{"type": "point", "position": [0.2, 1.8, -0.3], "spectrum": {"illuminant": "D65"}, "scale": 3}]})";
    const Scene s = support::scene_from_json(fill(base, {{"DIFFUSE", "0.3"}, {"PASS", "0.5"}}));
    const auto hybrid = over_seeds(s, Integrator::Hybrid);
    const auto light = over_seeds(s, Integrator::Light);
    const auto path = over_seeds(s, Integrator::Path);
    const double se = std::hypot(hybrid.standard_error, light.standard_error);
    EXPECT_LT(std::abs(hybrid.mean - light.mean), 4 * se + 1e-3 * light.mean) << hybrid.mean << " vs " << light.mean;
    // The straight pass carries most of the light to the floor; without it the path tracer sees
    // what a sheet without the pass shows.
    const auto no_pass = over_seeds(support::scene_from_json(fill(base, {{"DIFFUSE", "0.3"}, {"PASS", "0"}})), Integrator::Path);
    EXPECT_LT(std::abs(path.mean - no_pass.mean), 4 * std::hypot(path.standard_error, no_pass.standard_error) + 1e-3 * path.mean);
    EXPECT_GT(light.mean, path.mean + 10 * std::hypot(light.standard_error, path.standard_error));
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
        const auto path = over_seeds(s, Integrator::Path);
        const auto light = over_seeds(s, Integrator::Light);
        EXPECT_LT(std::abs(path.mean - light.mean), 4 * std::hypot(path.standard_error, light.standard_error) + 1e-3 * path.mean)
            << lamp << ": " << path.mean << " +- " << path.standard_error << " vs " << light.mean << " +- " << light.standard_error;
    }
}
