// Dispersion packets (kernels/packet.cl): the lanes of a dispersive split travel as one packet of
// single-wavelength rays. They must give the image of one ray per wavelength from the camera (the
// 1-lane kernel, which never splits: every lane group is one lane), trace exactly the lanes that
// carry light, and the hero baseline must estimate the same image with one lane per split.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "render/kernel_plan.h"
#include "render/renderer.h"
#include "scene/scene_loader.h"
#include "test_support.h"

using namespace spectrace;

namespace {

bool dispersive(const Scene& s) { return plan_kernels(s, {}).features.dispersion; }

// Block sums (support::block_sums) over seeds 1..seeds.
support::OverSeeds over_seeds(Scene s, const RenderControls& c, int seeds) {
    std::vector<std::vector<double>> runs;
    for (int k = 1; k <= seeds; ++k) {
        s.render.seed = static_cast<std::uint32_t>(k);
        const RenderResult r = render(support::device(), s, c);
        EXPECT_EQ(r.stats.nonfinite, 0u);
        EXPECT_EQ(r.stats.dropped_branches, 0u);
        runs.push_back(support::block_sums(r));
    }
    return support::over_seed_values(runs);
}

// Two renders of the same paths, whose arithmetic rounds differently: pixels whose luminance
// differs by more than 0.1 % flipped (a ray on the other side of a silhouette, a critical angle or
// a random choice); at most 1 % of them may, and the others must agree to float rounding.
void expect_same_to_rounding(const RenderResult& a, const RenderResult& b, const std::string& name, double max_difference) {
    double num = 0, den = 0;
    int flipped = 0;
    for (std::size_t i = 0; i < a.xyz.size(); i += 3) {
        if (std::fabs(a.xyz[i + 1] - b.xyz[i + 1]) > 1e-3 * std::fabs(b.xyz[i + 1]) + 1e-9) {
            ++flipped;
            continue;
        }
        for (std::size_t k = i; k < i + 3; ++k) {
            num += (a.xyz[k] - b.xyz[k]) * (a.xyz[k] - b.xyz[k]);
            den += b.xyz[k] * b.xyz[k];
        }
    }
    ::testing::Test::RecordProperty(name, fmt::format("{} pixels flipped, relative squared difference {:.3g} elsewhere",
                                                      flipped, num / den));
    EXPECT_LE(flipped, static_cast<int>(a.xyz.size() / 3 / 100)) << name << ": pixels that flipped";
    EXPECT_LT(num / den, max_difference) << name << ": relative squared difference where no pixel flipped";
}

}  // namespace

TEST(Packets, EveryDispersiveSceneGivesTheImageOfOneRayPerWavelength) {
    // The 1-lane kernel traces each wavelength from the camera (or the light) on a ray of its
    // own and never splits: the reference for what the packets must give. Whitted is
    // deterministic: the images agree to float rounding (vector and scalar arithmetic round
    // differently in the last bit, so a few pixels at silhouettes and critical angles may flip:
    // at most 1 %; dispersion-spheres at 48x27 has 10 of 1296). The others are compared
    // block by block against the spread over seeds (support::same_image).
    RenderControls one_lane;
    one_lane.lane_width = 1;
    int scenes = 0;
    for (const auto& e : std::filesystem::directory_iterator(SPECTRACE_SOURCE_DIR "/scenes")) {
        if (e.path().extension() != ".json") continue;
        const std::string name = e.path().stem().string();
        Scene s = support::shipped_scene(name, 48, 27, 4);
        if (!dispersive(s)) continue;
        ++scenes;
        if (s.render.integrator == Integrator::Whitted) {
            const RenderResult a = render(support::device(), s), b = render(support::device(), s, one_lane);
            EXPECT_GT(a.stats.split_rays, 0u) << name;
            EXPECT_EQ(b.stats.lane_splits, 0u) << name;
            // prism-view and tir agree to 1e-13; dispersion-spheres, whose diamond sphere reflects
            // internally many times, to 1e-7, where single lanes of a pixel flip.
            expect_same_to_rounding(a, b, name, 1e-6);
            continue;
        }
        EXPECT_TRUE(support::same_image(over_seeds(s, {}, 8), over_seeds(s, one_lane, 8))) << name;
    }
    EXPECT_GE(scenes, 5);
}

TEST(Packets, LastRaysAloneGoOnAsInThePacket) {
    // Path and light trace a packet's last few live rays on one at a time (packet_ray_alone,
    // Features::rays_alone): each must go on with its packet state and its random stream, so the
    // image is the one of packets traced to their last ray's end (rays_alone 0) up to float
    // rounding (one-ray and packet arithmetic round differently; a rounding may flip a random
    // choice and send a path elsewhere). A ray that lost its weight, its eta^2 factor, its depth
    // or its stream would change whole regions.
    RenderControls to_the_end;
    to_the_end.rays_alone = 0;
    int scenes = 0;
    for (const auto& e : std::filesystem::directory_iterator(SPECTRACE_SOURCE_DIR "/scenes")) {
        if (e.path().extension() != ".json") continue;
        const std::string name = e.path().stem().string();
        Scene s = support::shipped_scene(name, 48, 27, 4);
        if (!dispersive(s) || s.render.integrator == Integrator::Whitted) continue;
        ++scenes;
        EXPECT_NE(plan_kernels(s, {}).options().find(fmt::format("-DST_RAYS_ALONE={}", Features::kRaysAlone)),
                  std::string::npos);
        const RenderResult a = render(support::device(), s), b = render(support::device(), s, to_the_end);
        ASSERT_GT(a.stats.split_rays, 0u) << name;
        EXPECT_EQ(a.stats.lane_splits, b.stats.lane_splits) << name;
        expect_same_to_rounding(a, b, name, 1e-6);
    }
    EXPECT_GE(scenes, 4);
}

TEST(Packets, HeroBaselineEstimatesTheSameImageWithOneLanePerSplit) {
    // pbrt-v4's hero wavelength: one lane goes on per split, weighted by the lanes it stands
    // for. The same expected image as the packets; one ray after each split.
    for (const char* name : {"dispersion-spheres", "newton-prism"}) {
        Scene s = support::shipped_scene(name, 48, 27, 4);
        Scene hero = s;
        hero.render.dispersion = DispersionMode::Hero;
        const RenderResult h = render(support::device(), hero);
        ASSERT_GT(h.stats.lane_splits, 0u) << name;
        EXPECT_EQ(h.stats.split_rays, h.stats.lane_splits) << name;
        EXPECT_NE(plan_kernels(hero, {}).options().find("-DST_DISPERSION_HERO"), std::string::npos);
        EXPECT_EQ(plan_kernels(s, {}).options().find("-DST_DISPERSION_HERO"), std::string::npos);
        EXPECT_TRUE(support::same_image(over_seeds(s, {}, 8), over_seeds(hero, {}, 8))) << name;
    }
}

TEST(Packets, OnlyLanesThatCarryLightStartARay) {
    // A beam through a prism: every lane with power refracts at the first face (well below the
    // critical angle), so the rays after a split are the lanes that carry light: 3 for three
    // laser lines (13 lanes of the group pad), 16 for a white beam of 16 bins, and 40 over 3
    // splits for 40 bins (the third group has 8 lanes and 8 of padding).
    const auto beam = [](const std::string& spectrum, int bins, const std::string& integrator) {
        return support::scene_from_json(fmt::format(R"({{
          "camera": {{"position": [1.62, -0.18, 1.8], "look_at": [3.9, -1.2, 0], "fov": 18}},
          "film": {{"width": 16, "height": 12}},
          "spectral": {{"range": [400, 700], "bins": {}, "sampling": "centres"}},
          "render": {{"integrator": "{}", "spp": 1, "max_depth": 8, "seed": 2}},
          "materials": {{"glass": {{"type": "dielectric", "ior": {{"catalogue": "N-SF11"}}}},
                         "screen": {{"type": "lambert", "reflectance": 0.8}}}},
          "shapes": [{{"type": "prism", "apex": 60, "side": 1, "length": 1, "material": "glass"}},
                     {{"type": "rectangle", "corner": [3.49, -2.11, -1], "edge_u": [0.816, 1.826, 0], "edge_v": [0, 0, 2],
                       "material": "screen"}}],
          "lights": [{{"type": "beam", "center": [-2.99, -0.79, 0], "direction": [0.913, 0.408, 0], "radius": 0.02,
                       "spectrum": {}}}]}})",
                                                    bins, integrator, spectrum));
    };
    struct Case {
        std::string spectrum;
        int bins;
        double rays_per_split;
    };
    const std::string lines = R"({"lines": [[450, 1], [532, 1], [650, 1]]})";
    for (const Case& c : {Case{lines, 16, 3.0}, Case{R"({"illuminant": "D65"})", 16, 16.0},
                          Case{R"({"illuminant": "D65"})", 40, 40.0 / 3.0}}) {
        for (const char* integrator : {"light", "hybrid"}) {
            const RenderResult r = render(support::device(), beam(c.spectrum, c.bins, integrator));
            ASSERT_GT(r.stats.lane_splits, 0u) << c.spectrum << " " << integrator;
            EXPECT_DOUBLE_EQ(double(r.stats.split_rays) / double(r.stats.lane_splits), c.rays_per_split)
                << c.spectrum << ", " << c.bins << " bins, " << integrator;
            EXPECT_EQ(r.stats.nonfinite, 0u);
        }
    }
}

TEST(Packets, NoShippedSceneDropsABranch) {
    // The branch stack holds shared branches only (a split's lanes are one packet), and
    // whitted's packet stack its reflected packets: neither may overflow on a shipped scene.
    for (const auto& e : std::filesystem::directory_iterator(SPECTRACE_SOURCE_DIR "/scenes")) {
        if (e.path().extension() != ".json") continue;
        const RenderResult r = render(support::device(), support::shipped_scene(e.path().stem().string(), 64, 36, 2));
        EXPECT_EQ(r.stats.dropped_branches, 0u) << e.path();
        EXPECT_EQ(r.stats.nonfinite, 0u) << e.path();
    }
}
