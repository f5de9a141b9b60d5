// Bad input: every class gives exit code 2, a message naming the file and the JSON path, and no
// output file is created or changed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "scene/scene_loader.h"
#include "test_support.h"
#include "util/errors.h"

using namespace spectrace;

namespace {

const char* kGood = R"({
  "camera": {"position": [0, 0, 5], "look_at": [0, 0, 0], "fov": 40},
  "film": {"width": 8, "height": 6},
  "render": {"spp": 1},
  "materials": {"m": {"type": "phong", "kd": 0.5, "ks": 0.2, "exponent": 10}},
  "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"}],
  "lights": [{"type": "point", "position": [2, 2, 2], "spectrum": {"illuminant": "D65"}}]
})";

std::string with(const std::string& from, const std::string& to) {
    std::string s = kGood;
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
}

const char* kPointLight = R"({"type": "point", "position": [2, 2, 2], "spectrum": {"illuminant": "D65"}})";

// A beam light with the given "polarisation" value.
std::string beam_with(const std::string& polarisation) {
    return R"({"type": "beam", "center": [-3, 0, 0], "direction": [1, 0, 0], "radius": 0.1, "spectrum": {"illuminant": "D65"},
               "polarisation": )" + polarisation + "}";
}

struct BadCase {
    const char* name;
    std::string json;
    const char* path;      // the JSON path the message must name
    const char* expected;  // a phrase of what was expected
};

std::vector<BadCase> bad_cases() {
    return {
        {"unknown_key", with(R"("fov": 40})", R"("fov": 40, "zoom": 2})"), "/camera/zoom", "unknown key"},
        {"wrong_type", with(R"("radius": 1)", R"("radius": "big")"), "/shapes/0/radius", "a number"},
        {"missing_key", with(R"("radius": 1, )", ""), "/shapes/0", "missing required key \"radius\""},
        {"negative_radius", with(R"("radius": 1)", R"("radius": -1)"), "/shapes/0/radius", "(0, inf]"},
        {"fov_too_large", with(R"("fov": 40)", R"("fov": 180)"), "/camera/fov", "(0, 180)"},
        {"fov_zero", with(R"("fov": 40)", R"("fov": 0)"), "/camera/fov", "(0, 180)"},
        {"zero_width", with(R"("width": 8)", R"("width": 0)"), "/film/width", "integer in [1, 16384]"},
        {"negative_exponent", with(R"("exponent": 10)", R"("exponent": -3)"), "/materials/m/exponent", "[0, 10000000]"},
        {"unknown_material", with(R"("material": "m")", R"("material": "glass")"), "/shapes/0/material", "name of a material"},
        {"bad_spectrum", with(R"({"illuminant": "D65"})", R"({"illuminant": "D50"})"), "/lights/0/spectrum/illuminant", "\"D65\" or \"A\""},
        {"reflectance_above_one", with(R"("kd": 0.5)", R"("kd": 1.5)"), "/materials/m/kd", "[0, 1]"},
        {"glossy_over_one", with(R"({"type": "phong", "kd": 0.5, "ks": 0.2, "exponent": 10})",
                                 R"({"type": "glossy", "diffuse": 0.5, "specular": 0.6})"),
         "/materials/m/specular", "diffuse + specular <= 1"},
        {"retro_over_one", with(R"({"type": "phong", "kd": 0.5, "ks": 0.2, "exponent": 10})",
                                R"({"type": "retroreflective", "diffuse": {"rgb": [0.1, 0.2, 0.6]}, "retro": 0.5})"),
         "/materials/m/retro", "diffuse + retro <= 1"},
        {"transmission_over_one", with(R"({"type": "phong", "kd": 0.5, "ks": 0.2, "exponent": 10})",
                                       R"({"type": "diffuse_transmission", "reflectance": 0.6, "transmittance": 0.6})"),
         "/materials/m/transmittance", "reflectance + transmittance <= 1"},
        {"mixed_over_one", with(R"({"type": "phong", "kd": 0.5, "ks": 0.2, "exponent": 10})",
                                R"({"type": "mixed_transmission", "diffuse_transmittance": 0.3, "specular_transmittance": 0.8})"),
         "/materials/m/specular_transmittance", "diffuse_transmittance + specular_transmittance <= 1"},
        {"light_paths_zero", with(R"("spp": 1})", R"("spp": 1, "light_paths": 0})"), "/render/light_paths", "(0, 1]"},
        {"light_paths_above_one", with(R"("spp": 1})", R"("spp": 1, "light_paths": 2})"), "/render/light_paths", "(0, 1]"},
        {"not_json", "{ this is not json", "/", "valid JSON"},
        {"polariser_axis_zero", with(R"({"type": "phong", "kd": 0.5, "ks": 0.2, "exponent": 10})",
                                     R"({"type": "polariser", "axis": [0, 0, 0]})"),
         "/materials/m/axis", "a non-zero vector"},
        {"polariser_blocks_more_than_it_passes",
         with(R"({"type": "phong", "kd": 0.5, "ks": 0.2, "exponent": 10})",
              R"({"type": "polariser", "axis": [1, 0, 0], "transmittance": 0.5, "blocked": 0.6})"),
         "/materials/m/blocked", "in [0, transmittance]"},
        {"polariser_above_one", with(R"({"type": "phong", "kd": 0.5, "ks": 0.2, "exponent": 10})",
                                     R"({"type": "polariser", "axis": [1, 0, 0], "transmittance": 1.2})"),
         "/materials/m/transmittance", "in [0, 1]"},
        {"beam_angle_not_finite", with(kPointLight, beam_with(R"({"linear": 1e300})")), "/lights/0/polarisation/linear",
         "a finite angle in degrees"},
        {"beam_both_forms", with(kPointLight, beam_with(R"({"linear": 10, "stokes": [1, 0, 0, 0]})")),
         "/lights/0/polarisation", "either \"linear\""},
        {"beam_stokes_unphysical", with(kPointLight, beam_with(R"({"stokes": [1, 0.8, 0.8, 0]})")),
         "/lights/0/polarisation/stokes", "S1^2 + S2^2 + S3^2 <= S0^2"},
        {"beam_stokes_no_intensity", with(kPointLight, beam_with(R"({"stokes": [0, 0, 0, 0]})")),
         "/lights/0/polarisation/stokes/0", "S0 > 0"},
        {"beam_stokes_short", with(kPointLight, beam_with(R"({"stokes": [1, 0, 0]})")), "/lights/0/polarisation/stokes",
         "four numbers"},
        {"polarisation_mode", with(R"("spp": 1})", R"("spp": 1, "polarisation": "partly"})"), "/render/polarisation",
         "\"auto\", \"on\" or \"off\""},
        {"polarisation_off_with_a_polariser",
         with(R"("render": {"spp": 1},
  "materials": {"m": {"type": "phong", "kd": 0.5, "ks": 0.2, "exponent": 10}})",
              R"("render": {"spp": 1, "polarisation": "off"},
  "materials": {"m": {"type": "polariser", "axis": [0, 1, 0]}})"),
         "/render/polarisation", "material \"m\" is a polariser"},
    };
}

}  // namespace

TEST(SceneErrors, GoodSceneLoads) {
    const Scene s = support::scene_from_json(kGood);
    EXPECT_EQ(s.shapes.size(), 1u);
    EXPECT_EQ(s.film.width, 8);
}

TEST(SceneErrors, EachBadInputNamesFileAndPath) {
    for (const auto& c : bad_cases()) {
        try {
            parse_scene(c.json, "bad.json");
            ADD_FAILURE() << c.name << ": no error";
        } catch (const InputError& e) {
            const std::string msg = e.what();
            EXPECT_EQ(msg.rfind("bad.json: ", 0), 0u) << c.name << ": " << msg;
            EXPECT_NE(msg.find(std::string(" ") + c.path + ":"), std::string::npos) << c.name << ": " << msg;
            EXPECT_NE(msg.find(c.expected), std::string::npos) << c.name << ": " << msg;
        }
    }
}

TEST(SceneErrors, CommandLineExitsWithTwoAndLeavesOutputsAlone) {
    const std::string dir = support::temp_folder("scene_errors");
    const std::string existing = dir + "/existing.png";
    {
        std::ofstream(existing) << "precious";
    }
    for (const auto& c : bad_cases()) {
        const std::string scene = dir + "/" + c.name + ".json";
        std::ofstream(scene) << c.json;
        for (const std::string out : {existing, dir + "/new.png"}) {
            const auto r = support::run_spectrace("render '" + scene + "' -o '" + out + "'");
            EXPECT_EQ(r.exit_code, 2) << c.name << ": " << r.output;
            EXPECT_NE(r.output.find(scene), std::string::npos) << c.name << ": " << r.output;
            EXPECT_NE(r.output.find(c.path), std::string::npos) << c.name << ": " << r.output;
        }
        EXPECT_FALSE(std::filesystem::exists(dir + "/new.png")) << c.name;
    }
    std::ifstream in(existing);
    std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(content, "precious");
    // Only the files the test wrote: no temporary image left behind.
    int files = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.path().extension() == ".png";
    EXPECT_EQ(files, 1);
}

TEST(SceneErrors, UnreadableFile) {
    const auto r = support::run_spectrace("render /nonexistent/scene.json -o /tmp/never.png");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("/nonexistent/scene.json: /: expected a readable scene file"), std::string::npos) << r.output;
}

TEST(SceneErrors, BadFlagsExitWithTwo) {
    const std::string dir = support::temp_folder("bad_flags");
    const std::string scene = dir + "/s.json";
    std::ofstream(scene) << kGood;
    EXPECT_EQ(support::run_spectrace("render '" + scene + "' --spp 0").exit_code, 2);
    EXPECT_EQ(support::run_spectrace("render '" + scene + "' --bins 5000").exit_code, 2);
    EXPECT_EQ(support::run_spectrace("render '" + scene + "' -o '" + dir + "/x.png' --display Nope").exit_code, 2);
    EXPECT_EQ(support::run_spectrace("render '" + scene + "' -o '" + dir + "/x.xyz'").exit_code, 2);
    EXPECT_EQ(support::run_spectrace("render '" + scene + "' --polarisation sometimes").exit_code, 2);
    // Polarisation off where a polariser needs it: refused, naming the material.
    const std::string sheet = dir + "/sheet.json";
    std::string json = kGood;
    const std::string phong = R"({"type": "phong", "kd": 0.5, "ks": 0.2, "exponent": 10})";
    json.replace(json.find(phong), phong.size(), R"({"type": "polariser", "axis": [0, 1, 0]})");
    std::ofstream(sheet) << json;
    const support::CommandResult off = support::run_spectrace("render '" + sheet + "' --polarisation off -o '" + dir + "/x.png'");
    EXPECT_EQ(off.exit_code, 2);
    EXPECT_NE(off.output.find("--polarisation off: material \"m\" is a polariser"), std::string::npos) << off.output;
    EXPECT_FALSE(std::filesystem::exists(dir + "/x.png"));
}
