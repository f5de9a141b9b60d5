// What the output files tell other tools: the spectral EXR's channels and passbands agree with its
// colour channels, display files carry their colour profile, EXR headers carry what a pipeline
// needs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <regex>

#include <OpenImageIO/imageio.h>
#include <fmt/format.h>
#include <lcms2.h>
#include <lcms2_plugin.h>

#include "color/display_profile.h"
#include "io/png_chunks.h"
#include "spectral/cie.h"
#include "test_support.h"

using namespace spectrace;

namespace {

// A white Lambert plane under a D65 point light and laser lines, written to `dir`/scene.json.
std::string lit_plane(const std::string& dir, const std::string& sampling, const std::string& lights) {
    const std::string path = dir + "/scene.json";
    std::ofstream(path) << fmt::format(R"({{
      "camera": {{"position": [0, 1, 2], "look_at": [0, 0, 0]}},
      "film": {{"width": 6, "height": 4}},
      "spectral": {{"bins": 16, "sampling": "{}"}},
      "render": {{"spp": 8}},
      "materials": {{"white": {{"type": "lambert", "reflectance": 0.8}}}},
      "shapes": [{{"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "white"}}],
      "lights": [{}]}})", sampling, lights);
    return path;
}

struct ReadBack {
    std::vector<std::array<double, 3>> file_xyz, integrated;  // per pixel
    std::vector<std::string> channels;
    OIIO::ImageSpec spec;
};

// Renders `scene` to a spectral XYZ EXR and integrates each pixel's spectral channels with the CMFs
// over the passbands the file declares.
ReadBack render_and_integrate(const std::string& dir, const std::string& scene) {
    ReadBack out;
    const std::string exr = dir + "/s.exr";
    const auto r = support::run_spectrace("render '" + scene + "' -o '" + exr + "' --spectral --working-space CIE-XYZ-D65 --quiet");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    auto in = OIIO::ImageInput::open(exr);
    if (!in) {
        ADD_FAILURE() << OIIO::geterror();
        return out;
    }
    out.spec = in->spec();
    out.channels = out.spec.channelnames;
    const int nch = out.spec.nchannels, pixels = out.spec.width * out.spec.height;
    std::vector<float> px(static_cast<std::size_t>(nch) * pixels);
    EXPECT_TRUE(in->read_image(0, 0, 0, nch, OIIO::TypeDesc::FLOAT, px.data()));
    const std::regex band(R"(^([0-9.]+)nm:1;([0-9.]+)nm:1;$)");
    std::vector<std::array<double, 3>> weight(static_cast<std::size_t>(nch), {0, 0, 0});
    for (int c = 3; c < nch; ++c) {
        const std::string declared = out.spec.get_string_attribute(out.channels[static_cast<std::size_t>(c)]);
        std::smatch m;
        EXPECT_TRUE(std::regex_match(declared, m, band)) << out.channels[static_cast<std::size_t>(c)] << ": " << declared;
        if (m.size() != 3) continue;
        const auto w = cie::cmf_integral(std::stod(m[1]), std::stod(m[2]));
        for (int k = 0; k < 3; ++k) weight[static_cast<std::size_t>(c)][k] = w[k] / cie::y_integral_full();
    }
    for (int p = 0; p < pixels; ++p) {
        std::array<double, 3> file{}, sum{};
        for (int k = 0; k < 3; ++k) file[k] = px[static_cast<std::size_t>(p) * nch + k];
        for (int c = 3; c < nch; ++c)
            for (int k = 0; k < 3; ++k) sum[k] += px[static_cast<std::size_t>(p) * nch + c] * weight[static_cast<std::size_t>(c)][k];
        out.file_xyz.push_back(file);
        out.integrated.push_back(sum);
    }
    return out;
}

void expect_integrals_match(const ReadBack& r, double tolerance) {
    ASSERT_FALSE(r.file_xyz.empty());
    for (std::size_t p = 0; p < r.file_xyz.size(); ++p) {
        const double scale = r.file_xyz[p][1];
        ASSERT_GT(scale, 0) << p;
        for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(r.integrated[p][k] / scale, r.file_xyz[p][k] / scale, tolerance) << "pixel " << p << " component " << k;
    }
}

}  // namespace

TEST(Outputs, SpectralChannelsIntegratedOverTheirPassbandsGiveTheFilesXyzLinesIncluded) {
    // Bin centres: the colour image weights each bin by its CMF integral, so the continuum agrees
    // exactly, and the laser lines have channels of their own.
    const std::string dir = support::temp_folder("outputs_spectral_centres");
    const auto r = render_and_integrate(dir, lit_plane(dir, "centres",
        R"({"type": "point", "position": [0, 3, 0], "spectrum": {"illuminant": "D65"}, "scale": 5},
           {"type": "point", "position": [1, 3, 0], "spectrum": {"lines": [[532, 3], [450, 1]]}})"));
    expect_integrals_match(r, 1e-5);
    EXPECT_EQ(r.channels.size(), 3u + 16u + 2u);
    EXPECT_EQ(r.spec.get_string_attribute("spectrace:lineChannels"), "S0.450,000000nm;S0.532,000000nm");
}

TEST(Outputs, TheReadmesCommandExtractsTheSpectra) {
    // The README's oiiotool command, run as written on a 16-bin spectral render: the spectral
    // channels with their names and passbands, and their values. ("S0.*" wrote one zero channel.)
    std::ifstream readme(SPECTRACE_SOURCE_DIR "/README.md");
    const std::string text((std::istreambuf_iterator<char>(readme)), std::istreambuf_iterator<char>());
    std::smatch m;
    ASSERT_TRUE(std::regex_search(text, m, std::regex("`(oiiotool render\\.exr [^`]*-o spectra\\.exr)`"))) << "no command in README.md";
    const std::string dir = support::temp_folder("outputs_readme_spectra");
    const auto r = support::run_spectrace("render '" SPECTRACE_SOURCE_DIR "/scenes/phong-spheres.json' -o '" + dir +
                                          "/render.exr' --spectral --width 8 --height 5 --spp 2");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    ASSERT_EQ(std::system(("cd '" + dir + "' && " + m[1].str()).c_str()), 0) << m[1].str();
    auto full = OIIO::ImageInput::open(dir + "/render.exr");
    auto spectra = OIIO::ImageInput::open(dir + "/spectra.exr");
    ASSERT_TRUE(full && spectra);
    std::vector<std::string> want;
    for (const auto& name : full->spec().channelnames)
        if (name.rfind("S0.", 0) == 0) want.push_back(name);
    ASSERT_EQ(want.size(), 16u);
    EXPECT_EQ(spectra->spec().channelnames, want);
    for (const auto& name : want)
        EXPECT_EQ(spectra->spec().get_string_attribute(name), full->spec().get_string_attribute(name)) << name;
    std::vector<float> a(static_cast<std::size_t>(full->spec().nchannels) * 40), b(16 * 40);
    ASSERT_TRUE(full->read_image(0, 0, 0, full->spec().nchannels, OIIO::TypeDesc::FLOAT, a.data()));
    ASSERT_TRUE(spectra->read_image(0, 0, 0, 16, OIIO::TypeDesc::FLOAT, b.data()));
    double sum = 0;
    for (std::size_t p = 0; p < 40; ++p)
        for (std::size_t c = 0; c < 16; ++c) {
            EXPECT_EQ(b[p * 16 + c], a[p * static_cast<std::size_t>(full->spec().nchannels) + 3 + c]);
            sum += b[p * 16 + c];
        }
    EXPECT_GT(sum, 0);
}

TEST(Outputs, LaserLinesAgreeWithTheColourChannelsUnderJitteredSampling) {
    // Lines sit on their own wavelengths whatever the sampling: exact at 16 bins (spread over a
    // 25 nm bin they missed the XYZ by about 0.1 in xy at 532 nm).
    const std::string dir = support::temp_folder("outputs_spectral_lines");
    const auto r = render_and_integrate(dir, lit_plane(dir, "jittered",
        R"({"type": "point", "position": [0, 3, 0], "spectrum": {"lines": [[532, 3], [470, 1], [650, 2]]}})"));
    expect_integrals_match(r, 1e-5);
}

namespace {

// The red, green and blue colorants of an ICC profile as xy chromaticities under the profile's
// own white (Little CMS stores them adapted to D50, with the adaptation matrix beside them).
std::array<std::array<double, 2>, 3> primaries_of(const std::vector<unsigned char>& icc) {
    std::array<std::array<double, 2>, 3> out{};
    cmsHPROFILE h = cmsOpenProfileFromMem(icc.data(), static_cast<cmsUInt32Number>(icc.size()));
    if (!h) return out;
    const auto* chad = static_cast<const cmsMAT3*>(cmsReadTag(h, cmsSigChromaticAdaptationTag));
    cmsMAT3 inverse;
    if (!chad || !_cmsMAT3inverse(chad, &inverse)) {
        cmsCloseProfile(h);
        return out;
    }
    const cmsTagSignature tags[3] = {cmsSigRedColorantTag, cmsSigGreenColorantTag, cmsSigBlueColorantTag};
    for (int i = 0; i < 3; ++i) {
        const auto* xyz = static_cast<const cmsCIEXYZ*>(cmsReadTag(h, tags[i]));
        if (!xyz) continue;
        cmsVEC3 v, r;
        _cmsVEC3init(&v, xyz->X, xyz->Y, xyz->Z);
        _cmsMAT3eval(&r, &inverse, &v);
        const double sum = r.n[0] + r.n[1] + r.n[2];
        out[i] = {r.n[0] / sum, r.n[1] / sum};
    }
    cmsCloseProfile(h);
    return out;
}

// The red transfer curve of an ICC profile at encoded value v (0..1) -> linear light.
double decode_red(const std::vector<unsigned char>& icc, float v) {
    cmsHPROFILE h = cmsOpenProfileFromMem(icc.data(), static_cast<cmsUInt32Number>(icc.size()));
    const auto* curve = h ? static_cast<const cmsToneCurve*>(cmsReadTag(h, cmsSigRedTRCTag)) : nullptr;
    const double out = curve ? cmsEvalToneCurveFloat(curve, v) : -1;
    if (h) cmsCloseProfile(h);
    return out;
}

// The sRGB decoding written out here, independent of the code under test.
double srgb_decode_by_hand(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }

}  // namespace

TEST(Outputs, DisplayFilesCarryTheColourProfileOfTheirDisplay) {
    struct Case {
        const char* display;
        const char* names;  // in the profile's description
        std::array<std::array<double, 2>, 3> primaries;
        double half;  // linear light at encoded 0.5
    };
    const Case cases[] = {
        {"sRGB - Display", "sRGB", {{{0.64, 0.33}, {0.30, 0.60}, {0.15, 0.06}}}, srgb_decode_by_hand(0.5)},
        {"Display P3 - Display", "Display P3", {{{0.680, 0.320}, {0.265, 0.690}, {0.150, 0.060}}}, srgb_decode_by_hand(0.5)},
        {"Rec.1886 Rec.709 - Display", "Rec.1886", {{{0.64, 0.33}, {0.30, 0.60}, {0.15, 0.06}}}, std::pow(0.5, 2.4)},
    };
    const std::string dir = support::temp_folder("outputs_profiles");
    const std::string scene = SPECTRACE_SOURCE_DIR "/scenes/phong-spheres.json";
    for (const Case& c : cases)
        for (const std::string ext : {"png", "jpg", "tif"}) {
            const std::string file = dir + "/out." + ext;
            const auto r = support::run_spectrace("render '" + scene + "' -o '" + file + "' --width 16 --height 10 --spp 1 --display '" +
                                                  c.display + "'");
            ASSERT_EQ(r.exit_code, 0) << r.output;
            auto in = OIIO::ImageInput::open(file);
            ASSERT_TRUE(in) << file;
            const OIIO::ImageSpec& spec = in->spec();
            const OIIO::ParamValue* icc = spec.find_attribute("ICCProfile");
            const std::string what = std::string(c.display) + " ." + ext;
            if (ext == "png" && std::string(c.display) == "sRGB - Display") {
                // PNG's own sRGB chunk (with gAMA and cHRM), which OpenImageIO reads as "sRGB".
                EXPECT_EQ(spec.get_string_attribute("oiio:ColorSpace"), "sRGB") << what;
                EXPECT_FALSE(icc) << what << ": an sRGB chunk and an ICC profile must not both be present";
                std::ifstream f(file, std::ios::binary);
                const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
                EXPECT_EQ(png_srgb_intent(bytes), static_cast<int>(PngIntent::Perceptual)) << what;
                continue;
            }
            ASSERT_TRUE(icc) << what << ": no ICC profile";
            const auto* bytes = static_cast<const unsigned char*>(icc->data());
            const std::vector<unsigned char> profile(bytes, bytes + icc->type().size());
            EXPECT_NE(icc_description(profile).find(c.names), std::string::npos) << what << ": " << icc_description(profile);
            const auto p = primaries_of(profile);
            for (int i = 0; i < 3; ++i)
                for (int k = 0; k < 2; ++k) EXPECT_NEAR(p[i][k], c.primaries[i][k], 2e-3) << what << " primary " << i;
            EXPECT_NEAR(decode_red(profile, 0.5f), c.half, 2e-3) << what;
        }
}

TEST(Outputs, ColourProfilesComeFromTheDisplaysTransformNotItsName) {
    // The profile was chosen by a substring of the display's name: a display called P3 that
    // encodes sRGB was tagged P3, and PQ and HLG displays got an SDR tag, without a warning.
    // Fitted to the transform: the true primaries and curve, and no tag (with a warning) where an
    // ICC display profile cannot be right.
    const std::string dir = support::temp_folder("outputs_profile_fit");
    std::ifstream shipped(SPECTRACE_SOURCE_DIR "/host/color/spectrace.ocio");
    std::string text((std::istreambuf_iterator<char>(shipped)), std::istreambuf_iterator<char>());
    const std::vector<std::pair<std::string, std::string>> displays = {
        {"Cinema P3 - Display", "DISPLAY - CIE-XYZ-D65_to_sRGB"},  // named P3, encodes sRGB
        {"Gamma 2.6 P3 - Display", "DISPLAY - CIE-XYZ-D65_to_G2.6-P3-D65"},
        {"PQ P3 - Display", "DISPLAY - CIE-XYZ-D65_to_ST2084-P3-D65"},
        {"HLG Rec.2100 - Display", "DISPLAY - CIE-XYZ-D65_to_REC.2100-HLG-1000nit"},
    };
    std::string display_entries, spaces, names;
    for (const auto& [name, builtin] : displays) {
        display_entries += "  " + name + ":\n    - !<Views> [Un-tone-mapped]\n";
        spaces += "  - !<ColorSpace>\n    name: " + name + "\n    from_display_reference: !<BuiltinTransform> {style: " + builtin + "}\n";
        names += ", " + name;
    }
    for (const auto& [at, what] : std::vector<std::pair<std::string, std::string>>{
             {"displays:\n", display_entries}, {"display_colorspaces:\n", spaces}}) {
        ASSERT_NE(text.find(at), std::string::npos) << at;
        text.insert(text.find(at) + at.size(), what);
    }
    const std::string active = "Display P3 - Display]";
    ASSERT_NE(text.find("active_displays: ["), std::string::npos);
    text.insert(text.find(active, text.find("active_displays: [")) + active.size() - 1, names);
    const std::string config = dir + "/displays.ocio";
    std::ofstream(config) << text;
    const std::string scene = SPECTRACE_SOURCE_DIR "/scenes/phong-spheres.json";
    auto render = [&](const std::string& display) {
        return support::run_spectrace("render '" + scene + "' -o '" + dir + "/out.tif' --width 8 --height 5 --spp 1 --ocio-config '" +
                                      config + "' --display '" + display + "'");
    };
    auto icc_of = [&]() {
        std::vector<unsigned char> profile;
        auto in = OIIO::ImageInput::open(dir + "/out.tif");
        const OIIO::ParamValue* icc = in ? in->spec().find_attribute("ICCProfile") : nullptr;
        if (icc) profile.assign(static_cast<const unsigned char*>(icc->data()), static_cast<const unsigned char*>(icc->data()) + icc->type().size());
        return profile;
    };
    {
        const auto r = render("Cinema P3 - Display");
        ASSERT_EQ(r.exit_code, 0) << r.output;
        const auto p = primaries_of(icc_of());
        EXPECT_NEAR(p[0][0], 0.64, 2e-3);  // Rec.709 red, not P3's 0.680
        EXPECT_NEAR(p[1][1], 0.60, 2e-3);
        EXPECT_NEAR(decode_red(icc_of(), 0.5f), srgb_decode_by_hand(0.5), 2e-3);
    }
    {
        const auto r = render("Gamma 2.6 P3 - Display");
        ASSERT_EQ(r.exit_code, 0) << r.output;
        EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
        const auto p = primaries_of(icc_of());
        EXPECT_NEAR(p[0][0], 0.680, 2e-3);
        EXPECT_NEAR(p[1][1], 0.690, 2e-3);
        EXPECT_NEAR(decode_red(icc_of(), 0.5f), std::pow(0.5, 2.6), 2e-3);
    }
    for (const char* hdr : {"PQ P3 - Display", "HLG Rec.2100 - Display"}) {
        const auto r = render(hdr);
        ASSERT_EQ(r.exit_code, 0) << r.output;
        EXPECT_NE(r.output.find("warning: " + dir + "/out.tif: no colour profile for display \"" + std::string(hdr)), std::string::npos)
            << r.output;
        EXPECT_TRUE(icc_of().empty()) << hdr << ": no tag is better than a wrong one";
    }
}

TEST(Outputs, ExrHeadersSayHowTheImageWasMadeAndItsPhotometricScale) {
    const std::string dir = support::temp_folder("outputs_metadata");
    const std::string scene = SPECTRACE_SOURCE_DIR "/scenes/phong-spheres.json";
    const auto r = support::run_spectrace("render '" + scene + "' -o '" + dir + "/m.exr' --width 16 --height 10 --spp 8 --exposure 1");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    auto in = OIIO::ImageInput::open(dir + "/m.exr");
    ASSERT_TRUE(in);
    const OIIO::ImageSpec& spec = in->spec();
    EXPECT_EQ(spec.get_string_attribute("Software"), "spectrace " SPECTRACE_VERSION);
    EXPECT_EQ(spec.get_string_attribute("spectrace:scene"), scene);
    EXPECT_EQ(spec.get_int_attribute("spectrace:samples"), 8);
    EXPECT_EQ(spec.get_string_attribute("spectrace:stopReason"), "samples");
    EXPECT_GT(spec.get_float_attribute("spectrace:renderSeconds", -1), 0);
    EXPECT_GT(spec.get_float_attribute("spectrace:relativeError", -1), 0);
    EXPECT_EQ(spec.get_string_attribute("spectrace:colorSpace"), "ACEScg");
    // Y = 1 is 683 lm/W times the y-bar integral (106.857 nm): 72983 cd/m^2, halved by +1 EV.
    EXPECT_NEAR(spec.get_float_attribute("whiteLuminance"), 683.0 * cie::y_integral_full() / 2, 0.01);
}

namespace {

// A square film looking straight down from height 2 at `shape` (its JSON, material "m": Lambert of
// the given reflectance) under a D65 point light; written to `dir`/scene.json, its path returned.
std::string scene_looking_down(const std::string& dir, double reflectance, const std::string& shape, int size, int fov, int spp) {
    const std::string path = dir + "/scene.json";
    std::ofstream(path) << fmt::format(R"({{
      "camera": {{"position": [0, 2, 0], "look_at": [0, 0, 0], "up": [0, 0, -1], "fov": {}}},
      "film": {{"width": {}, "height": {}}},
      "render": {{"spp": {}}},
      "materials": {{"m": {{"type": "lambert", "reflectance": {}}}}},
      "shapes": [{}],
      "lights": [{{"type": "point", "position": [0, 3, 0], "spectrum": {{"illuminant": "D65"}}}}]}})",
                                       fov, size, size, spp, reflectance, shape);
    return path;
}

}  // namespace

TEST(Outputs, AovLayersGiveAlbedoNormalAndDepth) {
    // The camera looks straight down at a plane of reflectance 0.5 at distance 2; half the frame
    // (the top) misses it.
    const std::string dir = support::temp_folder("outputs_aov");
    const std::string path = scene_looking_down(
        dir, 0.5, R"({"type": "rectangle", "corner": [-5, 0, 0], "edge_u": [10, 0, 0], "edge_v": [0, 0, 5], "material": "m"})", 8, 40, 2);
    const auto r = support::run_spectrace("render '" + path + "' -o '" + dir + "/a.exr' --aov --working-space CIE-XYZ-D65");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    auto in = OIIO::ImageInput::open(dir + "/a.exr");
    ASSERT_TRUE(in);
    const OIIO::ImageSpec& spec = in->spec();
    std::vector<float> px(static_cast<std::size_t>(spec.nchannels) * 64);
    ASSERT_TRUE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, px.data()));
    auto channel = [&](const std::string& name, int x, int y) {
        const int c = spec.channelindex(name);
        EXPECT_GE(c, 0) << name;
        return c < 0 ? 0.f : px[static_cast<std::size_t>(y * 8 + x) * spec.nchannels + c];
    };
    // A bottom-row pixel: on the plane. Albedo 0.5 times the D65 white (Y = 1).
    EXPECT_NEAR(channel("albedo.G", 4, 7), 0.5, 2e-3);  // G holds Y in the CIE-XYZ-D65 working space
    EXPECT_NEAR(channel("N.Y", 4, 7), 1.0, 1e-5);
    EXPECT_NEAR(channel("N.X", 4, 7), 0.0, 1e-5);
    // Depth along the camera axis is 2 everywhere on the plane.
    EXPECT_NEAR(channel("Z", 4, 7), 2.0, 1e-4);
    EXPECT_NEAR(channel("Z", 0, 6), 2.0, 1e-4);
    // A top-row pixel sees nothing: albedo and normal 0, depth the finite "far" value.
    EXPECT_EQ(channel("albedo.G", 4, 0), 0.f);
    EXPECT_EQ(channel("N.Y", 4, 0), 0.f);
    EXPECT_EQ(channel("Z", 4, 0), 1e10f);
    // Display formats have no layers: said before the render.
    const auto png = support::run_spectrace("render '" + path + "' -o '" + dir + "/a.png' --aov");
    EXPECT_EQ(png.exit_code, 2) << png.output;
    EXPECT_NE(png.output.find("--aov needs an .exr output"), std::string::npos) << png.output;
}

TEST(Outputs, TheAlbedoOfAWhiteSurfaceIsWhiteInEveryWorkingSpaceAndSeed) {
    // A reflectance of 1 reads (1, 1, 1) in an RGB working space. Each pass's lanes sum the D65
    // white to a different tint of it; divided by the sampled Y alone it read (1.028, 0.988, 1.033)
    // in ACEScg, and moved with the seed.
    const std::string dir = support::temp_folder("outputs_aov_white");
    const std::string path =
        scene_looking_down(dir, 1.0, R"({"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "m"})", 4, 20, 1);
    for (const char* space : {"ACEScg", "Linear Rec.709 (sRGB)"})
        for (int seed : {1, 2, 3}) {
            const std::string out = dir + "/a.exr";
            const auto r = support::run_spectrace(fmt::format("render '{}' -o '{}' --aov --seed {} --working-space '{}'", path,
                                                              out, seed, space));
            ASSERT_EQ(r.exit_code, 0) << r.output;
            auto in = OIIO::ImageInput::open(out);
            ASSERT_TRUE(in);
            const OIIO::ImageSpec& spec = in->spec();
            std::vector<float> px(static_cast<std::size_t>(spec.nchannels) * 16);
            ASSERT_TRUE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, px.data()));
            for (const char* c : {"albedo.R", "albedo.G", "albedo.B"}) {
                const int i = spec.channelindex(c);
                ASSERT_GE(i, 0) << c;
                EXPECT_NEAR(px[static_cast<std::size_t>(5 * spec.nchannels + i)], 1.0f, 2e-5f) << space << " seed " << seed << " " << c;
            }
        }
}

TEST(Outputs, ColorsListsTheConfigsSpacesDisplaysViewsAndLooks) {
    const auto r = support::run_spectrace("colors");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    for (const char* s : {"embedded spectrace.ocio", "* ACEScg", "* sRGB - Display", "Display P3 - Display",
                          "* Hue-keeping SDR (display gamut)", "  ACES 1.0 - SDR Video (display gamut)", "Un-tone-mapped", "ACES 1.3 Reference Gamut Compression"})
        EXPECT_NE(r.output.find(s), std::string::npos) << s << "\n" << r.output;
    const auto bad = support::run_spectrace("colors --ocio-config /no/such.ocio");
    EXPECT_EQ(bad.exit_code, 2) << bad.output;
    EXPECT_NE(bad.output.find("/no/such.ocio"), std::string::npos) << bad.output;
}
