// Hostile and careless input (issue 10): nothing lost, nothing silent. Every case here failed
// before its fix: a full disk, line spectra off the float grid, OBJ files that crashed or wrapped,
// NaN flags, numbers beyond double, duplicate keys, files that are not files, too much memory,
// formats nobody tested, and files from outside the scene's folder.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <OpenImageIO/imageio.h>
#include <fmt/format.h>
#include <sys/stat.h>

#include "render/renderer.h"
#include "scene/scene_loader.h"
#include "test_support.h"
#include "util/errors.h"

using namespace spectrace;
namespace fs = std::filesystem;

namespace {

// A small Lambert plane under a point light: renders in milliseconds.
std::string plane_scene(const std::string& light_spectrum = R"({"illuminant": "D65"})", const std::string& extra = "") {
    return fmt::format(R"({{
  "camera": {{"position": [0, 0, 3], "look_at": [0, 0, 0], "fov": 40}},
  "film": {{"width": 16, "height": 12}},
  "render": {{"spp": 2}},
  "materials": {{"white": {{"type": "lambert", "reflectance": 0.8}}}},
  "shapes": [{{"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 1], "material": "white"}}],
  "lights": [{{"type": "point", "position": [0, 1, 2], "spectrum": {}, "scale": 5}}]{}
}})", light_spectrum, extra);
}

std::string write(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
    return path;
}

std::string read(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

int files_in(const std::string& dir) {
    int n = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
    return n;
}

// Expects exit 2 and every phrase in the output.
void expect_bad_input(const support::CommandResult& r, std::initializer_list<std::string> phrases) {
    EXPECT_EQ(r.exit_code, 2) << r.output;
    for (const std::string& p : phrases) EXPECT_NE(r.output.find(p), std::string::npos) << "missing \"" << p << "\" in: " << r.output;
}

std::string quoted(const std::string& s) { return "'" + s + "'"; }

}  // namespace

TEST(Robustness, AFullDiskKeepsEveryExistingOutputAndLeavesNoTemporary) {
    const std::string dir = support::temp_folder("full_disk");
    const std::string scene = write(dir + "/s.json", plane_scene());
    const std::string cache = " --kernel-cache " + quoted(dir + "/cache") + " ";
    // Warm both kernel caches without a limit (PoCL compiles per grid size, and aborts when it
    // cannot write its cache), so the limited runs write only their outputs.
    for (const char* size : {"--width 256 --height 256", "--spp 64 --width 2 --height 2"})
        ASSERT_EQ(support::run_spectrace("render " + quoted(scene) + cache + size + " -o " + quoted(dir + "/warm.png")).exit_code, 0);
    fs::remove(dir + "/warm.png");
    // A file-size limit of 4 KiB (ulimit -f counts 512-byte blocks in sh) makes every write past it
    // fail as a full disk does; SIGXFSZ ignored, the write returns the error.
    const std::string limit = "ulimit -f 8; trap '' XFSZ;";
    for (const std::string ext : {"png", "exr", "jpg", "tif"}) {
        const std::string out = write(dir + "/out." + ext, "precious " + ext);
        const auto r = support::run_spectrace("render " + quoted(scene) + cache + "--width 256 --height 256 -o " + quoted(out), limit);
        EXPECT_EQ(r.exit_code, 1) << ext << ": " << r.output;
        EXPECT_NE(r.output.find(out + ": cannot write"), std::string::npos) << r.output;
        EXPECT_EQ(r.output.find("wrote"), std::string::npos) << r.output;
        EXPECT_EQ(read(out), "precious " + ext);
    }
    // The statistics file too: a tiny image fits, its statistics do not.
    const std::string stats = write(dir + "/stats.json", "precious stats");
    const auto r = support::run_spectrace("render " + quoted(scene) + cache + "--spp 64 --width 2 --height 2 -o " +
                                              quoted(dir + "/tiny.png") + " --stats " + quoted(stats),
                                          "ulimit -f 2; trap '' XFSZ;");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find(stats + ": cannot write"), std::string::npos) << r.output;
    EXPECT_EQ(read(stats), "precious stats");
    fs::remove(dir + "/tiny.png");
    fs::remove_all(dir + "/cache");
    EXPECT_EQ(files_in(dir), 6) << "a temporary file was left behind";  // s.json, 4 outputs, stats.json
}

TEST(Robustness, AStatisticsPathThatIsADirectoryIsRefusedBeforeTheRender) {
    const std::string dir = support::temp_folder("stats_dir");
    const std::string scene = write(dir + "/s.json", plane_scene());
    fs::create_directories(dir + "/stats");
    expect_bad_input(support::run_spectrace("render " + quoted(scene) + " -o " + quoted(dir + "/x.png") + " --stats " +
                                            quoted(dir + "/stats")),
                     {dir + "/stats", "not a directory"});
    EXPECT_EQ(files_in(dir), 2);  // s.json and the folder: no image, no temporary
}

TEST(Robustness, LineSpectraOffTheFloatGridEmit) {
    // 656.3 nm (hydrogen C) is not a float; 656.25 is. Both lines must light the plane, alike.
    auto luminance = [](const std::string& nm) {
        const Scene s = support::scene_from_json(plane_scene(R"({"lines": [[)" + nm + R"(, 1]]})"));
        return support::image_mean_luminance(render(support::device(), s).xyz);
    };
    const double off = luminance("656.3"), on = luminance("656.25");
    EXPECT_GT(on, 0.0);
    EXPECT_NEAR(off / on, 1.0, 0.02) << off << " against " << on;  // the CMFs change 1 % over 0.05 nm there
    for (const char* nm : {"486.1", "589.6"}) EXPECT_GT(luminance(nm), 0.0) << nm;
}

TEST(Robustness, ASceneWhoseLightsEmitNothingInRangeIsAWarning) {
    const std::string dir = support::temp_folder("dark");
    const std::string scene = write(dir + "/s.json", plane_scene(R"({"lines": [[820, 1]]})"));
    const auto r = support::run_spectrace("check " + quoted(scene));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("warning: " + scene + ": no light source emits between 380 and 780 nm"), std::string::npos)
        << r.output;
}

TEST(Robustness, ObjFilesThatCrashedOrWrappedAreRefusedWithTheReason) {
    const std::string dir = support::temp_folder("bad_obj");
    const std::string v = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    struct Case {
        const char* name;
        std::string obj;
        const char* phrase;
    };
    const Case cases[] = {
        {"normal out of range", v + "vn 0 0 1\nf 1//1 2//1 3//7\n", "missing normal"},
        {"index beyond int", v + "f 1 2 4294967299\n", "within int range"},
        {"index not an integer", v + "f 1 2 1e20\n", "within int range"},
        {"zero index", v + "f 0 1 2\n", "within int range"},
        {"empty", "", "the file is empty"},
        {"binary", std::string("v 0 0 0\n\0\x01\x02\x03", 12), "binary"},
        {"no faces", v, "no \"f\" lines"},
    };
    for (const Case& c : cases) {
        const std::string obj = write(dir + "/m.obj", c.obj);
        const std::string scene = write(dir + "/s.json", R"({"camera": {"position": [0, 0, 3], "look_at": [0, 0, 0]},
            "materials": {"w": {"type": "lambert"}},
            "shapes": [{"type": "mesh", "file": "m.obj", "material": "w"}]})");
        expect_bad_input(support::run_spectrace("check " + quoted(scene)), {scene, "/shapes/0/file", c.phrase});
    }
    fs::remove(dir + "/m.obj");
    fs::create_directories(dir + "/m.obj");  // a directory where the OBJ should be
    expect_bad_input(support::run_spectrace("check " + quoted(dir + "/s.json")), {"is a directory"});
}

TEST(Robustness, FilesThatAreNotFilesAreRefusedWithoutHanging) {
    const std::string dir = support::temp_folder("not_files");
    const std::string fifo = dir + "/fifo.json";
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    expect_bad_input(support::run_spectrace("check " + quoted(fifo)), {fifo, "not a regular file"});
    expect_bad_input(support::run_spectrace("check /dev/zero"), {"/dev/zero", "not a regular file"});
    fs::create_symlink(dir + "/loop_b", dir + "/loop_a");
    fs::create_symlink(dir + "/loop_a", dir + "/loop_b");
    expect_bad_input(support::run_spectrace("check " + quoted(dir + "/loop_a")), {dir + "/loop_a", "symbolic links"});
    // The same for a mesh.
    const std::string scene = write(dir + "/s.json", R"({"camera": {"position": [0, 0, 3], "look_at": [0, 0, 0]},
        "materials": {"w": {"type": "lambert"}},
        "shapes": [{"type": "mesh", "file": "/dev/zero", "material": "w"}]})");
    expect_bad_input(support::run_spectrace("check " + quoted(scene)), {"/shapes/0/file", "not a regular file"});
}

TEST(Robustness, NonFiniteFlagsAreRefused) {
    const std::string dir = support::temp_folder("nan_flags");
    const std::string scene = write(dir + "/s.json", plane_scene());
    for (const char* flag : {"--exposure nan", "--time nan", "--target-error nan", "--exposure inf", "--time inf"}) {
        const auto r = support::run_spectrace("render " + quoted(scene) + " " + flag + " -o " + quoted(dir + "/x.exr"));
        EXPECT_EQ(r.exit_code, 2) << flag << ": " << r.output;
        EXPECT_NE(r.output.find("finite"), std::string::npos) << r.output;
    }
    EXPECT_FALSE(fs::exists(dir + "/x.exr"));
}

TEST(Robustness, JsonErrorsNameTheFileAndThePointer) {
    const std::string dir = support::temp_folder("json_errors");
    const std::string overflow = write(dir + "/overflow.json", R"({"camera": {"position": [0, 0, 3], "look_at": [0, 0, 0]},
        "film": {"width": 1e400}, "materials": {}, "shapes": []})");
    expect_bad_input(support::run_spectrace("check " + quoted(overflow)), {overflow, "/film/width", "double range"});
    const std::string twice = write(dir + "/twice.json", R"({"camera": {"position": [0, 0, 3], "look_at": [0, 0, 0]},
        "film": {"width": 64}, "film": {"height": 480}, "materials": {}, "shapes": []})");
    expect_bad_input(support::run_spectrace("check " + quoted(twice)), {twice, "/film", "each key once"});
    const std::string nested = write(dir + "/nested.json", R"({"camera": {"position": [0, 0, 3], "look_at": [0, 0, 0]},
        "materials": {}, "shapes": [{"type": "sphere", "radius": 1, "radius": 2}]})");
    expect_bad_input(support::run_spectrace("check " + quoted(nested)), {"/shapes/0/radius", "each key once"});
    const std::string broken = write(dir + "/broken.json", R"({"camera": {"position": [0, 0, 3], "look_at": [0, 0)");
    expect_bad_input(support::run_spectrace("check " + quoted(broken)), {broken, "/camera/look_at", "valid JSON"});
}

TEST(Robustness, EmissionBeyondWhatFloatHoldsIsRefusedOnLoad) {
    const std::string dir = support::temp_folder("huge_light");
    std::string json = plane_scene();
    json.replace(json.find("\"scale\": 5"), 10, "\"scale\": 1e30");
    const std::string scene = write(dir + "/s.json", json);
    expect_bad_input(support::run_spectrace("check " + quoted(scene)), {scene, "/lights/0/scale", "at most 1e+20"});
}

TEST(Robustness, NoNonFinitePixelReachesAFile) {
    // A light near the brightest the format allows, a hair above the plane, and 64 stops of
    // exposure: float overflows in the colour conversion; the file must hold finite values only,
    // and the user is told.
    const std::string dir = support::temp_folder("overflow");
    std::string json = plane_scene();
    json.replace(json.find("\"scale\": 5"), 10, "\"scale\": 1e19");
    json.replace(json.find("[0, 1, 2]"), 9, "[0, 0, 0.01]");
    const std::string scene = write(dir + "/s.json", json);
    const auto r = support::run_spectrace("render " + quoted(scene) + " --exposure 64 --spectral -o " + quoted(dir + "/x.exr"));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("overflowed float"), std::string::npos) << r.output;
    auto in = OIIO::ImageInput::open(dir + "/x.exr");
    ASSERT_TRUE(in);
    std::vector<float> px(static_cast<std::size_t>(in->spec().image_pixels()) * static_cast<std::size_t>(in->spec().nchannels));
    ASSERT_TRUE(in->read_image(0, 0, 0, -1, OIIO::TypeDesc::FLOAT, px.data()));
    for (float v : px) ASSERT_TRUE(std::isfinite(v));
}

TEST(Robustness, OnlyTheDocumentedFormatsAreWritten) {
    const std::string dir = support::temp_folder("formats");
    const std::string scene = write(dir + "/s.json", plane_scene());
    for (const char* ext : {"hdr", "gif", "bmp", "ppm", "webp", "xyz"})
        expect_bad_input(support::run_spectrace("render " + quoted(scene) + " -o " + quoted(dir + "/x." + ext)),
                         {dir + "/x." + ext, ".exr, .png, .jpg, .jpeg, .tif or .tiff"});
    for (const char* ext : {"exr", "png", "jpg", "jpeg", "tif", "tiff", "PNG"}) {
        const std::string out = dir + "/ok." + ext;
        EXPECT_EQ(support::run_spectrace("render " + quoted(scene) + " -o " + quoted(out)).exit_code, 0) << ext;
        auto in = OIIO::ImageInput::open(out);
        ASSERT_TRUE(in) << ext;
        EXPECT_EQ(in->spec().width, 16) << ext;
    }
}

TEST(Robustness, TooMuchMemoryIsRefusedUpFrontWithTheNumbers) {
    const std::string dir = support::temp_folder("memory");
    const std::string scene = write(dir + "/s.json", plane_scene());
    const auto r = support::run_spectrace("render " + quoted(scene) + " --width 16384 --height 16384 --bins 1024 -o " +
                                          quoted(dir + "/x.png"));
    expect_bad_input(r, {scene, "/film", "fits in memory", "GiB"});
    EXPECT_FALSE(fs::exists(dir + "/x.png"));
}

TEST(Robustness, SandboxKeepsMeshesInsideTheScenesFolder) {
    const std::string dir = support::temp_folder("sandbox");
    fs::create_directories(dir + "/scene");
    write(dir + "/outside.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    write(dir + "/scene/inside.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    auto scene_with = [&](const std::string& file) {
        return write(dir + "/scene/s.json", R"({"camera": {"position": [0, 0, 3], "look_at": [0, 0, 0]},
            "materials": {"w": {"type": "lambert"}},
            "shapes": [{"type": "mesh", "file": ")" + file + R"(", "material": "w"}]})");
    };
    EXPECT_EQ(support::run_spectrace("check --sandbox " + quoted(scene_with("inside.obj"))).exit_code, 0);
    for (const std::string outside : {std::string("../outside.obj"), dir + "/outside.obj"}) {
        const std::string scene = scene_with(outside);
        EXPECT_EQ(support::run_spectrace("check " + quoted(scene)).exit_code, 0) << "without --sandbox any file is read";
        expect_bad_input(support::run_spectrace("check --sandbox " + quoted(scene)), {"/shapes/0/file", "--sandbox"});
    }
}

TEST(Robustness, CoincidentDielectricSurfacesAreRefused) {
    const std::string dir = support::temp_folder("coincident");
    const std::string glass = R"({"camera": {"position": [0, 0, 5], "look_at": [0, 0, 0]},
        "materials": {"g": {"type": "dielectric", "ior": 1.5}, "h": {"type": "dielectric", "ior": 1.33}},
        "shapes": [SHAPE, SHAPE2]})";
    const char* pairs[][2] = {
        {R"({"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "g"})", R"({"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "h"})"},
        {R"({"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "g"})", R"({"type": "plane", "point": [3, 0, 1], "normal": [0, -2, 0], "material": "g"})"},
        {R"({"type": "box", "size": [1, 2, 3], "material": "g"})", R"({"type": "box", "size": [1, 2, 3], "material": "h"})"},
        {R"({"type": "prism", "apex": 60, "side": 1, "length": 1, "material": "g"})", R"({"type": "prism", "apex": 60, "side": 1, "length": 1, "material": "g"})"},
    };
    for (const auto& p : pairs) {
        std::string json = glass;
        json.replace(json.find("SHAPE2"), 6, p[1]);
        json.replace(json.find("SHAPE"), 5, p[0]);
        const std::string scene = write(dir + "/s.json", json);
        expect_bad_input(support::run_spectrace("check " + quoted(scene)), {scene, "/shapes/1", "coincides with /shapes/0"});
    }
    auto with = [&](const std::string& a, const std::string& b) {
        std::string json = glass;
        json.replace(json.find("SHAPE2"), 6, b);
        json.replace(json.find("SHAPE"), 5, a);
        return write(dir + "/s.json", json);
    };
    // Were accepted (#28): spheres one float ulp apart (the same surface in float32), two glass
    // boxes side by side sharing part of a face, a glass mesh with a triangle twice.
    const std::string ulp = with(pairs[0][0], R"({"type": "sphere", "center": [0, 0, 0], "radius": 1.00000012, "material": "h"})");
    expect_bad_input(support::run_spectrace("check " + quoted(ulp)), {ulp, "/shapes/1", "coincides with /shapes/0"});
    const std::string box = R"({"type": "box", "size": [1, 1, 1], "material": "g", "transform": {"translate": [X, 0.2, 0]}})";
    auto box_at = [&](const char* x) {
        std::string b = box;
        return b.replace(b.find('X'), 1, x);
    };
    const std::string shared = with(box_at("0"), box_at("1"));
    expect_bad_input(support::run_spectrace("check " + quoted(shared)), {shared, "/shapes/1", "shares a face with /shapes/0"});
    const std::string twice = with(R"({"type": "mesh", "material": "g", "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]],
        "indices": [[0, 1, 2], [0, 1, 3], [2, 1, 0], [0, 2, 3]]})", R"({"type": "plane", "point": [0, -1, 0], "normal": [0, 1, 0], "material": "g"})");
    expect_bad_input(support::run_spectrace("check " + quoted(twice)), {twice, "/shapes/0", "triangles 0 and 2 are the same"});
    // Apart, or one of them not a dielectric: fine (a sphere 1e-3 larger; boxes with a gap; boxes
    // on one plane but side by side along it, touching nowhere).
    for (const std::string& fine : {with(pairs[0][0], R"({"type": "sphere", "center": [0, 0, 0], "radius": 1.001, "material": "h"})"),
                                    with(box_at("0"), box_at("1.01")), with(box_at("0"), R"({"type": "box", "size": [1, 1, 1], "material": "g", "transform": {"translate": [1, 3, 0]}})")})
        EXPECT_EQ(support::run_spectrace("check " + quoted(fine)).exit_code, 0) << fine;
}

TEST(Robustness, SceneScalesBeyondFloat32AreRefusedOrWarnedAbout) {
    const std::string dir = support::temp_folder("scales");
    auto ground = [&](const std::string& r) {
        return write(dir + "/s.json", R"({"camera": {"position": [0, 1, 5], "look_at": [0, 0, 0]},
            "materials": {"w": {"type": "lambert"}},
            "shapes": [{"type": "sphere", "center": [0, -)" + r + R"(, 0], "radius": )" + r + R"(, "material": "w"}],
            "lights": [{"type": "point", "position": [2, 4, 3], "spectrum": {"illuminant": "D65"}}]})");
    };
    // Measured: a ground sphere renders right up to a radius 1e5 times its distance from the camera.
    const auto fine = support::run_spectrace("check " + quoted(ground("1e4")));
    EXPECT_EQ(fine.exit_code, 0) << fine.output;
    EXPECT_EQ(fine.output.find("warning"), std::string::npos) << fine.output;
    const auto warned = support::run_spectrace("check " + quoted(ground("1e6")));
    EXPECT_EQ(warned.exit_code, 0) << warned.output;
    EXPECT_NE(warned.output.find("warning: " + dir + "/s.json: /shapes/0: a sphere of radius 1e+06"), std::string::npos)
        << warned.output;
    expect_bad_input(support::run_spectrace("check " + quoted(ground("1e30"))), {"/shapes/0", "at most 1e+15"});
}
