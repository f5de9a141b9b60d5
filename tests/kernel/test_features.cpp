// Kernel specialisation: which features a scene turns on, which bins it traces, and that the
// specialised kernel gives the generic kernel's image.
#include <gtest/gtest.h>

#include <filesystem>

#include "render/features.h"
#include "render/renderer.h"
#include "scene/scene_loader.h"
#include "test_support.h"

using namespace spectrace;

namespace {

// A green "line" lamp: a table that is zero outside 540-560 nm.
const char* kNarrowBand = R"({
  "camera": {"position": [0, 1, 3], "look_at": [0, 0, 0]},
  "film": {"width": 24, "height": 16},
  "spectral": {"range": [380, 780], "bins": 64},
  "render": {"spp": 4},
  "materials": {"w": {"type": "lambert", "reflectance": 0.8}},
  "shapes": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "w"}],
  "lights": [{"type": "point", "position": [0, 2, 0],
              "spectrum": {"table": [[539, 0], [540, 1], [560, 1], [561, 0]]}, "scale": 5}]
})";

}  // namespace

TEST(Features, FollowTheScene) {
    const Scene s = load_scene(SPECTRACE_SOURCE_DIR "/scenes/phong-spheres.json");
    const Features f = analyse_features(s);
    EXPECT_TRUE(f.sphere && f.plane && f.phong && f.lambert && f.mirror && f.point_light && f.ambient && f.background);
    EXPECT_FALSE(f.rectangle);
    const Features g = Features::generic(1, false);
    EXPECT_TRUE(g.rectangle);
    EXPECT_EQ(f.build_options(), analyse_features(load_scene(SPECTRACE_SOURCE_DIR "/scenes/phong-spheres.json")).build_options());
    for (const char* bad : {"fast-relaxed-math", "finite-math-only", "unsafe-math"}) {
        EXPECT_EQ(f.build_options().find(bad), std::string::npos);
        EXPECT_EQ(g.build_options().find(bad), std::string::npos);
    }
    const Scene narrow = support::scene_from_json(kNarrowBand);
    const Features n = analyse_features(narrow);
    EXPECT_FALSE(n.sphere || n.phong || n.mirror || n.ambient || n.background);
    EXPECT_TRUE(n.plane && n.lambert && n.point_light);
}

TEST(Features, StacksAreSizedForTheirIntegrator) {
    // Every -D is in the flag table (check, -v and the kernel cache key see it). Path and light
    // hold one branch: the first, or the reflection a packet split leaves when its branch ended;
    // whitted waits one at every dielectric, and its reflected packets have a stack of their own.
    Scene s = load_scene(SPECTRACE_SOURCE_DIR "/scenes/dispersion-spheres.json");
    const auto options = [](Features f, Integrator kind) {
        f.integrator = kind;
        return f.build_options();
    };
    Features dispersive = analyse_features(s);
    ASSERT_TRUE(dispersive.packets());
    EXPECT_NE(options(dispersive, Integrator::Whitted).find("-DST_BRANCH_STACK=24 -DST_PACKET_STACK=8"), std::string::npos);
    EXPECT_NE(options(dispersive, Integrator::Path).find("-DST_BRANCH_STACK=1 "), std::string::npos);
    EXPECT_EQ(options(dispersive, Integrator::Path).find("ST_PACKET_STACK"), std::string::npos);
    EXPECT_NE(options(dispersive, Integrator::Path).find("-DST_PACKETS "), std::string::npos);
    Features hero = dispersive;
    hero.hero = true;
    EXPECT_NE(options(hero, Integrator::Light).find("-DST_BRANCH_STACK=1 "), std::string::npos);
    EXPECT_EQ(options(hero, Integrator::Light).find("-DST_PACKETS"), std::string::npos);
    const Features plain = analyse_features(load_scene(SPECTRACE_SOURCE_DIR "/scenes/phong-spheres.json"));
    EXPECT_NE(options(plain, Integrator::Path).find("-DST_BRANCH_STACK=1 "), std::string::npos);
    EXPECT_NE(options(plain, Integrator::Whitted).find("-DST_BRANCH_STACK=24 "), std::string::npos);
    // A stack of one drops nothing: shipped scenes' path and light renders, with and without
    // packet splits (hybrid runs both).
    for (const char* name : {"globe-lamp", "dispersion-spheres", "newton-prism"}) {
        s = load_scene(std::string(SPECTRACE_SOURCE_DIR "/scenes/") + name + ".json");
        s.film.width = 32;
        s.film.height = 18;
        s.render.spp = 2;
        s.render.integrator = Integrator::Hybrid;
        const RenderResult r = render(support::device(), s);
        EXPECT_NE(r.stats.build_options.find("-DST_BRANCH_STACK=1 "), std::string::npos) << name;
        EXPECT_EQ(r.stats.dropped_branches, 0u) << name;
        EXPECT_GT(r.stats.rays, 0u) << name;
        if (std::string(name) != "globe-lamp") EXPECT_GT(r.stats.lane_splits, 0u) << name;
    }
}

TEST(Features, BinsWithoutEmittedPowerAreLeftOut) {
    const Scene s = support::scene_from_json(kNarrowBand);
    const WavelengthLanes bins = active_bins(s);
    // 6.25 nm bins: the lamp's support [539, 561] touches bins 25 (536.25-542.5) to 28 (555-561.25).
    ASSERT_EQ(bins.active(), (std::vector<int>{25, 26, 27, 28}));
    EXPECT_EQ(bins.lane_groups(), 1);
    EXPECT_EQ(active_bins(s, true).lane_groups(), 4);
    EXPECT_NE(analyse_features(s).build_options().find("-DST_LANE_GROUPS=1"), std::string::npos);
}

TEST(Features, LeavingBinsOutChangesNothingInTheImage) {
    const Scene s = support::scene_from_json(kNarrowBand);
    RenderControls generic;
    generic.generic = true;
    const RenderResult a = render(support::device(), s);
    const RenderResult b = render(support::device(), s, generic);
    ASSERT_EQ(a.spectral.size(), b.spectral.size());
    EXPECT_EQ(a.bins.lanes(), 16);
    EXPECT_EQ(b.bins.lanes(), 64);
    double peak = 0;
    for (std::size_t i = 0; i < a.spectral.size(); ++i) {
        peak = std::max(peak, double(b.spectral[i]));
        EXPECT_NEAR(a.spectral[i], b.spectral[i], 1e-6 * std::max(1.0f, std::abs(b.spectral[i]))) << i;
    }
    EXPECT_GT(peak, 0.0);
}

TEST(Features, EveryShippedSceneRendersTheSameSpecialisedAndGeneric) {
    int scenes = 0;
    for (const auto& e : std::filesystem::directory_iterator(SPECTRACE_SOURCE_DIR "/scenes")) {
        if (e.path().extension() != ".json") continue;
        Scene s = load_scene(e.path().string());
        s.film.width = 32;
        s.film.height = 20;
        s.render.spp = 2;
        s.render.time_budget_s = 0;
        s.render.target_error = 0;
        RenderControls generic;
        generic.generic = true;
        const RenderResult a = render(support::device(), s);
        const RenderResult b = render(support::device(), s, generic);
        double peak = 0, diff = 0;
        for (std::size_t i = 0; i < a.xyz.size(); ++i) {
            peak = std::max(peak, double(std::abs(b.xyz[i])));
            diff = std::max(diff, double(std::abs(a.xyz[i] - b.xyz[i])));
        }
        EXPECT_LE(diff, 1e-5 * peak) << e.path();
        EXPECT_GT(peak, 0.0) << e.path();
        ++scenes;
    }
    EXPECT_GE(scenes, 2);
}
