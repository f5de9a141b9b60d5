// Ctrl-C and SIGTERM during a render: what had accumulated is written. The signal is sent after a
// wall-clock delay, so this runs alone (RUN_SERIAL, tests/CMakeLists.txt).
#include <gtest/gtest.h>

#include <fstream>

#include <OpenImageIO/imageio.h>
#include <nlohmann/json.hpp>

#include "test_support.h"

using namespace spectrace;

namespace {

const std::string kScene = SPECTRACE_SOURCE_DIR "/scenes/phong-spheres.json";

}  // namespace

TEST(Interrupt, InterruptWritesWhatHasAccumulatedAndSaysSo) {
    // Ctrl-C (SIGINT), SIGTERM, SIGHUP (a closed terminal; it lost every sample before) and
    // SIGQUIT finish the current pass, write the image and the statistics marked as interrupted,
    // and exit with 128 + the signal. timeout(1) sends its signal twice
    // (to the process, then to its group): PoCL's compiler (LLVM) once had handlers of its own in
    // the way, and such a pair then killed a render now and then with nothing written
    // (render/interrupt.cpp: measured on the old code, 1 to 4 renders in 12 lost); three tries of
    // each signal catch that more often than not.
    const std::string dir = support::temp_folder("interrupt");
    // The kernels built first, so that the signal arrives during the passes.
    ASSERT_EQ(support::run_spectrace("render '" + kScene + "' --spp 1 --width 64 --height 40 -q -o '" + dir + "/warm.png'").exit_code, 0);
    for (const auto& [signal, code] : {std::pair{"INT", 130}, std::pair{"TERM", 143}, std::pair{"HUP", 129}, std::pair{"QUIT", 131}}) {
        const int attempts = code == 130 || code == 143 ? 3 : 1;
        for (int attempt = 0; attempt < attempts; ++attempt) {
            const std::string name = dir + "/x" + signal + std::to_string(attempt);
            const std::string out = name + ".exr", stats = name + ".json";
            const auto r = support::run_spectrace("render '" + kScene + "' --spp 1000000 --width 64 --height 40 -q -o '" + out +
                                                      "' --stats '" + stats + "'",
                                                  std::string("timeout --preserve-status -s ") + signal + " 2");
            EXPECT_EQ(r.exit_code, code) << r.output;
            ASSERT_NE(r.output.find("stopped on interrupted"), std::string::npos) << signal << " " << attempt << ": " << r.output;
            std::ifstream in(stats);
            const auto j = nlohmann::json::parse(in);
            EXPECT_TRUE(j["interrupted"].get<bool>());
            EXPECT_GE(j["samples_per_pixel"].get<int>(), 1);
            auto image = OIIO::ImageInput::open(out);
            ASSERT_TRUE(image) << out;
            EXPECT_NE(image->spec().get_string_attribute("spectrace:interrupted").find("true"), std::string::npos);
        }
    }
}

TEST(Interrupt, AClosedStdoutStopsTheRenderAndSavesIt) {
    // `spectrace render ... | head -1`: the progress line after head left is a failed write; the
    // render stops after that pass and writes what it has (SIGPIPE killed it, and lost it, before).
    const std::string dir = support::temp_folder("interrupt_pipe");
    const std::string out = dir + "/p.exr", stats = dir + "/p.json";
    const auto r = support::run_spectrace("render '" + kScene + "' --spp 1000000 --width 64 --height 40 -o '" + out + "' --stats '" +
                                          stats + "' | head -c 1 > /dev/null");
    std::ifstream in(stats);
    ASSERT_TRUE(in) << r.output;
    const auto j = nlohmann::json::parse(in);
    EXPECT_TRUE(j["interrupted"].get<bool>());
    EXPECT_GE(j["samples_per_pixel"].get<int>(), 1);
    EXPECT_TRUE(OIIO::ImageInput::open(out)) << out;
}
