// Colour, end to end through the kernel: spectra rendered as emitted or reflected radiance, then
// CIE XYZ from the bin-integrated CMFs, then OpenColorIO through the shipped config.
#include <gtest/gtest.h>

#include <cmath>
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

TEST(Color, SixteenBinsGiveTheExactColourOfD65) {
    // The colour image weights each lane by the CMFs at its own wavelength, so 16 bins of 29 nm
    // estimate the integral of D65 times the CMFs without bias. Exact: that integral on a 0.01 nm
    // grid (both tables are piecewise linear). Bin means times bin-integrated CMFs (the
    // spectral channels' reading) miss it by about 3.6e-4 in xy.
    std::array<double, 3> exact{0, 0, 0}, box{0, 0, 0};
    for (double nm = 360.005; nm < 830; nm += 0.01) {
        const auto c = cie::cmf_at(nm);
        for (int k = 0; k < 3; ++k) exact[k] += cie::d65_at(nm) * c[k];
    }
    const double w = 470.0 / 16;
    for (int b = 0; b < 16; ++b) {
        double mean = 0;
        for (double nm = 360 + b * w + 0.005; nm < 360 + (b + 1) * w; nm += 0.01) mean += cie::d65_at(nm) * 0.01 / w;
        const auto c = cie::cmf_integral(360 + b * w, 360 + (b + 1) * w);
        for (int k = 0; k < 3; ++k) box[k] += mean * c[k];
    }
    const auto exact_xy = cie::chromaticity(exact), box_xy = cie::chromaticity(box);
    // Eight independent renders (seeds) of 1024 jittered samples: their spread gives the tolerance.
    std::vector<std::array<double, 2>> xy;
    for (int seed = 1; seed <= 8; ++seed) {
        const Scene scene = support::scene_from_json(fmt::format(R"({{
          "camera": {{"position": [0, 0, 0], "look_at": [0, 0, -1]}},
          "film": {{"width": 2, "height": 2}},
          "spectral": {{"range": [360, 830], "bins": 16}},
          "render": {{"spp": 1024, "seed": {}}},
          "background": {{"illuminant": "D65"}},
          "materials": {{}}, "shapes": []}})", seed));
        const RenderResult r = render(support::device(), scene);
        xy.push_back(cie::chromaticity({r.xyz[0], r.xyz[1], r.xyz[2]}));
    }
    for (int k = 0; k < 2; ++k) {
        double mean = 0, var = 0;
        for (const auto& v : xy) mean += v[k] / 8;
        for (const auto& v : xy) var += (v[k] - mean) * (v[k] - mean) / 7;
        const double tolerance = 4 * std::sqrt(var / 8) + 1e-6;  // 4 standard errors (+ float rounding)
        EXPECT_NEAR(mean, exact_xy[k], tolerance) << k;
        EXPECT_GT(std::abs(box_xy[k] - exact_xy[k]), 5 * tolerance) << k << ": the test could not see the bias";
    }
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

namespace {

// Monochromatic light at nm with luminance Y (the XYZ of the CMFs there, scaled): outside every
// RGB gamut.
std::vector<float> line_xyz(double nm, double luminance) {
    const auto c = cie::cmf_at(nm);
    return {float(c[0] / c[1] * luminance), float(luminance), float(c[2] / c[1] * luminance)};
}

}  // namespace

TEST(Color, AcesDisplayGamutViewMapsSpectralLinesIntoEachDisplaysGamutWithoutClipping) {
    const ColorPipeline color;  // $OCIO is unset in the tests: the embedded config
    const char* view = "ACES 1.0 - SDR Video (display gamut)";
    for (const char* display : {"sRGB - Display", "Rec.1886 Rec.709 - Display", "Display P3 - Display"}) {
        // A brightness ramp from 1 % to 100 % of a diffuse white's luminance: no channel reaches 0
        // or the maximum, and the hue stays (blue, green and red dominant).
        for (double nm : {470.0, 520.0, 620.0})
            for (double y = 0.01; y <= 1.0001; y *= 1.2) {
                const auto v = color.xyz_to_display_unclipped(line_xyz(nm, y), {display, view, ""});
                for (float c : v) {
                    EXPECT_GT(c, 0.f) << display << " " << nm << " nm, Y " << y;
                    EXPECT_LT(c, 1.f) << display << " " << nm << " nm, Y " << y;
                }
                const int dominant = nm < 500 ? 2 : nm < 600 ? 1 : 0;
                for (int k = 0; k < 3; ++k)
                    if (k != dominant) EXPECT_GT(v[dominant], v[k]) << display << " " << nm << " nm, Y " << y;
            }
    }
}

TEST(Color, AcesGamutCompressionLookStillClipsSpectralColoursOnSrgb) {
    // What the README says of the ACES view: its compression maps into ACEScg, not into sRGB, so a
    // 520 nm line keeps a channel below 0 there (clipped flat in the image).
    const ColorPipeline color;
    const auto v = color.xyz_to_display_unclipped(line_xyz(520, 0.3), {"sRGB - Display", "ACES 1.0 - SDR Video", ""});
    EXPECT_LT(std::min({v[0], v[1], v[2]}), 0.f);
    const DisplayChoice mapped_view{"sRGB - Display", "ACES 1.0 - SDR Video (display gamut)", ""};
    const auto mapped = color.xyz_to_display_unclipped(line_xyz(520, 0.3), mapped_view);
    EXPECT_GT(std::min({mapped[0], mapped[1], mapped[2]}), 0.f);
    // Neutral colours are left alone: the compression moves only what is away from the grey axis.
    const auto grey = cie::linear_rec709_to_xyz({0.18, 0.18, 0.18});
    const std::vector<float> g{float(grey[0]), float(grey[1]), float(grey[2])};
    const auto a = color.xyz_to_display_unclipped(g, mapped_view);
    const auto b = color.xyz_to_display_unclipped(g, {"sRGB - Display", "ACES 1.0 - SDR Video (no gamut compression)", ""});
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[k], b[k], 1e-4);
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
        for (const char* view : {"Hue-keeping SDR (display gamut)", "ACES 1.0 - SDR Video (display gamut)", "ACES 1.0 - SDR Video",
                                 "Un-tone-mapped"})
            EXPECT_NO_THROW(color.resolve({display, view, ""}));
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
