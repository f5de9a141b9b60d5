// Inputs from outside that are not scenes (#28): images that `spectrace compare` reads and masks,
// and the --shard argument. A NaN never reads as a match, a special file never hangs, a number
// never wraps.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <sys/stat.h>

#include <OpenImageIO/imageio.h>

#include "test_support.h"

namespace {

const std::string kScene = SPECTRACE_SOURCE_DIR "/scenes/lambert-d65.json";

void write_exr(const std::string& path, int w, int h, int channels, float value) {
    OIIO::ImageSpec spec(w, h, channels, OIIO::TypeDesc::FLOAT);
    std::vector<float> px(static_cast<std::size_t>(w * h * channels), value);
    auto out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out && out->open(path, spec) && out->write_image(OIIO::TypeDesc::FLOAT, px.data()) && out->close());
}

}  // namespace

TEST(UntrustedInputs, CompareRefusesNonFinitePixelsAndSpecialFiles) {
    const std::string dir = spectrace::support::temp_folder("untrusted_compare");
    write_exr(dir + "/a.exr", 8, 6, 3, 0.5f);
    write_exr(dir + "/nan.exr", 8, 6, 3, std::nanf(""));
    write_exr(dir + "/inf.exr", 8, 6, 3, INFINITY);
    for (const char* bad : {"nan.exr", "inf.exr"}) {
        // A NaN reference gave relmse 0, exit 0: a perfect match.
        const auto r = spectrace::support::run_spectrace("compare '" + dir + "/a.exr' '" + dir + "/" + bad + "'");
        EXPECT_EQ(r.exit_code, 2) << r.output;
        EXPECT_NE(r.output.find("NaN or infinite"), std::string::npos) << r.output;
    }
    const std::string fifo = dir + "/pipe.exr";
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    for (const std::string& special : {fifo, std::string("/dev/zero")}) {
        const auto r = spectrace::support::run_spectrace("compare '" + dir + "/a.exr' '" + special + "'", "timeout 20");
        EXPECT_EQ(r.exit_code, 2) << special << ": " << r.output;  // hung before (124 under timeout)
        EXPECT_NE(r.output.find("not a regular file"), std::string::npos) << r.output;
    }
}

TEST(UntrustedInputs, CompareTakesAOneChannelMask) {
    const std::string dir = spectrace::support::temp_folder("untrusted_mask");
    write_exr(dir + "/a.exr", 8, 6, 3, 0.5f);
    write_exr(dir + "/b.exr", 8, 6, 3, 0.25f);
    write_exr(dir + "/mask.exr", 8, 6, 1, 1.0f);
    const auto r = spectrace::support::run_spectrace("compare '" + dir + "/a.exr' '" + dir + "/b.exr' --mask '" + dir + "/mask.exr'");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("48 pixels of mask"), std::string::npos) << r.output;
}

TEST(UntrustedInputs, ShardNumbersAreDigitsSlashDigits) {
    const std::string dir = spectrace::support::temp_folder("untrusted_shard");
    // 4294967297/4294967298 rendered as 1/2 (int wrap); " 1 / 4" and "+1/4" were accepted.
    for (const char* bad : {"4294967297/4294967298", " 1 / 4", "+1/4", "1/4x", "-0/4", "4/4", "1/0", "1", "/4"}) {
        const auto r = spectrace::support::run_spectrace("render '" + kScene + "' --width 2 --height 2 --spp 4 -q --shard '" +
                                                         std::string(bad) + "' -o '" + dir + "/x.film'");
        EXPECT_EQ(r.exit_code, 2) << "'" << bad << "': " << r.output;
        EXPECT_NE(r.output.find("expected K/N"), std::string::npos) << r.output;
    }
    const auto ok = spectrace::support::run_spectrace("render '" + kScene + "' --width 2 --height 2 --spp 4 -q --shard 1/4 -o '" +
                                                      dir + "/ok.film'");
    EXPECT_EQ(ok.exit_code, 0) << ok.output;
}

TEST(UntrustedInputs, OutputsNeverOverwriteInputs) {
    const std::string dir = spectrace::support::temp_folder("untrusted_outputs");
    std::filesystem::copy_file(kScene, dir + "/scene.json");
    const std::string scene = dir + "/scene.json", small = " --width 2 --height 2 --spp 2 -q ";
    const auto before = std::filesystem::file_size(scene);
    // --stats naming the scene replaced it; -o and --stats naming one file left a JSON named .exr.
    for (const std::string& args : {"render '" + scene + "'" + small + "-o '" + dir + "/a.png' --stats '" + scene + "'",
                                    "render '" + scene + "'" + small + "-o '" + dir + "/x.exr' --stats '" + dir + "/./x.exr'",
                                    "convergence '" + scene + "' --width 2 --height 2 --spp 2 --csv '" + scene + "'"}) {
        const auto r = spectrace::support::run_spectrace(args);
        EXPECT_EQ(r.exit_code, 2) << args << ": " << r.output;
        EXPECT_NE(r.output.find("would"), std::string::npos) << r.output;
    }
    EXPECT_EQ(std::filesystem::file_size(scene), before);
    EXPECT_FALSE(std::filesystem::exists(dir + "/x.exr"));
    // A merge's --stats naming one of its films destroyed it.
    ASSERT_EQ(spectrace::support::run_spectrace("render '" + scene + "'" + small + "--shard 0/1 -o '" + dir + "/a.film'").exit_code, 0);
    const auto film_bytes = std::filesystem::file_size(dir + "/a.film");
    const auto m = spectrace::support::run_spectrace("merge '" + dir + "/a.film' -o '" + dir + "/m.exr' --stats '" + dir + "/a.film'");
    EXPECT_EQ(m.exit_code, 2) << m.output;
    EXPECT_EQ(std::filesystem::file_size(dir + "/a.film"), film_bytes);
}

TEST(UntrustedInputs, ALegalLongOutputNameIsWritten) {
    // A 250-byte name is legal (NAME_MAX 255); its temporary name was longer and failed after the render.
    const std::string dir = spectrace::support::temp_folder("untrusted_long");
    const std::string name = std::string(246, 'n') + ".png";
    const auto r = spectrace::support::run_spectrace("render '" + kScene + "' --width 2 --height 2 --spp 2 -q -o '" + dir + "/" + name + "'");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + name));
}

TEST(UntrustedInputs, NulBytesInScenesAndFileNamesAreRefused) {
    const std::string dir = spectrace::support::temp_folder("untrusted_nul");
    // Trailing NUL and garbage after a scene were accepted: the parser stopped at the NUL.
    std::ofstream(dir + "/nul.json", std::ios::binary)
        << std::string(R"({"camera": {"position": [0, 0, 5], "look_at": [0, 0, 0]}, "materials": {}, "shapes": []})") + '\0' + "garbage";
    const auto r = spectrace::support::run_spectrace("check '" + dir + "/nul.json'");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("NUL byte at offset 88"), std::string::npos) << r.output;
    // A NUL inside an OBJ name opened the name's prefix.
    std::ofstream(dir + "/tri.obj") << "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nf 1 2 3\n";
    std::ofstream(dir + "/mesh.json") << R"({"camera": {"position": [0, 0, 3], "look_at": [0, 0, 0]},
      "materials": {"m": {"type": "lambert"}}, "shapes": [{"type": "mesh", "file": "tri.obj\u0000.txt", "material": "m"}]})";
    const auto m = spectrace::support::run_spectrace("check '" + dir + "/mesh.json'");
    EXPECT_EQ(m.exit_code, 2) << m.output;
    EXPECT_NE(m.output.find("NUL"), std::string::npos) << m.output;
}
