// `spectrace compare`: CIEDE2000 against its published test data, and the figures on images with
// a known difference.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <OpenImageIO/imageio.h>
#include <nlohmann/json.hpp>

#include "app/compare.h"
#include "color/delta_e.h"
#include "test_support.h"

using namespace spectrace;

namespace {

// A constant image of `value` in every channel, tagged with a colour space.
std::string constant_exr(const std::string& path, int w, int h, float value, const char* colorspace) {
    OIIO::ImageSpec spec(w, h, 3, OIIO::TypeDesc::FLOAT);
    spec.attribute("spectrace:colorSpace", colorspace);
    std::vector<float> px(static_cast<std::size_t>(w * h * 3), value);
    auto out = OIIO::ImageOutput::create(path);
    EXPECT_TRUE(out && out->open(path, spec) && out->write_image(OIIO::TypeDesc::FLOAT, px.data()) && out->close());
    return path;
}

}  // namespace

TEST(Compare, DeltaE2000MatchesSharmasTestData) {
    // Sharma, Wu and Dalal (2005), Table 1, pairs 1, 7, 17 and 25.
    struct Pair { Lab a, b; double de; };
    const Pair pairs[] = {
        {{50, 2.6772, -79.7751}, {50, 0, -82.7485}, 2.0425},
        {{50, 0, 0}, {50, -1, 2}, 2.3669},
        {{50, 2.5, 0}, {73, 25, -18}, 27.1492},
        {{60.2574, -34.0099, 36.2677}, {60.4626, -34.1751, 39.4387}, 1.2644},
    };
    for (const Pair& p : pairs) {
        EXPECT_NEAR(delta_e2000(p.a, p.b), p.de, 1e-4);
        EXPECT_NEAR(delta_e2000(p.b, p.a), p.de, 1e-4);  // symmetric
    }
    EXPECT_EQ(delta_e2000({50, 10, 10}, {50, 10, 10}), 0.0);
}

TEST(Compare, KnownDifferenceInXyz) {
    // 0.6 against 0.5 everywhere, both in CIE XYZ: RMSE 0.1, relMSE 0.01 / (0.25 + 0.05^2), max 0.1.
    const std::string dir = support::temp_folder("compare");
    const ColorPipeline color;
    const auto a = constant_exr(dir + "/a.exr", 8, 4, 0.6f, "CIE-XYZ-D65"), b = constant_exr(dir + "/b.exr", 8, 4, 0.5f, "CIE-XYZ-D65");
    const ImageDifference d = compare_images(a, b, color);
    EXPECT_EQ(d.space, "CIE XYZ (scene-linear)");
    EXPECT_NEAR(d.rmse, 0.1, 1e-5);
    EXPECT_NEAR(d.relmse, 0.01 / (0.25 + 0.0025), 1e-5);
    EXPECT_NEAR(d.max_abs, 0.1, 1e-5);
    EXPECT_GT(d.mean_delta_e, 1.0);
    const ImageDifference same = compare_images(a, a, color);
    EXPECT_EQ(same.rmse, 0.0);
    EXPECT_EQ(same.mean_delta_e, 0.0);
}

TEST(Compare, CommandPrintsJsonAndRefusesMismatchedSizes) {
    const std::string dir = support::temp_folder("compare_cli");
    const auto a = constant_exr(dir + "/a.exr", 8, 4, 0.6f, "ACEScg"), b = constant_exr(dir + "/b.exr", 8, 4, 0.5f, "ACEScg");
    const auto r = support::run_spectrace("compare '" + a + "' '" + b + "' --json");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto j = nlohmann::json::parse(r.output);
    EXPECT_GT(j["rmse"].get<double>(), 0.0);
    EXPECT_NEAR(j["relative_error"].get<double>(), std::sqrt(j["relmse"].get<double>()), 1e-12);
    const auto c = constant_exr(dir + "/c.exr", 4, 4, 0.5f, "ACEScg");
    const auto bad = support::run_spectrace("compare '" + c + "' '" + b + "'");
    EXPECT_EQ(bad.exit_code, 2) << bad.output;
    EXPECT_NE(bad.output.find("expected an image of 8x4 pixels"), std::string::npos) << bad.output;
}
