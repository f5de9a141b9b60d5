// Colour, end to end through the kernel: spectra rendered as emitted or reflected radiance, then
// CIE XYZ from the bin-integrated CMFs, then OpenColorIO through the shipped config.
#include <gtest/gtest.h>

#include <fstream>

#include <fmt/format.h>

#include "color/color_pipeline.h"
#include "render/renderer.h"
#include "spectral/cie.h"
#include "test_support.h"
#include "util/errors.h"

using namespace spectrace;

namespace {

// The camera sees only the background, whose radiance is `spectrum`, over the full CIE range.
std::array<double, 3> background_xyz(const std::string& spectrum, int bins) {
    const Scene scene = support::scene_from_json(fmt::format(R"({{
      "camera": {{"position": [0, 0, 0], "look_at": [0, 0, -1]}},
      "film": {{"width": 4, "height": 4}},
      "spectral": {{"range": [360, 830], "bins": {}, "sampling": "centres"}},
      "render": {{"spp": 2}},
      "background": {},
      "materials": {{}}, "shapes": []}})", bins, spectrum));
    const RenderResult r = render(support::device(), scene);
    EXPECT_EQ(r.stats.nonfinite, 0u);
    return {r.xyz[0], r.xyz[1], r.xyz[2]};
}

}  // namespace

TEST(Color, ConstantSpectrumIsTheEqualEnergyWhitePoint) {
    for (int bins : {16, 47, 470}) {
        const auto xyz = background_xyz("1.0", bins);
        const auto xy = cie::chromaticity(xyz);
        EXPECT_NEAR(xy[0], 0.33331, 1e-4) << bins;
        EXPECT_NEAR(xy[1], 0.33329, 1e-4) << bins;
        // Y = 1 for an equal-energy radiance of 1 (the renderer's normalisation), within the
        // trapezoid ends.
        EXPECT_NEAR(xyz[1], 1.0, 1e-4) << bins;
    }
}

TEST(Color, D65IsTheD65WhitePoint) {
    // 1 nm bins: bin centres against the 1 nm CMF integrals.
    const auto xy = cie::chromaticity(background_xyz(R"({"illuminant": "D65"})", 470));
    EXPECT_NEAR(xy[0], 0.31271, 1e-4);
    EXPECT_NEAR(xy[1], 0.32902, 1e-4);
}

TEST(Color, WhiteLambertUnderD65IsNeutralInRec709ThroughTheShippedConfig) {
    const Scene scene = support::scene_from_json(R"({
      "camera": {"position": [0, 1, 2], "look_at": [0, 0, 0]},
      "film": {"width": 6, "height": 4},
      "spectral": {"range": [360, 830], "bins": 470, "sampling": "centres"},
      "render": {"spp": 2},
      "materials": {"white": {"type": "lambert", "reflectance": 1.0}},
      "shapes": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "white"}],
      "lights": [{"type": "point", "position": [0, 3, 0], "spectrum": {"illuminant": "D65"}, "scale": 5}]})");
    const RenderResult r = render(support::device(), scene);
    const ColorPipeline color(SPECTRACE_SOURCE_DIR "/host/color/spectrace.ocio");
    const auto rgb = color.xyz_to_colorspace(r.xyz, "Linear Rec.709 (sRGB)");
    for (std::size_t p = 0; p < rgb.size() / 3; ++p) {
        const double g = rgb[p * 3 + 1];
        ASSERT_GT(g, 0.01);
        EXPECT_NEAR(rgb[p * 3 + 0] / g, 1.0, 1e-3) << p;
        EXPECT_NEAR(rgb[p * 3 + 2] / g, 1.0, 1e-3) << p;
    }
}

TEST(Color, EmbeddedConfigIsTheShippedFile) {
    std::ifstream in(SPECTRACE_SOURCE_DIR "/host/color/spectrace.ocio");
    const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(file, ColorPipeline::embedded_config_text());
}

TEST(Color, DefaultViewCompressesSpectralColoursInsteadOfClipping) {
    const ColorPipeline color;  // $OCIO is unset in the tests: the embedded config
    // Monochromatic 460 nm and 520 nm light (XYZ of the CMFs there): outside every RGB gamut.
    std::vector<float> xyz;
    for (double nm : {460.0, 520.0, 600.0}) {
        const auto c = cie::cmf_at(nm);
        const double s = 0.3 / c[1];
        for (int k = 0; k < 3; ++k) xyz.push_back(static_cast<float>(c[k] * s * 0.3));
    }
    // In linear ACEScg the spectral colours have negative components...
    const auto cg = color.xyz_to_colorspace(xyz, "ACEScg");
    bool negative = false;
    for (float v : cg) negative |= v < 0;
    EXPECT_TRUE(negative);
    // ...the default view (with the ACES 1.3 gamut compression look) maps them into the display's
    // range with every channel distinct from the hard-clipped result of the view without the look.
    const auto with = color.xyz_to_display(xyz, {});
    const auto without = color.xyz_to_display(xyz, {"", "", "none"});
    double diff = 0;
    for (std::size_t i = 0; i < with.size(); ++i) {
        EXPECT_GE(with[i], 0.f);
        EXPECT_LE(with[i], 1.f);
        diff = std::max(diff, std::abs(double(with[i]) - without[i]));
    }
    EXPECT_GT(diff, 0.01);
    // Gamut compression keeps hue: the 460 nm colour stays blue-dominant, 520 nm green-dominant.
    EXPECT_GT(with[2], with[1]);
    EXPECT_GT(with[4], with[3]);
    EXPECT_GT(with[4], with[5]);
}

TEST(Color, UnknownNamesAreInputErrorsThatListWhatExists) {
    const ColorPipeline color;
    try {
        color.resolve({"Nope", "", ""});
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("sRGB - Display"), std::string::npos) << e.what();
    }
    EXPECT_THROW(color.resolve({"", "Nope", ""}), InputError);
    EXPECT_THROW(color.resolve({"", "", "Nope"}), InputError);
    EXPECT_THROW(color.xyz_to_colorspace({0, 0, 0}, "Nope"), InputError);
    for (const char* display : {"sRGB - Display", "Rec.1886 Rec.709 - Display", "Display P3 - Display"})
        for (const char* view : {"ACES 1.0 - SDR Video", "Un-tone-mapped"}) EXPECT_NO_THROW(color.resolve({display, view, ""}));
}

TEST(Color, UnTonemappedSrgbOfMidGreyIsTheSrgbCurve) {
    const ColorPipeline color;
    // Y = 0.18 grey at D65: linear Rec.709 (0.18, 0.18, 0.18) -> sRGB 0.4614 (IEC 61966-2-1).
    const auto xyz = cie::linear_rec709_to_xyz({0.18, 0.18, 0.18});
    const auto out = color.xyz_to_display({float(xyz[0]), float(xyz[1]), float(xyz[2])},
                                          {"sRGB - Display", "Un-tone-mapped", ""});
    for (float v : out) EXPECT_NEAR(v, 0.46135, 2e-3);
}

TEST(Color, LineSpectraAreExactThroughTheirOwnLanes) {
    // A line of integrated radiance 1 at 550 nm: Y = y-bar(550) / integral of y-bar, exactly,
    // whatever the bins (the line never falls on a jittered wavelength).
    for (int bins : {4, 16}) {
        const auto xyz = background_xyz(R"({"lines": [[550, 1.0], [610, 0.5]]})", bins);
        const auto a = cie::cmf_at(550), b = cie::cmf_at(610);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(xyz[k], (a[k] + 0.5 * b[k]) / cie::y_integral_full(), 1e-6) << bins;
    }
}
