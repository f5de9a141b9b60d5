// Time budgets, kept to 5 %, and a mesh load that must not be quadratic: wall-clock assertions, run alone (RUN_SERIAL, tests/CMakeLists.txt)
// so that no other test shares the machine's two cores with them.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>

#include "geometry/mesh.h"
#include "render/error_estimate.h"
#include "render/renderer.h"
#include "test_support.h"

using namespace spectrace;

namespace {

Scene small(const char* name, int width, int height, std::uint32_t seed) {
    Scene s = support::shipped_scene(name, width, height, 16);
    s.render.seed = seed;
    return s;
}

double true_error(const RenderResult& r, const RenderResult& reference) {
    return error_against(r.xyz, reference.xyz, r.width, r.height).relative;
}

}  // namespace

TEST(TimeBudget, ATimeBudgetWithoutASampleCountIsKeptToFivePercent) {
    // --time without --spp: no sample cap, and the render stops within half a pass of the budget
    // (passes of this small image are milliseconds, so well inside 5 %).
    Scene s = small("phong-spheres", 64, 40, 1);
    RenderControls timed;
    timed.time_budget_s = 1.0;
    EXPECT_EQ(stop_rules(s, timed).spp, StopRules::kNoSampleCap);
    const RenderResult r = render(support::device(), s, timed);
    EXPECT_EQ(r.stats.stop_reason, StopReason::Time);
    EXPECT_GT(r.stats.samples, s.render.spp);  // the scene's 16 spp is no cap here
    EXPECT_NEAR(r.stats.render_seconds, 1.0, 0.05);
    // With a sample count the count still caps it.
    timed.spp = 16;
    EXPECT_EQ(stop_rules(s, timed).spp, 16);
}

TEST(TimeBudget, ATimeBudgetCutsLongPassesIntoSlices) {
    // Passes longer than 2 % of the budget go in slices of about 1 % of it, and the budget is
    // checked after each: the render ends within 5 % of it even when one pass is a large share;
    // a pass cut short leaves its first pixels one sample ahead, each divided by its own count,
    // so the image keeps its estimated error against a reference.
    Scene s = small("cornell-spectral", 40, 40, 3);
    s.film.width = s.film.height = 128;
    const RenderResult reference = render(support::device(), [&] {
        Scene r = s;
        r.render.spp = 128;
        r.render.seed = 1000;
        return r;
    }());
    RenderControls timed;
    timed.time_budget_s = 1.0;
    const RenderResult r = render(support::device(), s, timed);
    EXPECT_EQ(r.stats.stop_reason, StopReason::Time);
    EXPECT_NEAR(r.stats.render_seconds, 1.0, 0.05);
    ASSERT_GE(r.stats.samples, 2) << "the machine is too slow for this test's budget";
    EXPECT_GE(r.stats.mean_samples, r.stats.samples);
    EXPECT_LT(r.stats.mean_samples, r.stats.samples + 1);
    EXPECT_LT(true_error(r, reference), 1.3 * r.stats.relative_error);
}

TEST(MeshLoading, AFaceOfAHundredThousandCornersLoadsInLinearTime) {
    // The reported face (a disc with a thin wedge cut out, from its centre) took 26 s in
    // tinyobjloader's quadratic ear clipping; a fan takes it in well under a second.
    const std::string dir = support::temp_folder("hundred-thousand-corners");
    {
        std::ofstream f(dir + "/fan.obj");
        const int n = 100000;
        f << "v 0 0 0\n";
        for (int i = 0; i < n; ++i) f << "v " << std::cos(2 * M_PI * i / n) << " " << std::sin(2 * M_PI * i / n) << " 0\n";
        f << "f";
        for (int i = 1; i <= n + 1; ++i) f << " " << i;
        f << "\n";
    }
    const auto start = std::chrono::steady_clock::now();
    const TriangleMesh mesh = load_obj(dir + "/fan.obj", "scene.json", "shapes[0].file");
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(mesh.triangles.size() + mesh.skipped_degenerate, 99999u);
    EXPECT_LT(seconds, 2.0);
}
