// The default view keeps hue: spectral lines and other colours leave it with the Oklab hue they
// had in the scene, inside the display's gamut, and greys follow the ACES 1.0 SDR curve.
#include <algorithm>
#include <filesystem>
#include <random>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "app/colors.h"
#include "color/color_pipeline.h"
#include "color/oklab.h"
#include "spectral/cie.h"
#include "test_support.h"

using namespace spectrace;

namespace {

const char* const kDisplays[] = {"sRGB - Display", "Rec.1886 Rec.709 - Display", "Display P3 - Display"};

// Monochromatic light at nm with luminance Y.
oklab::Vec3 line_xyz(double nm, double luminance) {
    const auto c = cie::cmf_at(nm);
    return {c[0] / c[1] * luminance, luminance, c[2] / c[1] * luminance};
}

struct Shown {
    oklab::Vec3 encoded;  // before any clip
    oklab::Vec3 lab;      // what the display shows, in Oklab
};

Shown shown(const ColorPipeline& color, const oklab::Vec3& xyz, const DisplayChoice& choice) {
    const auto v = color.xyz_to_display_unclipped({float(xyz[0]), float(xyz[1]), float(xyz[2])}, choice);
    std::vector<float> clipped = v;
    for (float& c : clipped) c = std::clamp(c, 0.f, 1.f);
    const auto back = color.display_encoding_to_xyz(clipped, choice).value();
    return {{v[0], v[1], v[2]}, oklab::from_xyz({back[0], back[1], back[2]})};
}

// The largest hue error of lines between two wavelengths at luminances from 1 % to 60 % of a
// diffuse white, where the display shows the line with some chroma (below it, hue has no meaning).
double worst_line_hue_error(const ColorPipeline& color, const DisplayChoice& choice, double from_nm, double to_nm) {
    double worst = 0;
    for (double nm = from_nm; nm <= to_nm + 1e-9; nm += 5)
        for (double y : {0.01, 0.05, 0.2, 0.6}) {
            const oklab::Vec3 xyz = line_xyz(nm, y);
            const Shown s = shown(color, xyz, choice);
            if (oklab::chroma(s.lab) < 0.02) continue;
            worst = std::max(worst, oklab::hue_difference(oklab::hue_degrees(s.lab), oklab::hue_degrees(oklab::from_xyz(xyz))));
        }
    return worst;
}

}  // namespace

TEST(HueKeepingView, IsEveryDisplaysDefault) {
    const ColorPipeline color;
    for (const char* display : kDisplays) EXPECT_EQ(color.resolve({display, "", ""}).view, "Hue-keeping SDR (display gamut)");
}

TEST(HueKeepingView, KeepsTheHueOfSpectralLinesInsideTheGamut) {
    const ColorPipeline color;
    for (const char* display : kDisplays) {
        for (double nm = 420; nm <= 680; nm += 5)
            for (double y : {0.01, 0.05, 0.2, 0.6}) {
                const Shown s = shown(color, line_xyz(nm, y), {display, "", ""});
                for (double c : s.encoded) {  // inside the display without a clip
                    EXPECT_GE(c, -1e-4) << display << " " << nm << " nm, Y " << y;
                    EXPECT_LE(c, 1 + 1e-4) << display << " " << nm << " nm, Y " << y;
                }
            }
        // What the issue measured on the ACES view: 60, 24 and 12 degrees near 470, 520 and 620 nm.
        const DisplayChoice aces{display, "ACES 1.0 - SDR Video (display gamut)", ""};
        for (auto [from, to] : {std::pair{460.0, 480.0}, {510.0, 530.0}, {610.0, 630.0}}) {
            const double kept = worst_line_hue_error(color, {display, "", ""}, from, to);
            const double before = worst_line_hue_error(color, aces, from, to);
            fmt::print("{} {:.0f}-{:.0f} nm: hue off by at most {:.2f} degrees (ACES display-gamut view: {:.1f})\n", display, from,
                       to, kept, before);
            EXPECT_LT(kept, 3.0) << display << " " << from << "-" << to << " nm";
            EXPECT_GT(before, 5.0) << "the ACES view was expected to shift hue here";
        }
        EXPECT_LT(worst_line_hue_error(color, {display, "", ""}, 420, 680), 3.0) << display;
    }
}

TEST(HueKeepingView, KeepsTheHueOfEveryRealColour) {
    // Random real colours (a diffuse white mixed with one to three spectral lines, from 0.5 % to
    // 3 times a diffuse white's luminance), in and out of the display's gamut, keep their hue
    // wherever the display shows them with chroma; none leaves the display's range.
    const ColorPipeline color;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0, 1), nm(400, 700);
    for (const char* display : kDisplays)
        for (int i = 0; i < 300; ++i) {
            oklab::Vec3 xyz = cie::linear_rec709_to_xyz({u(rng), u(rng), u(rng)});
            for (int lines = 1 + int(3 * u(rng)); lines > 0; --lines) {
                const oklab::Vec3 line = line_xyz(nm(rng), 4 * u(rng));
                for (int k = 0; k < 3; ++k) xyz[k] += line[k];
            }
            const double scale = 0.005 * std::pow(600.0, u(rng)) / xyz[1];
            for (double& c : xyz) c *= scale;
            const Shown s = shown(color, xyz, {display, "", ""});
            for (double c : s.encoded) EXPECT_TRUE(c >= -1e-4 && c <= 1 + 1e-4) << display << " " << i;
            const auto scene = oklab::from_xyz(xyz);
            if (oklab::chroma(s.lab) < 0.02) continue;
            EXPECT_LT(oklab::hue_difference(oklab::hue_degrees(s.lab), oklab::hue_degrees(scene)), 3.0)
                << display << " " << i << ": scene Oklab " << scene[0] << " " << scene[1] << " " << scene[2] << ", shown "
                << s.lab[0] << " " << s.lab[1] << " " << s.lab[2];
        }
}

TEST(HueKeepingView, PutsGreysOnTheAcesCurve) {
    // Within one 8-bit code value of the ACES view (the LUT's cells are 1/3 stop apart), up to
    // its top, where ACES's 1.0005 is white.
    const ColorPipeline color;
    for (const char* display : kDisplays)
        for (double y = 1e-3; y < 20; y *= 1.5) {
            const auto grey = cie::linear_rec709_to_xyz({y, y, y});
            const std::vector<float> g{float(grey[0]), float(grey[1]), float(grey[2])};
            const auto kept = color.xyz_to_display_unclipped(g, {display, "", ""});
            const auto aces = color.xyz_to_display_unclipped(g, {display, "ACES 1.0 - SDR Video (no gamut compression)", ""});
            for (int k = 0; k < 3; ++k) EXPECT_NEAR(kept[k], std::min(aces[k], 1.f), 3e-3) << display << " Y " << y;
        }
}

TEST(HueKeepingView, TheWrittenConfigShowsWhatSpectraceShows) {
    // `spectrace colors --write-config`: the config and its .cube files, read by OpenColorIO from
    // disk, give the values the embedded config gives (to the files' 7 decimals).
    const std::string dir = support::temp_folder("hue-keeping-config");
    write_own_config(dir);
    const ColorPipeline embedded, written(dir + "/spectrace.ocio");
    std::vector<float> xyz;
    for (double nm = 420; nm <= 680; nm += 20)
        for (double c : line_xyz(nm, 0.3)) xyz.push_back(float(c));
    for (const char* display : kDisplays) {
        const auto a = embedded.xyz_to_display_unclipped(xyz, {display, "", ""});
        const auto b = written.xyz_to_display_unclipped(xyz, {display, "", ""});
        for (size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-5) << display << " " << i;
    }
    std::filesystem::remove_all(dir);
}
