// Environment maps (scene/environment_map.h, kernels/environment.cl): the colour of what the map
// holds comes back through the render, directions follow the stated convention, and a furnace
// under a constant map hides a white diffuser and glass (dispersive too, through the packets).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <fstream>

#include "color/color_pipeline.h"
#include "spectral/cie.h"
#include "test_support.h"
#include "util/errors.h"

using namespace spectrace;

namespace {

// A camera at the origin looking along `look` with a narrow view of the map alone, or of a
// sphere filling the view (`material`).
std::string scene_json(const std::string& background, const std::string& look, const std::string& integrator = "path",
                       const std::string& material = "") {
    const std::string shapes = material.empty()
                                   ? R"([{"type": "sphere", "center": [0, -1000, 0], "radius": 1, "material": "m"}])"
                                   : R"([{"type": "sphere", "center": [0, 0, -4], "radius": 1.5, "material": "m"}])";
    return fmt::format(R"({{"camera": {{"position": [0, 0, 0], "look_at": {}, "up": [0, 1, 0], "fov": 8}},
        "film": {{"width": 16, "height": 12}}, "spectral": {{"range": [360, 830], "bins": 16}},
        "render": {{"integrator": "{}", "spp": 64, "max_depth": 64, "seed": 3}},
        "background": {},
        "materials": {{"m": {}}}, "shapes": {}}})",
                       look, integrator, background, material.empty() ? R"({"type": "lambert", "reflectance": 0.5})" : material,
                       shapes);
}

}  // namespace

TEST(Environment, AConstantMapSeenDirectlyGivesItsColourBack) {
    const std::string map = support::write_environment_map("constant", 8, 4, [](int, int) { return std::array<float, 3>{0.2f, 0.5f, 1.0f}; });
    const RenderResult r = render(support::device(), support::scene_from_json(scene_json(
                                                          fmt::format(R"({{"image": "{}", "scale": 3}})", map), "[0, 0, -1]")));
    const auto rgb = support::image_mean_rgb(r);
    const std::array<double, 3> want{0.6, 1.5, 3.0};
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(rgb[k], want[k], 2e-3 * 3.0) << "channel " << k;
    EXPECT_EQ(r.stats.nonfinite, 0u);
}

TEST(Environment, AMapInAnotherColourSpaceKeepsItsColour) {
    // The same texel read as ACEScg: the render's XYZ is the config's XYZ of that ACEScg triple.
    const std::string map = support::write_environment_map("acescg", 8, 4, [](int, int) { return std::array<float, 3>{0.7f, 0.3f, 0.1f}; });
    const RenderResult r = render(support::device(), support::scene_from_json(scene_json(
                                                          fmt::format(R"({{"image": "{}", "colour_space": "ACEScg"}})", map),
                                                          "[0, 0, -1]")));
    const std::vector<float> xyz = ColorPipeline().colorspace_to_xyz({0.7f, 0.3f, 0.1f}, "ACEScg");
    const auto want = cie::xyz_to_linear_rec709({xyz[0], xyz[1], xyz[2]});
    const auto got = support::image_mean_rgb(r);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], 2e-3 * 0.7) << "channel " << k;
}

TEST(Environment, DirectionsFollowTheConventionAndTurnWithTheRotation) {
    // Black but for a white patch around u = 0.75, v = 0.5: the direction +x.
    const std::string map = support::write_environment_map("patch", 64, 32, [](int x, int y) {
        const bool patch = x >= 44 && x < 52 && y >= 12 && y < 20;
        return patch ? std::array<float, 3>{1, 1, 1} : std::array<float, 3>{0, 0, 0};
    });
    auto luminance = [&](const std::string& extra, const std::string& look) {
        const RenderResult r = render(support::device(), support::scene_from_json(scene_json(
                                                              fmt::format(R"({{"image": "{}"{}}})", map, extra), look)));
        return support::image_mean_luminance(r.xyz);
    };
    EXPECT_NEAR(luminance("", "[1, 0, 0]"), 1.0, 2e-3);
    EXPECT_LT(luminance("", "[0, 0, -1]"), 1e-6);
    EXPECT_LT(luminance("", "[-1, 0, 0]"), 1e-6);
    // Turned 90 degrees about +y (right-handed), the patch at +x comes to -z.
    EXPECT_NEAR(luminance(R"(, "rotation": 90)", "[0, 0, -1]"), 1.0, 2e-3);
    EXPECT_LT(luminance(R"(, "rotation": 90)", "[1, 0, 0]"), 1e-6);
}

TEST(Environment, AWhiteFurnaceUnderAConstantMapHidesDiffuserAndGlass) {
    const std::string map = support::write_environment_map("furnace", 8, 4, [](int, int) { return std::array<float, 3>{1, 1, 1}; });
    const std::string background = fmt::format(R"({{"image": "{}"}})", map);
    for (const char* material : {R"({"type": "lambert", "reflectance": 1.0})", R"({"type": "dielectric", "ior": 1.5})",
                                 R"({"type": "dielectric", "ior": {"catalogue": "N-SF11"}})"}) {
        const RenderResult r = render(support::device(), support::scene_from_json(scene_json(background, "[0, 0, -1]", "path", material)));
        const support::MeanAndError m = support::pixel_mean(r);
        // The white map's radiance is D65 of luminance 1: 1 in every bin of the mean over bins.
        const RenderResult sky = render(support::device(), support::scene_from_json(scene_json(background, "[0.3, 0.2, -1]")));
        const double want = support::pixel_mean(sky).mean;
        EXPECT_NEAR(m.mean, want, 4 * m.standard_error + 1e-3 * want) << material;
        EXPECT_EQ(r.stats.nonfinite, 0u) << material;
    }
}

TEST(Environment, APlaneUnderABrightPatchReceivesItsIrradiance) {
    // Next-event estimation to the map with MIS (path) against the irradiance of the map's
    // bilinear radiance integrated on the host: a white Lambert plane seen from straight above.
    constexpr int w = 64, h = 32;
    auto patch = [](int x, int y) { return x >= 40 && x < 56 && y >= 4 && y < 12; };
    const std::string map = support::write_environment_map("irradiance", w, h, [&](int x, int y) {
        return patch(x, y) ? std::array<float, 3>{1, 1, 1} : std::array<float, 3>{0, 0, 0};
    });
    // The irradiance: sum of L cos over a fine grid of (u, v), L bilinear in the texels as in
    // kernels/environment.cl (u wraps, v held).
    double e = 0;
    const int nu = 1024, nv = 512;
    for (int j = 0; j < nv; ++j) {
        const double v = (j + 0.5) / nv, theta = v * M_PI;
        if (std::cos(theta) <= 0) continue;
        for (int i = 0; i < nu; ++i) {
            const double u = (i + 0.5) / nu, px = u * w - 0.5, py = v * h - 0.5;
            const int x0 = static_cast<int>(std::floor(px)), y0 = static_cast<int>(std::floor(py));
            const double ax = px - x0, ay = py - y0;
            auto at = [&](int x, int y) { return patch((x % w + w) % w, std::clamp(y, 0, h - 1)) ? 1.0 : 0.0; };
            const double l = (1 - ax) * (1 - ay) * at(x0, y0) + ax * (1 - ay) * at(x0 + 1, y0) + (1 - ax) * ay * at(x0, y0 + 1) +
                             ax * ay * at(x0 + 1, y0 + 1);
            e += l * std::cos(theta) * std::sin(theta) * (2 * M_PI / nu) * (M_PI / nv);
        }
    }
    const std::string json = fmt::format(R"({{"camera": {{"position": [0, 1, 0], "look_at": [0, 0, 0], "up": [0, 0, -1], "fov": 8}},
        "film": {{"width": 16, "height": 12}}, "spectral": {{"range": [360, 830], "bins": 16}},
        "render": {{"integrator": "path", "spp": 256, "max_depth": 2, "seed": 5}},
        "background": {{"image": "{}"}}, "materials": {{"m": {{"type": "lambert", "reflectance": 1.0}}}},
        "shapes": [{{"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "m"}}]}})", map);
    const RenderResult r = render(support::device(), support::scene_from_json(json));
    const double y = support::image_mean_luminance(r.xyz);
    // Pixels are independent, so their spread gives the mean's standard error.
    double s2 = 0;
    const std::size_t pixels = r.xyz.size() / 3;
    for (std::size_t p = 0; p < pixels; ++p) s2 += (r.xyz[3 * p + 1] - y) * (r.xyz[3 * p + 1] - y);
    const double se = std::sqrt(s2 / (pixels - 1) / pixels);
    RecordProperty("irradiance", fmt::format("rendered {:.5f} +- {:.5f}, integrated {:.5f}", y, se, e / M_PI));
    EXPECT_NEAR(y, e / M_PI, 4 * se + 2e-3 * e / M_PI);
}

TEST(Environment, AOneTexelMapIsAConstantBackground) {
    // Documented (docs/scene-format.md): any size is taken as it is; one texel is the same light
    // from every direction, as the constant background of its colour.
    const std::string map = support::write_environment_map("one-texel", 1, 1, [](int, int) { return std::array<float, 3>{0.3f, 0.6f, 0.2f}; });
    const std::string glass = R"({"type": "dielectric", "ior": 1.5})";
    const RenderResult a = render(support::device(), support::scene_from_json(scene_json(fmt::format(R"({{"image": "{}"}})", map),
                                                                                         "[0, 0, -1]", "path", glass)));
    const RenderResult b = render(support::device(), support::scene_from_json(scene_json(R"({"rgb": [0.3, 0.6, 0.2]})", "[0, 0, -1]",
                                                                                         "path", glass)));
    const auto ra = support::image_mean_rgb(a), rb = support::image_mean_rgb(b);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(ra[k], rb[k], 2e-3 * 0.6) << "channel " << k;
}

TEST(Environment, BadMapsAreRefusedNamingThePath) {
    const std::string missing = support::temp_folder("environment-missing") + "/none.exr";
    try {
        support::scene_from_json(scene_json(fmt::format(R"({{"image": "{}"}})", missing), "[0, 0, -1]"));
        ADD_FAILURE() << "a missing map was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("/background/image"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("none.exr"), std::string::npos) << e.what();
    }
    const std::string nan = support::write_environment_map("nan", 4, 2, [](int x, int) { return std::array<float, 3>{x == 1 ? NAN : 1.f, 1, 1}; });
    try {
        support::scene_from_json(scene_json(fmt::format(R"({{"image": "{}"}})", nan), "[0, 0, -1]"));
        ADD_FAILURE() << "a map with a NaN was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("NaN"), std::string::npos) << e.what();
    }
    const std::string corrupt = support::temp_folder("environment-corrupt") + "/map.exr";
    std::ofstream(corrupt, std::ios::binary) << "v/1\x01 not an OpenEXR file at all";
    try {
        support::scene_from_json(scene_json(fmt::format(R"({{"image": "{}"}})", corrupt), "[0, 0, -1]"));
        ADD_FAILURE() << "a corrupt map was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("/background/image"), std::string::npos) << e.what();
    }
    const std::string good = support::write_environment_map("space", 4, 2, [](int, int) { return std::array<float, 3>{1, 1, 1}; });
    try {
        support::scene_from_json(scene_json(fmt::format(R"({{"image": "{}", "colour_space": "No Such Space"}})", good), "[0, 0, -1]"));
        ADD_FAILURE() << "an unknown colour space was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("/background/colour_space"), std::string::npos) << e.what();
    }
}
