// The command line: version, device listing, missing OpenCL, check, and the outputs it writes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <OpenImageIO/imageio.h>
#include <nlohmann/json.hpp>

#include "test_support.h"
#include "util/temporary_file.h"

using namespace spectrace;
namespace fs = std::filesystem;

namespace {

const std::string kScene = SPECTRACE_SOURCE_DIR "/scenes/phong-spheres.json";
const std::string kSmall = " --width 32 --height 20 --spp 2 ";

}  // namespace

TEST(Cli, Version) {
    const auto r = support::run_spectrace("--version");
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_NE(r.output.find("spectrace " SPECTRACE_VERSION), std::string::npos) << r.output;
}

TEST(Cli, DevicesListsAndMarksUsableOnes) {
    const auto r = support::run_spectrace("devices");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("[0] *"), std::string::npos) << r.output;
}

TEST(Cli, NoOpenClPlatformIsExitThreeWithAClearMessage) {
    const std::string empty = support::temp_folder("no_icd");
    for (const std::string cmd : {std::string("devices"), "render '" + kScene + "' -o '" + empty + "/x.png'" + kSmall}) {
        const auto r = support::run_spectrace(cmd, "OCL_ICD_VENDORS='" + empty + "'");
        EXPECT_EQ(r.exit_code, 3) << r.output;
        EXPECT_NE(r.output.find("no OpenCL platform"), std::string::npos) << r.output;
    }
    EXPECT_FALSE(fs::exists(empty + "/x.png"));
}

TEST(Cli, UnknownDeviceListsWhatExists) {
    const auto r = support::run_spectrace("render '" + kScene + "' -o /tmp/never.png --device 'no-such-gpu'" + kSmall);
    EXPECT_EQ(r.exit_code, 3) << r.output;
    EXPECT_NE(r.output.find("no usable OpenCL device matches \"no-such-gpu\""), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("[0] *"), std::string::npos) << r.output;
}

TEST(Cli, CheckPrintsFeaturesAndOptions) {
    const auto r = support::run_spectrace("check '" + kScene + "'");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("-DST_HAS_PHONG"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("-DST_HAS_RECTANGLE"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("on the device"), std::string::npos) << r.output;
    const auto g = support::run_spectrace("check --generic '" + kScene + "'");
    EXPECT_NE(g.output.find("-DST_HAS_RECTANGLE"), std::string::npos) << g.output;
}

TEST(Cli, CheckPrintsTheEnvironmentMapAndItsMemory) {
    const auto r = support::run_spectrace("check '" SPECTRACE_SOURCE_DIR "/scenes/diamond-studio.json'");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    // studio.exr: 1024 x 512 texels, 16 bytes each and 4 for the CDFs (layout.h): 10.0 MiB.
    EXPECT_NE(r.output.find("studio.exr: 1024x512 texels turned 0 degrees, 10.0 MiB on the device"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("-DST_HAS_ENVIRONMENT"), std::string::npos) << r.output;
}

TEST(Cli, CheckPrintsTheTexturesAndWhatEachHybridPartOwns) {
    const auto board = support::run_spectrace("check '" SPECTRACE_SOURCE_DIR "/scenes/glass-chessboard.json'");
    EXPECT_EQ(board.exit_code, 0) << board.output;
    // chessboard.png: 512 x 512 texels, 16 bytes each, and a 32-byte record: 4.0 MiB.
    EXPECT_NE(board.output.find("textures      1 use of 1 image, 4.0 MiB on the device:"), std::string::npos) << board.output;
    EXPECT_NE(board.output.find("chessboard.png (512x512, sRGB - Texture)"), std::string::npos) << board.output;
    // newton-prism (hybrid): the beam is the light part's, the rest the path part's.
    const auto prism = support::run_spectrace("check '" SPECTRACE_SOURCE_DIR "/scenes/newton-prism.json'");
    EXPECT_EQ(prism.exit_code, 0) << prism.output;
    EXPECT_NE(prism.output.find("owns          all of the beam's light"), std::string::npos) << prism.output;
    EXPECT_NE(prism.output.find("owns          the rest: emitting surfaces"), std::string::npos) << prism.output;
}

TEST(Cli, RenderWritesDisplayAndSceneLinearImages) {
    const std::string dir = support::temp_folder("cli_render");
    const auto png = support::run_spectrace("render '" + kScene + "' -o '" + dir + "/a.png'" + kSmall + "--verbose");
    ASSERT_EQ(png.exit_code, 0) << png.output;
    for (const char* line : {"kernel options: -cl-std=CL1.2", "kernel build", "render ", "rays/s", "error ", "wrote "})
        EXPECT_NE(png.output.find(line), std::string::npos) << line << "\n" << png.output;
    EXPECT_TRUE(fs::exists(dir + "/a.png"));

    const auto exr = support::run_spectrace("render '" + kScene + "' -o '" + dir + "/a.exr' --spectral" + kSmall +
                                            "--stats '" + dir + "/stats.json'");
    ASSERT_EQ(exr.exit_code, 0) << exr.output;
    auto in = OIIO::ImageInput::open(dir + "/a.exr");
    ASSERT_TRUE(in);
    const OIIO::ImageSpec& spec = in->spec();
    EXPECT_EQ(spec.width, 32);
    EXPECT_EQ(spec.format, OIIO::TypeDesc::FLOAT);
    EXPECT_EQ(spec.get_string_attribute("spectrace:colorSpace"), "ACEScg");
    EXPECT_EQ(spec.get_string_attribute("spectralLayoutVersion"), "1.0");
    EXPECT_EQ(spec.get_string_attribute("emissiveUnits"), "W.m^-2.sr^-1");
    const OIIO::ParamValue* chroma = spec.find_attribute("chromaticities");
    ASSERT_TRUE(chroma);
    EXPECT_NEAR(static_cast<const float*>(chroma->data())[0], 0.713f, 1e-6);
    EXPECT_EQ(spec.nchannels, 3 + 16);
    bool has_550 = false;
    for (const auto& n : spec.channelnames) has_550 |= n.rfind("S0.", 0) == 0 && n.find(",") != std::string::npos;
    EXPECT_TRUE(has_550);
    in->close();
    EXPECT_TRUE(fs::exists(dir + "/stats.json"));
    // Nothing but the outputs: no temporary files left behind.
    int entries = 0;
    for (const auto& e : fs::directory_iterator(dir)) entries += e.path().filename().string()[0] == '.' ? 100 : 1;
    EXPECT_EQ(entries, 3);
}

TEST(Cli, PngOutputIsBitIdenticalAcrossRuns) {
    const std::string dir = support::temp_folder("cli_repeat");
    for (const char* name : {"/1.png", "/2.png"})
        ASSERT_EQ(support::run_spectrace("render '" + kScene + "' -o '" + dir + name + "'" + kSmall).exit_code, 0);
    auto read = [](const std::string& p) {
        std::ifstream in(p, std::ios::binary);
        return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    };
    EXPECT_EQ(read(dir + "/1.png"), read(dir + "/2.png"));
}

TEST(Cli, JpegAndTiffGetDisplayPixelsOfTheirDepth) {
    const std::string dir = support::temp_folder("cli_formats");
    for (const char* name : {"/a.jpg", "/a.tif"}) {
        const auto r = support::run_spectrace("render '" + kScene + "' -o '" + dir + name + "'" + kSmall +
                                              "--display 'Display P3 - Display' --view Un-tone-mapped");
        ASSERT_EQ(r.exit_code, 0) << r.output;
        auto in = OIIO::ImageInput::open(dir + name);
        ASSERT_TRUE(in) << name;
        EXPECT_EQ(in->spec().format, std::string(name) == "/a.tif" ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8);
        EXPECT_EQ(in->spec().nchannels, 3);
    }
}

TEST(Cli, OcioEnvironmentVariableAndFlagChooseTheConfig) {
    const std::string dir = support::temp_folder("cli_ocio");
    const std::string cfg = SPECTRACE_SOURCE_DIR "/host/color/spectrace.ocio";
    const auto env = support::run_spectrace("render '" + kScene + "' -o '" + dir + "/a.png' -v" + kSmall, "OCIO='" + cfg + "'");
    ASSERT_EQ(env.exit_code, 0) << env.output;
    EXPECT_NE(env.output.find("colour: $OCIO (" + cfg + ")"), std::string::npos) << env.output;
    const auto flag = support::run_spectrace("render '" + kScene + "' -o '" + dir + "/b.png' -v --ocio-config '" + cfg + "'" + kSmall,
                                             "OCIO=/nonexistent.ocio");
    ASSERT_EQ(flag.exit_code, 0) << flag.output;
    EXPECT_NE(flag.output.find("colour: " + cfg), std::string::npos) << flag.output;
    const auto bad = support::run_spectrace("render '" + kScene + "' -o '" + dir + "/c.png'" + kSmall, "OCIO=/nonexistent.ocio");
    EXPECT_EQ(bad.exit_code, 2) << bad.output;
    EXPECT_FALSE(fs::exists(dir + "/c.png"));
}

TEST(Cli, AnEmptyOrBuiltInConfigNameIsRefusedWithAReason) {
    // An empty --ocio-config fell back to the built-in config without a word; ocio:// names
    // failed as an unreadable file, without saying that the linked OpenColorIO 2.1 has none.
    const std::string dir = support::temp_folder("cli_ocio_names");
    for (const std::string command : {"render '" + kScene + "' -o '" + dir + "/a.png'" + kSmall, std::string("colors"),
                                      "compare '" + dir + "/x.exr' '" + dir + "/y.exr'"}) {
        const auto empty = support::run_spectrace(command + " --ocio-config ''");
        EXPECT_EQ(empty.exit_code, 2) << command << ": " << empty.output;
        EXPECT_NE(empty.output.find("an empty path names no config"), std::string::npos) << command << ": " << empty.output;
    }
    const auto builtin = support::run_spectrace("colors --ocio-config ocio://studio-config-latest");
    EXPECT_EQ(builtin.exit_code, 2) << builtin.output;
    EXPECT_NE(builtin.output.find("built-in configs of OpenColorIO 2.2"), std::string::npos) << builtin.output;
    EXPECT_NE(builtin.output.find("linked with OpenColorIO 2."), std::string::npos) << builtin.output;
    const auto env = support::run_spectrace("render '" + kScene + "' -o '" + dir + "/b.png'" + kSmall, "OCIO=ocio://default");
    EXPECT_EQ(env.exit_code, 2) << env.output;
    EXPECT_NE(env.output.find("$OCIO (ocio://default)"), std::string::npos) << env.output;
    EXPECT_FALSE(fs::exists(dir + "/a.png"));
    EXPECT_FALSE(fs::exists(dir + "/b.png"));
}

TEST(Cli, CheckCountsTheLightTracersSplatsInItsMemoryEstimate) {
    // Light tracing adds a 64-bit splat per lane and pixel to what the camera integrators hold:
    // 10^6 pixels x 16 lanes x 8 bytes.
    const std::string dir = support::temp_folder("check_memory");
    auto estimate = [&](const char* integrator) {
        const std::string path = dir + "/" + integrator + ".json";
        std::ofstream(path) << R"({"camera": {"position": [0, 0, 3], "look_at": [0, 0, 0]},
            "film": {"width": 1000, "height": 1000}, "render": {"integrator": ")" << integrator << R"("},
            "materials": {"w": {"type": "lambert"}},
            "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "w"}],
            "lights": [{"type": "point", "position": [0, 3, 3], "spectrum": {"illuminant": "D65"}}]})";
        const auto r = support::run_spectrace("check '" + path + "'");
        EXPECT_EQ(r.exit_code, 0) << r.output;
        const auto at = r.output.find("memory        ");
        return at == std::string::npos ? 0.0 : std::stod(r.output.substr(at + 14));
    };
    const double path = estimate("path"), light = estimate("light");
    EXPECT_NEAR(light - path, 1e6 * 16 * 8 / (1024.0 * 1024.0), 0.2) << path << " MiB against " << light << " MiB";
}

TEST(Files, TemporaryNamesAreUniqueToTheProcessAndTheCall) {
    // Processes sharing a folder (ctest -j sharing a kernel cache) must never write the same
    // temporary file: the name carries the process id and a counter, beside the target, with its
    // extension (OpenImageIO picks the format by it).
    const std::string a = temporary_sibling("/some/folder/out.png"), b = temporary_sibling("/some/folder/out.png");
    EXPECT_NE(a, b);
    EXPECT_NE(a.find(".tmp" + std::to_string(getpid()) + "-"), std::string::npos) << a;
    EXPECT_EQ(fs::path(a).parent_path(), fs::path("/some/folder"));
    EXPECT_EQ(fs::path(a).extension(), ".png");
}

TEST(Cli, ProgressIsPlainLinesOffATerminalAndQuietSilencesIt) {
    const std::string dir = support::temp_folder("progress");
    const auto r = support::run_spectrace("render '" + kScene + "' --spp 8 --width 32 --height 20 -o '" + dir + "/a.png'");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("progress      ["), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("8 spp"), std::string::npos) << r.output;
    const auto q = support::run_spectrace("render '" + kScene + "' --spp 8 --width 32 --height 20 -q -o '" + dir + "/b.png'");
    EXPECT_EQ(q.exit_code, 0) << q.output;
    EXPECT_EQ(q.output.find("progress      ["), std::string::npos) << q.output;
}

TEST(Cli, AnXyzExrDeclaresTheEqualEnergyWhiteOfOpenExrsConvention) {
    // OpenEXR's chromaticities for XYZ data: primaries X, Y, Z and white (1/3, 1/3); a D65 white
    // there would move the white of a reader that honours the header by 0.021 in xy.
    const std::string dir = support::temp_folder("cli_xyz");
    const auto r = support::run_spectrace("render '" + kScene + "' -o '" + dir + "/xyz.exr' --working-space CIE-XYZ-D65" + kSmall);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    auto in = OIIO::ImageInput::open(dir + "/xyz.exr");
    ASSERT_TRUE(in);
    const OIIO::ParamValue* chroma = in->spec().find_attribute("chromaticities");
    ASSERT_TRUE(chroma);
    const float* c = static_cast<const float*>(chroma->data());
    EXPECT_FLOAT_EQ(c[0], 1.f);
    EXPECT_FLOAT_EQ(c[3], 1.f);
    EXPECT_FLOAT_EQ(c[6], 1.f / 3.f);
    EXPECT_FLOAT_EQ(c[7], 1.f / 3.f);
}

TEST(Cli, AnExrDeclaresTheChromaticitiesOfItsWorkingSpacesTransformAndOnlyLinearSpacesAreAccepted) {
    // Chromaticities came from a table of four names: a config's Linear Rec.2020 got none (readers
    // assume Rec.709), and a log space such as ACEScct was written to an .exr without a word.
    const std::string dir = support::temp_folder("cli_chromaticities");
    std::ifstream shipped(SPECTRACE_SOURCE_DIR "/host/color/spectrace.ocio");
    std::string text((std::istreambuf_iterator<char>(shipped)), std::istreambuf_iterator<char>());
    text += R"(  - !<ColorSpace>
    name: Linear Rec.2020
    to_scene_reference: !<GroupTransform>
      children:
        # linear Rec.2020 -> CIE XYZ D65 (ITU-R BT.2020 primaries and white)
        - !<MatrixTransform> {matrix: [0.6369580483, 0.1446169036, 0.1688809752, 0, 0.2627002120, 0.6779980715, 0.0593017165, 0, 0, 0.0280726930, 1.0609850577, 0, 0, 0, 0, 1]}
        - !<BuiltinTransform> {style: UTILITY - ACES-AP0_to_CIE-XYZ-D65_BFD, direction: inverse}
  - !<ColorSpace>
    name: ACEScct
    to_scene_reference: !<BuiltinTransform> {style: ACEScct_to_ACES2065-1}
)";
    const std::string config = dir + "/more.ocio";
    std::ofstream(config) << text;
    const auto chromaticities = [&](const std::string& space) {
        const std::string out = dir + "/a.exr";
        const auto r = support::run_spectrace("render '" + kScene + "' -o '" + out + "' --ocio-config '" + config +
                                              "' --working-space '" + space + "'" + kSmall);
        EXPECT_EQ(r.exit_code, 0) << r.output;
        auto in = OIIO::ImageInput::open(out);
        const OIIO::ParamValue* c = in ? in->spec().find_attribute("chromaticities") : nullptr;
        std::vector<float> v;
        if (c) v.assign(static_cast<const float*>(c->data()), static_cast<const float*>(c->data()) + 8);
        return v;
    };
    const std::vector<std::pair<std::string, std::vector<float>>> cases = {
        {"Linear Rec.2020", {0.708f, 0.292f, 0.170f, 0.797f, 0.131f, 0.046f, 0.3127f, 0.3290f}},
        {"Linear Rec.709 (sRGB)", {0.64f, 0.33f, 0.30f, 0.60f, 0.15f, 0.06f, 0.3127f, 0.3290f}},
        {"ACEScg", {0.713f, 0.293f, 0.165f, 0.830f, 0.128f, 0.044f, 0.32168f, 0.33767f}},
    };
    for (const auto& [space, want] : cases) {
        const std::vector<float> got = chromaticities(space);
        ASSERT_EQ(got.size(), 8u) << space;
        for (int i = 0; i < 8; ++i) EXPECT_NEAR(got[i], want[i], 2e-4) << space << " value " << i;
    }
    const auto log = support::run_spectrace("render '" + kScene + "' -o '" + dir + "/cct.exr' --ocio-config '" + config +
                                            "' --working-space ACEScct" + kSmall);
    EXPECT_EQ(log.exit_code, 2) << log.output;
    EXPECT_NE(log.output.find("\"ACEScct\" is not scene-linear"), std::string::npos) << log.output;
    EXPECT_EQ(log.output.find("render "), std::string::npos) << "refused before the render: " << log.output;
    EXPECT_FALSE(fs::exists(dir + "/cct.exr"));
}

TEST(Cli, OcioErrorsNameTheirSourceAndComeBeforeTheRender) {
    // $OCIO naming a missing file: the message says it came from $OCIO.
    const std::string dir = support::temp_folder("cli_ocio_errors");
    const auto env = support::run_spectrace("render '" + kScene + "' -o '" + dir + "/a.png'" + kSmall,
                                            "OCIO='" + dir + "/missing.ocio'");
    EXPECT_EQ(env.exit_code, 2) << env.output;
    EXPECT_NE(env.output.find("$OCIO (" + dir + "/missing.ocio)"), std::string::npos) << env.output;
    // A view whose transform needs a LUT that is not there fails before the render (no render
    // line, no image), naming the config, the view and the file, for PNG and EXR outputs alike.
    {
        // The shipped config with one more display whose view needs a LUT file that is missing.
        std::ifstream shipped(SPECTRACE_SOURCE_DIR "/host/color/spectrace.ocio");
        std::string text((std::istreambuf_iterator<char>(shipped)), std::istreambuf_iterator<char>());
        const std::string srgb = "  sRGB - Display:\n";
        ASSERT_NE(text.find(srgb), std::string::npos);
        text.insert(text.find(srgb) + srgb.size(), "    - !<View> {name: Needs a LUT, colorspace: LUT space}\n");
        const std::string active = "active_views: [";
        if (text.find(active) != std::string::npos) text.insert(text.find(active) + active.size(), "Needs a LUT, ");
        const std::string empty_search = "search_path: \"\"";  // a file transform needs a search path
        if (text.find(empty_search) != std::string::npos) text.replace(text.find(empty_search), empty_search.size(), "search_path: .");
        text += "  - !<ColorSpace>\n    name: LUT space\n    from_scene_reference: !<FileTransform> {src: missing-lut.cube, "
                "interpolation: linear}\n";
        std::ofstream(dir + "/lut.ocio") << text;
    }
    const auto png = support::run_spectrace("render '" + kScene + "' -o '" + dir + "/b.png' --display 'sRGB - Display' --view 'Needs a LUT' "
                                            "--ocio-config '" + dir + "/lut.ocio'" + kSmall);
    EXPECT_EQ(png.exit_code, 2) << png.output;
    EXPECT_NE(png.output.find("view \"Needs a LUT\""), std::string::npos) << png.output;
    EXPECT_NE(png.output.find("missing-lut.cube"), std::string::npos) << png.output;
    EXPECT_EQ(png.output.find("render  "), std::string::npos) << png.output;
    EXPECT_FALSE(fs::exists(dir + "/b.png"));
    const auto exr = support::run_spectrace("render '" + kScene + "' -o '" + dir + "/b.exr' --working-space 'LUT space' "
                                            "--ocio-config '" + dir + "/lut.ocio'" + kSmall);
    EXPECT_EQ(exr.exit_code, 2) << exr.output;
    EXPECT_NE(exr.output.find("colour space \"LUT space\""), std::string::npos) << exr.output;
    EXPECT_FALSE(fs::exists(dir + "/b.exr"));
}

TEST(Cli, ExposureScalesThePreviewNotTheSpectralChannels) {
    // In the spectral EXR layout exposure belongs to the preview: the spectral channels keep the
    // absolute radiance their units declare, the RGB preview is scaled, and EV says by how much.
    const std::string dir = support::temp_folder("cli_exposure");
    for (const char* ev : {"0", "2"}) {
        const auto r = support::run_spectrace("render '" + kScene + "' -o '" + dir + "/e" + ev + ".exr' --spectral --exposure " +
                                              ev + kSmall);
        ASSERT_EQ(r.exit_code, 0) << r.output;
    }
    auto read = [&](const std::string& name, float* ev) {
        auto in = OIIO::ImageInput::open(dir + "/" + name);
        EXPECT_TRUE(in);
        *ev = in->spec().get_float_attribute("EV", -99.f);
        std::vector<float> px(static_cast<std::size_t>(in->spec().width) * in->spec().height * in->spec().nchannels);
        in->read_image(0, 0, 0, in->spec().nchannels, OIIO::TypeDesc::FLOAT, px.data());
        return std::make_pair(px, in->spec().nchannels);
    };
    float ev0 = 0, ev2 = 0;
    const auto [a, n] = read("e0.exr", &ev0);
    const auto [b, m] = read("e2.exr", &ev2);
    EXPECT_EQ(ev0, 0.f);
    EXPECT_EQ(ev2, 2.f);
    ASSERT_EQ(a.size(), b.size());
    double preview_a = 0, preview_b = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (static_cast<int>(i % static_cast<std::size_t>(n)) < 3) {
            preview_a += a[i];
            preview_b += b[i];
        } else {
            EXPECT_EQ(a[i], b[i]) << "spectral value " << i;
        }
    }
    EXPECT_NEAR(preview_b / preview_a, 4.0, 1e-4);
}

TEST(Cli, WarnsWhenTheIntegratorCannotSeeTheScenesLight) {
    // Beams are collimated: no camera path of whitted or path reaches one.
    const std::string dir = support::temp_folder("cli_unseen_light");
    const auto black = support::run_spectrace("render '" SPECTRACE_SOURCE_DIR "/scenes/laser-prism.json' -o '" + dir +
                                              "/a.png' --integrator path --width 16 --height 9 --spp 1");
    EXPECT_EQ(black.exit_code, 0) << black.output;
    EXPECT_NE(black.output.find("lit only by beams"), std::string::npos) << black.output;
    EXPECT_NE(black.output.find("the image will be black; render with --integrator hybrid"), std::string::npos) << black.output;
    const auto part = support::run_spectrace("render '" SPECTRACE_SOURCE_DIR "/scenes/newton-prism.json' -o '" + dir +
                                             "/b.png' --integrator whitted --width 16 --height 9 --spp 1");
    EXPECT_NE(part.output.find("their light is missing from the image"), std::string::npos) << part.output;
    // The integrators that see every light say nothing.
    const auto fine = support::run_spectrace("render '" SPECTRACE_SOURCE_DIR "/scenes/laser-prism.json' -o '" + dir +
                                             "/c.png' --width 16 --height 9 --spp 1");
    EXPECT_EQ(fine.output.find("warning"), std::string::npos) << fine.output;
}
