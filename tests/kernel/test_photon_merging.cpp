// Hybrid's photon merging (kernels/photon_grid.cl, kernels/width/photons.cl): the light part's
// photons, gathered by camera paths that see a scattering surface through a mirror or glass, own
// L S+ D S+ E. A beam reflected by a mirror lights a screen (L S D); the screen seen directly is
// the light part's (its camera links), and the same screen seen in a plane mirror of reflectance R
// by the mirror image of that camera is merging's. The two must agree, per bin, times R.
#include <gtest/gtest.h>

#include <cmath>

#include <fmt/format.h>

#include "render/kernel_plan.h"
#include "render/merge_radius.h"
#include "render/renderer.h"
#include "render/stop_rule.h"
#include "test_support.h"

using namespace spectrace;

namespace {

constexpr double kMirrorReflectance = 0.7;
constexpr int kSize = 48;

// The screen is the plane x = 2 (facing -x); the beam comes down at x = 1.5, meets a small mirror
// at height 1.2 that turns it onto the screen's middle. Directly: the camera at x = 0.4 looks at
// the screen along +x. In the mirror: a mirror in the plane x = 1 (facing +x) and the camera at
// its mirror image, x = 1.6, looking along -x: through the mirror it sees what the direct camera
// sees, left and right swapped, times R. Neither camera's view holds the beam's mirror.
std::string screen_scene(bool seen_in_mirror, std::uint32_t seed, int spp) {
    const double cam_x = seen_in_mirror ? 1.6 : 0.4, look_x = seen_in_mirror ? -1 : 2;
    // The beam's mirror: its normal halves the turn from straight down to the screen's middle.
    const double dx = 0.5, dy = -1.2, len = std::hypot(dx, dy);
    const double nx = dx / len, ny = dy / len + 1, nl = std::hypot(nx, ny);
    const double ux = -ny / nl * 0.4, uy = nx / nl * 0.4;  // across the normal, in the x-y plane
    const std::string second_mirror =
        seen_in_mirror ? R"(, {"type": "rectangle", "corner": [1, -0.6, -0.6], "edge_u": [0, 1.2, 0], "edge_v": [0, 0, 1.2],
                           "material": "seen_in"})"
                       : "";
    return fmt::format(R"({{"camera": {{"position": [{}, 0, 0], "look_at": [{}, 0, 0], "up": [0, 1, 0], "fov": 16}},
        "film": {{"width": {}, "height": {}}}, "spectral": {{"range": [400, 700], "bins": 16}},
        "render": {{"integrator": "hybrid", "spp": {}, "max_depth": 4, "seed": {}}},
        "materials": {{"screen": {{"type": "lambert", "reflectance": 0.8}},
                       "turn": {{"type": "mirror"}}, "seen_in": {{"type": "mirror", "reflectance": {}}}}},
        "shapes": [{{"type": "rectangle", "corner": [2, -1, -1], "edge_u": [0, 2, 0], "edge_v": [0, 0, 2], "material": "screen"}},
                   {{"type": "rectangle", "corner": [{}, {}, -0.2], "edge_u": [{}, {}, 0], "edge_v": [0, 0, 0.4], "material": "turn"}}{}],
        "lights": [{{"type": "beam", "center": [1.5, 3, 0], "direction": [0, -1, 0],
                     "slit": {{"width": 0.3, "length": 0.3, "along": [0, 0, 1]}}, "spectrum": {{"illuminant": "D65"}}, "scale": 10}}]}})",
                       cam_x, look_x, kSize, kSize, spp, seed, kMirrorReflectance, 1.5 - ux / 2, 1.2 - uy / 2, ux, uy,
                       second_mirror);
}

// Per bin, the mean radiance over the image's middle quarter (well inside the lit patch, where
// the radiance is uniform: blur by the radius changes nothing there).
std::vector<double> middle_spectrum(const RenderResult& r) {
    const std::size_t nb = static_cast<std::size_t>(r.bins.count());
    std::vector<double> sum(nb, 0.0);
    int n = 0;
    for (int y = 3 * kSize / 8; y < 5 * kSize / 8; ++y)
        for (int x = 3 * kSize / 8; x < 5 * kSize / 8; ++x, ++n)
            for (std::size_t b = 0; b < nb; ++b) sum[b] += r.spectral[(static_cast<std::size_t>(y) * kSize + x) * nb + b];
    for (double& s : sum) s /= n;
    return sum;
}

}  // namespace

TEST(PhotonMerging, RunsOnlyWhereACameraPathCanSeeTheLightPartsLightThroughAMirrorOrGlass) {
    // Seen directly, the camera's view holds no mirror or glass: no camera path can bend, so hybrid
    // has nothing to merge and keeps its two parts as they were.
    EXPECT_FALSE(photon_merging_runs(support::scene_from_json(screen_scene(false, 1, 4))));
    EXPECT_NE(photon_merging_off_reason(support::scene_from_json(screen_scene(false, 1, 4))).find("no mirror or glass is in the camera's view"),
              std::string::npos);  // what check says
    const Scene mirrored = support::scene_from_json(screen_scene(true, 1, 4));
    EXPECT_TRUE(photon_merging_runs(mirrored));
    const KernelPlan plan = plan_kernels(mirrored);
    ASSERT_EQ(plan.parts.size(), 2u);
    EXPECT_EQ(plan.parts[0].features.integrator, Integrator::Light);  // its photons first
    EXPECT_NE(plan.parts[1].options.find("-DST_PHOTON_MERGING"), std::string::npos);
    EXPECT_EQ(plan.parts[1].options.find("-DST_SPPM"), std::string::npos);
    Scene off = mirrored;
    off.render.photon_merging = false;
    EXPECT_FALSE(photon_merging_runs(off));
    EXPECT_NE(photon_merging_off_reason(off).find("render.merging is \"off\""), std::string::npos);
    Scene path = mirrored;
    path.render.integrator = Integrator::Path;
    EXPECT_FALSE(photon_merging_runs(path));
    Scene unlit = mirrored;
    unlit.beam_lights.clear();
    EXPECT_NE(photon_merging_off_reason(unlit).find("the light part owns no light"), std::string::npos);
    // sppm merges wherever the light part owns light: it has no other way to the camera.
    Scene sppm = support::scene_from_json(screen_scene(false, 1, 4));
    sppm.render.integrator = Integrator::Sppm;
    EXPECT_TRUE(photon_merging_runs(sppm));
    EXPECT_NE(plan_kernels(sppm).parts[0].options.find("-DST_SPPM"), std::string::npos);
}

TEST(PhotonMerging, ATargetErrorWaitsForTheRadiusToShrinkToAPixel) {
    // The batches see merging's variance, not its blur: a target error may stop a render only once
    // the radius is a pixel's footprint (pass 87 from 2 pixels), and the stop rule says so.
    Scene s = support::scene_from_json(screen_scene(true, 1, 4));
    RenderControls controls;
    controls.target_error = 0.5;
    const RenderPlan plan = plan_render(s, controls);
    EXPECT_EQ(plan.stop.min_samples_for_target, passes_until_merge_radius(s.render.merge_radius_pixels, 1.0));
    StopRule rule(plan.stop);
    EXPECT_FALSE(rule.after_checkpoint(80, 0.01));  // met, but the radius is still above a pixel
    EXPECT_FALSE(rule.after_checkpoint(86, 0.01));
    EXPECT_FALSE(rule.after_checkpoint(87, 0.01));  // the first checkpoint that counts
    EXPECT_TRUE(rule.after_checkpoint(88, 0.01).has_value());  // met here and at the one before
    s.render.photon_merging = false;
    EXPECT_EQ(plan_render(s, controls).stop.min_samples_for_target, StopRules::kMinSamplesForTarget);
}

TEST(PhotonMerging, TheSpectrumSeenInAMirrorIsTheSpectrumSeenDirectlyTimesItsReflectance) {
    // Past the passes that shrink the radius below a pixel's footprint.
    const int spp = passes_until_merge_radius(2.0, 1.0) + 9;
    constexpr int kSeeds = 8;
    // Per seed and bin, the mirror's view over the direct one. A seed's two renders trace the same
    // particles (the same seed), so their ratio cancels the photons' own noise: the test is paired.
    std::vector<std::vector<double>> ratios;
    for (std::uint32_t seed = 1; seed <= kSeeds; ++seed) {
        const RenderResult a = render(support::device(), support::scene_from_json(screen_scene(false, seed, spp)));
        const RenderResult b = render(support::device(), support::scene_from_json(screen_scene(true, seed, spp)));
        ASSERT_EQ(b.stats.dropped_photons, 0u);
        ASSERT_GT(b.stats.photons, 0u);
        ASSERT_EQ(a.stats.nonfinite + b.stats.nonfinite, 0u);
        const std::vector<double> direct = middle_spectrum(a), mirrored = middle_spectrum(b);
        std::vector<double> r(direct.size());
        for (std::size_t bin = 0; bin < r.size(); ++bin) {
            ASSERT_GT(direct[bin], 0.0) << "bin " << bin;
            r[bin] = mirrored[bin] / direct[bin];
        }
        ratios.push_back(r);
    }
    const support::OverSeeds ratio = support::over_seed_values(ratios);
    // Every bin within Student's t at the Sidak-corrected level for 16 bins (probability 1e-3 in all).
    const double t = support::student_t_two_sided_quantile(1 - std::pow(1 - 1e-3, 1.0 / 16), kSeeds - 1);
    for (std::size_t bin = 0; bin < ratio.mean.size(); ++bin)
        EXPECT_NEAR(ratio.mean[bin], kMirrorReflectance, t * std::sqrt(ratio.variance_of_mean[bin]))
            << "bin " << bin << ": the mirror's view over the direct one";
}

TEST(PhotonMerging, SppmsMergedLightConvergesToTheLightTracersWhereBothRenderIt) {
    // The screen seen directly (L S D E): hybrid's light part links each photon's vertex to the
    // camera, sppm merges the same particles' photons at the camera's first vertex. Paired by seed.
    const int spp = passes_until_merge_radius(2.0, 1.0) + 9;
    constexpr int kSeeds = 8;
    std::vector<std::vector<double>> ratios;
    for (std::uint32_t seed = 1; seed <= kSeeds; ++seed) {
        Scene linked = support::scene_from_json(screen_scene(false, seed, spp));
        Scene merged = linked;
        merged.render.integrator = Integrator::Sppm;
        ASSERT_TRUE(plan_kernels(merged).features.photon_merging);
        const RenderResult a = render(support::device(), linked), b = render(support::device(), merged);
        ASSERT_EQ(b.stats.dropped_photons, 0u);
        ASSERT_GT(b.stats.visible_points, 0u);
        const std::vector<double> l = middle_spectrum(a), m = middle_spectrum(b);
        std::vector<double> r(l.size());
        for (std::size_t bin = 0; bin < r.size(); ++bin) r[bin] = m[bin] / l[bin];
        ratios.push_back(r);
    }
    const support::OverSeeds ratio = support::over_seed_values(ratios);
    const double t = support::student_t_two_sided_quantile(1 - std::pow(1 - 1e-3, 1.0 / 16), kSeeds - 1);
    for (std::size_t bin = 0; bin < ratio.mean.size(); ++bin)
        EXPECT_NEAR(ratio.mean[bin], 1.0, t * std::sqrt(ratio.variance_of_mean[bin])) << "bin " << bin << ": sppm over hybrid";
}

TEST(PhotonMerging, BuildsInDoublePrecisionAndAtOneLaneAndAgreesWithTheDefault) {
    // Every kernel stays buildable in fp64 (the reference checks) and at one lane (the benchmarks'
    // baseline); the spectrum seen in the mirror comes out the same, to noise.
    Scene s = support::scene_from_json(screen_scene(true, 3, 24));
    const RenderResult plain = render(support::device(), s);
    const double expected = support::image_mean_luminance(plain.xyz);
    ASSERT_GT(expected, 0.0);
    RenderControls fp64, one_lane;
    fp64.fp64 = true;
    one_lane.lane_width = 1;
    one_lane.generic = true;
    for (const RenderControls* c : {&fp64, &one_lane}) {
        if (c->fp64 && !support::device().entry().fp64) continue;
        const RenderResult r = render(support::device(), s, *c);
        EXPECT_EQ(r.stats.nonfinite, 0u);
        EXPECT_GT(r.stats.visible_points, 0u);
        EXPECT_NEAR(support::image_mean_luminance(r.xyz), expected, 0.03 * expected) << (c->fp64 ? "fp64" : "one lane");
    }
}

TEST(PhotonMerging, AFullBufferCountsWhatItDropsAndMakesRoomForThePassesAfter) {
    // A first buffer far too small (16 photons, no sizing run): the first pass drops the rest and
    // counts them, and the passes after it find room. Each photon a particle leaves is either
    // stored or dropped, so the two add up to the photons of the same render (the same seed, the
    // same particles) with its buffer sized by the first pass, which drops none.
    constexpr int kSpp = 8;
    const Scene s = support::scene_from_json(screen_scene(true, 2, kSpp));
    const RenderResult sized = render(support::device(), s);
    RenderControls small;
    small.photon_capacity = 16;
    const RenderResult r = render(support::device(), s, small);
    ASSERT_EQ(sized.stats.dropped_photons, 0u);
    EXPECT_EQ(r.stats.photons + r.stats.dropped_photons, sized.stats.photons);
    // The first pass's photons but 16 (a pass leaves about an eighth of them), none after it.
    const double per_pass = static_cast<double>(sized.stats.photons) / kSpp;
    EXPECT_NEAR(static_cast<double>(r.stats.dropped_photons), per_pass, 0.5 * per_pass);
    EXPECT_EQ(r.stats.nonfinite, 0u);
    // Their light is missing from the first pass only: the mirror's view a pass's share darker.
    double seen = 0, full = 0;
    for (double v : middle_spectrum(r)) seen += v;
    for (double v : middle_spectrum(sized)) full += v;
    EXPECT_LT(seen, full);
    EXPECT_GT(seen, 0.5 * full);
}
