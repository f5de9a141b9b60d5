// Image textures (scene/texture.h, kernels/texture.cl): a texel's colour comes back through the
// render, texture coordinates follow the documented convention on every kind of shape, 8-bit
// files are decoded as sRGB, and bad textures are refused naming the JSON path.
//
// Every scene here is one convex surface under a uniform white sky (D65 of luminance 1) traced
// by `path`: each bounce escapes, so a Lambert surface's radiance is its reflectance times the
// sky's, without noise but for the wavelengths' jitter, and its linear Rec.709 colour is the
// texel's.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <functional>

#include "color/color_pipeline.h"
#include "scene/scene_loader.h"
#include "test_support.h"
#include "util/errors.h"

using namespace spectrace;

namespace {

// Texels of four colours, one to a quadrant: red at the top left, green top right, blue bottom
// left, grey bottom right (a quadrant of 2 x 2 texels, so that bilinear lookups near a quadrant's
// centre see its colour alone).
constexpr std::array<std::array<float, 3>, 4> kQuadrants{{{0.8f, 0.1f, 0.1f}, {0.1f, 0.8f, 0.1f}, {0.1f, 0.1f, 0.8f}, {0.5f, 0.5f, 0.5f}}};

std::string quadrant_texture() {
    return support::write_image("texture-quadrants", "quadrants.exr", 4, 4, [](int x, int y) { return kQuadrants[(y / 2) * 2 + x / 2]; });
}

// A camera at `eye` looking at `at` with a view so narrow that it sees one point of the surface.
std::string scene_json(const std::string& eye, const std::string& at, const std::string& material, const std::string& shape,
                       int spp = 16) {
    return fmt::format(R"({{"camera": {{"position": {}, "look_at": {}, "up": [0, 1, 0.001], "fov": 0.05}},
        "film": {{"width": 4, "height": 4}}, "spectral": {{"range": [360, 830], "bins": 16}},
        "render": {{"integrator": "path", "spp": {}, "max_depth": 4, "seed": 5}},
        "background": {{"rgb": [1, 1, 1]}},
        "materials": {{"m": {}}}, "shapes": [{}]}})",
                       eye, at, spp, material, shape);
}

std::array<double, 3> render_rgb(const std::string& json) {
    const RenderResult r = render(support::device(), support::scene_from_json(json));
    EXPECT_EQ(r.stats.nonfinite, 0u);
    return support::image_mean_rgb(r);
}

std::string textured_lambert(const std::string& file, const std::string& extra = "") {
    return fmt::format(R"({{"type": "lambert", "reflectance": {{"texture": "{}"{}}}}})", file, extra);
}

// The colour seen comes back within the table's error (2e-3), the jitter of 16 bins and the
// little of the neighbouring quadrant a narrow view still blends in.
void expect_colour(const std::array<double, 3>& got, const std::array<float, 3>& want, const std::string& what) {
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], 6e-3) << what << ", channel " << k;
}

}  // namespace

TEST(Textures, ATexelsColourComesBackLikeTheSameReflectanceGivenAsRgb) {
    const std::string file = support::write_image("texture-flat", "flat.exr", 2, 2, [](int, int) { return std::array<float, 3>{0.7f, 0.35f, 0.1f}; });
    const std::string rect = R"({"type": "rectangle", "corner": [-1, 1, 0], "edge_u": [2, 0, 0], "edge_v": [0, -2, 0], "material": "m"})";
    const auto textured = render_rgb(scene_json("[0, 0, 3]", "[0.3, 0.2, 0]", textured_lambert(file), rect));
    const auto plain = render_rgb(scene_json("[0, 0, 3]", "[0.3, 0.2, 0]", R"({"type": "lambert", "reflectance": {"rgb": [0.7, 0.35, 0.1]}})", rect));
    expect_colour(textured, {0.7f, 0.35f, 0.1f}, "textured");
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(textured[k], plain[k], 2.5e-3) << "channel " << k;
}

// Each kind of shape: the points of its surface where the documented coordinates fall on a
// quadrant's centre, (1/4, 1/4) red and (3/4, 3/4) grey.
TEST(Textures, CoordinatesFollowTheConventionOnEveryShape) {
    const std::string file = quadrant_texture();
    const std::string lambert = textured_lambert(file), half = textured_lambert(file, R"(, "scale": [0.5, 0.5])");
    struct Case {
        std::string what, shape, material, eye_red, at_red, eye_grey, at_grey;
    };
    const double s = std::sqrt(0.5);
    const std::vector<Case> cases = {
        // (u, v) along the edges from the corner: the top left of a wall facing +z.
        {"rectangle", R"({"type": "rectangle", "corner": [-1, 1, 0], "edge_u": [2, 0, 0], "edge_v": [0, -2, 0], "material": "m"})",
         lambert, "[-0.5, 0.5, 3]", "[-0.5, 0.5, 0]", "[0.5, -0.5, 3]", "[0.5, -0.5, 0]"},
        // u = 1/2 + atan2(x, z) / 2 pi, v = acos(y) / pi: (1/4, 1/4) towards (-1, 1, 0) / sqrt 2.
        {"sphere", R"({"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"})", lambert,
         fmt::format("[{}, {}, 0]", -3 * s, 3 * s), fmt::format("[{}, {}, 0]", -s, s), fmt::format("[{}, {}, 0]", 3 * s, -3 * s),
         fmt::format("[{}, {}, 0]", s, -s)},
        // a floor: u = x, v = z, halved by the scale
        {"plane", R"({"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "m"})", half, "[0.5, 3, 0.5]",
         "[0.5, 0, 0.5]", "[1.5, 3, 1.5]", "[1.5, 0, 1.5]"},
        // a box's face towards +z: u = x, v = -y
        {"box", R"({"type": "box", "size": [2, 2, 2], "material": "m"})", lambert, "[0.25, -0.25, 4]",
         "[0.25, -0.25, 1]", "[0.75, -0.75, 4]", "[0.75, -0.75, 1]"},
    };
    for (const Case& c : cases) {
        expect_colour(render_rgb(scene_json(c.eye_red, c.at_red, c.material, c.shape)), kQuadrants[0], c.what + " at (1/4, 1/4)");
        expect_colour(render_rgb(scene_json(c.eye_grey, c.at_grey, c.material, c.shape)), kQuadrants[3], c.what + " at (3/4, 3/4)");
    }
}

// An OBJ quad whose vt put the image upright (v grows up in OBJ): its top left is red.
TEST(Textures, AMeshTakesItsObjTextureCoordinates) {
    const std::string obj = support::temp_folder("texture-mesh") + "/quad.obj";
    std::ofstream(obj) << "v -1 1 0\nv 1 1 0\nv 1 -1 0\nv -1 -1 0\nvt 0 1\nvt 1 1\nvt 1 0\nvt 0 0\nf 1/1 4/4 3/3 2/2\n";
    const std::string mesh = fmt::format(R"({{"type": "mesh", "file": "{}", "material": "m"}})", obj);
    const std::string lambert = textured_lambert(quadrant_texture());
    expect_colour(render_rgb(scene_json("[-0.5, 0.5, 3]", "[-0.5, 0.5, 0]", lambert, mesh)), kQuadrants[0], "mesh at (1/4, 1/4)");
    expect_colour(render_rgb(scene_json("[0.5, -0.5, 3]", "[0.5, -0.5, 0]", lambert, mesh)), kQuadrants[3], "mesh at (3/4, 3/4)");
    // Without vt a texture has nothing to go by: refused at the shape.
    const std::string bare = support::temp_folder("texture-mesh") + "/bare.obj";
    std::ofstream(bare) << "v -1 1 0\nv 1 1 0\nv 1 -1 0\nf 1 3 2\n";
    try {
        support::scene_from_json(scene_json("[0, 0, 3]", "[0, 0, 0]", lambert, fmt::format(R"({{"type": "mesh", "file": "{}", "material": "m"}})", bare)));
        ADD_FAILURE() << "a textured mesh without texture coordinates was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("/shapes/0"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("vt"), std::string::npos) << e.what();
    }
}

// An 8-bit PNG is sRGB-encoded unless told otherwise: its codes are decoded by the sRGB curve.
TEST(Textures, EightBitFilesAreDecodedAsSrgb) {
    const std::string png = support::write_image("texture-png", "grey.png", 2, 2, [](int, int) { return std::array<float, 3>{0.5f, 0.5f, 0.5f}; });
    const std::string rect = R"({"type": "rectangle", "corner": [-1, 1, 0], "edge_u": [2, 0, 0], "edge_v": [0, -2, 0], "material": "m"})";
    const double code = 128.0 / 255.0, decoded = std::pow((code + 0.055) / 1.055, 2.4);
    const auto srgb = render_rgb(scene_json("[0, 0, 3]", "[0, 0, 0]", textured_lambert(png), rect));
    expect_colour(srgb, {float(decoded), float(decoded), float(decoded)}, "sRGB - Texture");
    const auto linear = render_rgb(scene_json("[0, 0, 3]", "[0, 0, 0]", textured_lambert(png, R"x(, "colour_space": "Linear Rec.709 (sRGB)")x"), rect));
    expect_colour(linear, {float(code), float(code), float(code)}, "declared linear");
}

// Whitted's Phong Kd, a glossy base and a mirror take textures too.
TEST(Textures, EveryReflectanceTakesATexture) {
    const std::string file = support::write_image("texture-any", "flat.exr", 2, 2, [](int, int) { return std::array<float, 3>{0.2f, 0.6f, 0.3f}; });
    const std::string sphere = R"({"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"})";
    const std::string mirror = fmt::format(R"({{"type": "mirror", "reflectance": {{"texture": "{}"}}}})", file);
    // A mirror ball under the white sky shows the sky times its reflectance.
    expect_colour(render_rgb(scene_json("[0, 0, 3]", "[0, 0.1, 1]", mirror, sphere)), {0.2f, 0.6f, 0.3f}, "mirror");
    const std::string glossy = fmt::format(R"({{"type": "glossy", "diffuse": {{"texture": "{}"}}, "specular": 0.2, "exponent": 20}})", file);
    const auto g = render_rgb(scene_json("[0, 0, 3]", "[0, 0.1, 1]", glossy, sphere, 256));
    // Base plus lobe under a uniform sky: reflectance + 0.2 (the lobe loses a little below the horizon).
    const std::array<double, 3> base{0.2, 0.6, 0.3};
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(g[k], base[k] + 0.2, 0.02) << "glossy, channel " << k;
}

TEST(Textures, BadTexturesAreRefusedNamingThePath) {
    const std::string rect = R"({"type": "rectangle", "corner": [-1, 1, 0], "edge_u": [2, 0, 0], "edge_v": [0, -2, 0], "material": "m"})";
    auto refused = [&](const std::string& material, const std::string& where, const std::string& what) {
        try {
            support::scene_from_json(scene_json("[0, 0, 3]", "[0, 0, 0]", material, rect));
            ADD_FAILURE() << "accepted: " << material;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
        }
    };
    const std::string missing = support::temp_folder("texture-bad") + "/none.png";
    refused(textured_lambert(missing), "/materials/m/reflectance/texture", "none.png");
    const std::string corrupt = support::temp_folder("texture-bad") + "/corrupt.png";
    std::ofstream(corrupt, std::ios::binary) << "\x89PNG but nothing after";
    refused(textured_lambert(corrupt), "/materials/m/reflectance/texture", "OpenImageIO");
    const std::string nan = support::write_image("texture-bad", "nan.exr", 2, 2, [](int x, int) { return std::array<float, 3>{x ? NAN : 0.5f, 0.5f, 0.5f}; });
    refused(textured_lambert(nan), "/materials/m/reflectance/texture", "NaN");
    const std::string good = support::write_image("texture-bad", "good.exr", 2, 2, [](int, int) { return std::array<float, 3>{0.9f, 0.9f, 0.9f}; });
    refused(textured_lambert(good, R"(, "scale": [1])"), "/materials/m/reflectance/scale", "[u, v]");
    refused(textured_lambert(good, R"(, "scale": [0, 1])"), "/materials/m/reflectance/scale/0", "");
    refused(textured_lambert(good, R"(, "colour_space": "No Such Space")"), "/materials/m/reflectance/colour_space", "colour space");
    refused(textured_lambert(good, R"(, "filter": "none")"), "/materials/m/reflectance", "filter");
    // A bright texture with a lobe on top reflects more than arrives: energy conservation.
    refused(fmt::format(R"({{"type": "glossy", "diffuse": {{"texture": "{}"}}, "specular": 0.5}})", good), "/materials/m/specular", "energy");
}

// A 1x1 texture is the constant reflectance of its colour.
TEST(Textures, AOneTexelTextureIsAConstant) {
    const std::string one = support::write_image("texture-one", "one.exr", 1, 1, [](int, int) { return std::array<float, 3>{0.3f, 0.3f, 0.6f}; });
    const std::string sphere = R"({"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"})";
    expect_colour(render_rgb(scene_json("[0, 0, 3]", "[0.2, 0.3, 0.9]", textured_lambert(one), sphere)), {0.3f, 0.3f, 0.6f}, "1x1");
}

// A `colour_space` names a space of the render's config (--ocio-config, $OCIO); a file without one
// is decoded by spectrace's own defaults whatever that config holds.
TEST(Textures, ColourSpacesAreTheRendersConfigsAndDefaultsSpectracesOwn) {
    // A user's config: spectrace's own with its sRGB texture space under another name.
    std::string text = ColorPipeline::embedded_config_text();
    const std::string ours = "name: sRGB - Texture";
    ASSERT_NE(text.find(ours), std::string::npos);
    text.replace(text.find(ours), ours.size(), "name: Their sRGB");
    const std::string config = support::temp_folder("texture-their-config") + "/theirs.ocio";
    std::ofstream(config) << text;
    const std::string png = support::write_image("texture-config", "grey.png", 2, 2, [](int, int) { return std::array<float, 3>{0.5f, 0.5f, 0.5f}; });
    const std::string rect = R"({"type": "rectangle", "corner": [-1, 1, 0], "edge_u": [2, 0, 0], "edge_v": [0, -2, 0], "material": "m"})";
    LoadOptions options;
    options.ocio_config = config;
    auto load = [&](const std::string& extra) {
        return parse_scene(scene_json("[0, 0, 3]", "[0, 0, 0]", textured_lambert(png, extra), rect), "<test>", options);
    };
    const double decoded = std::pow((128.0 / 255.0 + 0.055) / 1.055, 2.4);
    for (const std::string extra : {std::string(), std::string(R"(, "colour_space": "Their sRGB")")}) {
        const RenderResult r = render(support::device(), load(extra));
        expect_colour(support::image_mean_rgb(r), {float(decoded), float(decoded), float(decoded)}, "colour space '" + extra + "'");
    }
    try {
        load(R"(, "colour_space": "sRGB - Texture")");
        ADD_FAILURE() << "a space the render's config lacks was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("/materials/m/reflectance/colour_space"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("theirs.ocio"), std::string::npos) << e.what();
    }
}

// A uniform texture renders as the reflectance of its colour wherever a texture is read: Phong's
// Kd under whitted, and a window's straight-through transmittance crossed by shadow rays (a point
// light behind a mixed transmitter lights the floor through it).
TEST(Textures, AUniformTextureMatchesItsColourInPhongAndThroughAWindow) {
    const std::string file = support::write_image("texture-uniform", "flat.exr", 2, 2, [](int, int) { return std::array<float, 3>{0.6f, 0.3f, 0.15f}; });
    const std::string tex = fmt::format(R"({{"texture": "{}"}})", file), rgb = R"({"rgb": [0.6, 0.3, 0.15]})";
    auto phong = [&](const std::string& kd) {
        return fmt::format(R"({{"camera": {{"position": [0, 0, 3], "look_at": [0, 0, 0], "fov": 30}},
            "film": {{"width": 16, "height": 16}}, "render": {{"integrator": "whitted", "spp": 4}},
            "materials": {{"m": {{"type": "phong", "kd": {}, "ks": 0.2, "exponent": 20}}}},
            "shapes": [{{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"}}],
            "lights": [{{"type": "point", "position": [2, 2, 3], "spectrum": {{"illuminant": "D65"}}, "scale": 10}}]}})",
                           kd);
    };
    auto window = [&](const std::string& straight) {
        return fmt::format(R"({{"camera": {{"position": [0, 0.5, 3], "look_at": [0, 0, 0], "fov": 30}},
            "film": {{"width": 16, "height": 16}}, "render": {{"integrator": "path", "spp": 8, "max_depth": 2}},
            "materials": {{"floor": {{"type": "lambert", "reflectance": 0.8}},
                           "window": {{"type": "mixed_transmission", "reflectance": 0, "diffuse_transmittance": 0,
                                       "specular_transmittance": {}}}}},
            "shapes": [{{"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "floor"}},
                       {{"type": "rectangle", "corner": [-5, 1, -5], "edge_u": [10, 0, 0], "edge_v": [0, 0, 10], "material": "window"}}],
            "lights": [{{"type": "point", "position": [0, 2, 0], "spectrum": {{"illuminant": "D65"}}, "scale": 10}}]}})",
                           straight);
    };
    const std::vector<std::pair<std::string, std::function<std::string(const std::string&)>>> scenes{{"phong", phong},
                                                                                                     {"window", window}};
    for (const auto& [what, scene] : scenes) {
        const auto textured = render_rgb(scene(tex)), plain = render_rgb(scene(rgb));
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(textured[k], plain[k], 3e-3 * std::max(1.0, plain[k])) << what << ", channel " << k;
        EXPECT_GT(plain[0], 0.0) << what;
    }
}

// A grey image with alpha (a common PNG) is its grey; the alpha is not used.
TEST(Textures, AGreyImageWithAlphaIsItsGrey) {
    const std::string path = support::temp_folder("texture-grey-alpha") + "/ga.png";
    const std::vector<float> texels{0.5f, 0.2f, 0.5f, 0.2f, 0.5f, 0.2f, 0.5f, 0.2f};
    auto out = OIIO::ImageOutput::create(path);
    OIIO::ImageSpec spec(2, 2, 2, OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:UnassociatedAlpha", 1);  // the grey as given, not times alpha
    ASSERT_TRUE(out && out->open(path, spec) &&
                out->write_image(OIIO::TypeDesc::FLOAT, texels.data()) && out->close());
    const std::string rect = R"({"type": "rectangle", "corner": [-1, 1, 0], "edge_u": [2, 0, 0], "edge_v": [0, -2, 0], "material": "m"})";
    const float decoded = static_cast<float>(std::pow((128.0 / 255.0 + 0.055) / 1.055, 2.4));
    expect_colour(render_rgb(scene_json("[0, 0, 3]", "[0, 0, 0]", textured_lambert(path), rect)), {decoded, decoded, decoded}, "grey and alpha");
}
