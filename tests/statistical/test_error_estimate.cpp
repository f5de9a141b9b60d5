// The render's error estimate against the error it actually has (render/error_estimate.h: one
// definition for both). Three kinds of scene at 16 seeds and eight at 8, against long reference
// renders made here: the estimate must be calibrated on average, and a render stopped by
// --target-error must keep its word.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include <fmt/format.h>

#include "render/error_estimate.h"
#include "render/kernel_plan.h"
#include "render/memory_estimate.h"
#include "render/renderer.h"
#include "scene/scene_loader.h"
#include "shared/layout.h"
#include "test_support.h"

using namespace spectrace;

namespace {

struct Case {
    const char* scene;
    int width, height, spp, reference_spp;
};

Scene scene_for(const Case& c, int spp, std::uint32_t seed) {
    Scene s = support::shipped_scene(c.scene, c.width, c.height, spp);
    s.render.seed = seed;
    return s;
}

double true_error(const RenderResult& r, const RenderResult& reference) {
    return error_against(r.xyz, reference.xyz, r.width, r.height).relative;
}

// whitted (deterministic but for its sample positions), path with next-event estimation and
// MIS, and hybrid's light tracer with rare stray light.
const Case kCases[] = {{"phong-spheres", 64, 40, 16, 512}, {"cornell-spectral", 40, 40, 32, 1024},
                       {"laser-prism", 96, 54, 16, 512}};
constexpr int kSeeds = 16;

}  // namespace

TEST(ErrorEstimate, IsCalibratedOnThreeKindsOfScene) {
    // The true error is measured against a reference with 32 times the samples (its own noise
    // adds under 2 % to the measured error). The mean over 16 seeds of estimated over true
    // must lie in [0.8, 1.25].
    for (const Case& c : kCases) {
        const RenderResult reference = support::reference_render(scene_for(c, c.reference_spp, 1000), c.scene);
        double ratio = 0, estimated = 0, measured = 0;
        for (int seed = 1; seed <= kSeeds; ++seed) {
            const RenderResult r = render(support::device(), scene_for(c, c.spp, static_cast<std::uint32_t>(seed)));
            ASSERT_GT(r.stats.relative_error, 0.0) << c.scene;
            const double t = true_error(r, reference);
            ratio += r.stats.relative_error / t / kSeeds;
            estimated += r.stats.relative_error / kSeeds;
            measured += t / kSeeds;
        }
        RecordProperty(c.scene, fmt::format("ratio {:.3f} estimated {:.4f} true {:.4f}", ratio, estimated, measured));
        EXPECT_GE(ratio, 0.8) << c.scene << ": estimated " << estimated << ", true " << measured;
        EXPECT_LE(ratio, 1.25) << c.scene << ": estimated " << estimated << ", true " << measured;
    }
}

TEST(ErrorEstimate, IsCalibratedOnEightSceneKinds) {
    // The calibration set of #23: a neutral diffuse scene, a laser through a prism (light
    // tracer), Newton's prism and a lens caustic (hybrid), the Cornell box (path), glass spheres
    // and a rainbow (whitted), a diamond's fire, at 16 spp over 8 seeds. The mean of estimated over
    // true must lie within 3 standard errors of 1 (the seeds' own spread), or within 10 %; and on
    // lambert-d65, whose noise is mostly colour, the per-seed spread must stay under 0.1, well
    // under the +-30 % it had when every pixel shared a pass's wavelengths.
    const Case cases[] = {{"lambert-d65", 72, 48, 16, 512},        {"laser-prism", 96, 54, 16, 512},
                          {"newton-prism", 96, 54, 16, 512},       {"cornell-spectral", 40, 40, 16, 1024},
                          {"dispersion-spheres", 96, 54, 16, 512}, {"caustic", 96, 54, 16, 512},
                          {"rainbow", 96, 54, 16, 512},            {"diamond", 64, 64, 16, 512}};
    constexpr int seeds = 8;
    for (const Case& c : cases) {
        const RenderResult reference = support::reference_render(scene_for(c, c.reference_spp, 1000), c.scene);
        std::vector<double> ratios;
        for (int seed = 1; seed <= seeds; ++seed) {
            const RenderResult r = render(support::device(), scene_for(c, c.spp, static_cast<std::uint32_t>(seed)));
            ratios.push_back(r.stats.relative_error / true_error(r, reference));
        }
        double mean = 0, var = 0;
        for (double x : ratios) mean += x / seeds;
        for (double x : ratios) var += (x - mean) * (x - mean) / (seeds - 1);
        const double spread = std::sqrt(var), standard_error = spread / std::sqrt(double(seeds));
        fmt::print("{:<20} estimated/true {:.3f} (spread over seeds {:.3f})\n", c.scene, mean, spread);
        RecordProperty(c.scene, fmt::format("ratio {:.3f} spread {:.3f}", mean, spread));
        EXPECT_LE(std::fabs(mean - 1), std::max(0.1, 3 * standard_error)) << c.scene << ": spread " << spread;
        if (std::string(c.scene) == "lambert-d65") EXPECT_LT(spread, 0.1) << "per-seed spread of the estimate";
    }
}

TEST(ErrorEstimate, TargetErrorKeepsItsWord) {
    // The target is 70 % of the error a render reaches at the case's sample count, so the stop
    // rule must take it further; at the stop the true error must be within 1.25 times the target
    // for at least 90 % of the seeds.
    for (const Case& c : kCases) {
        const RenderResult reference = support::reference_render(scene_for(c, c.reference_spp, 1000), c.scene);
        const double target = 0.7 * render(support::device(), scene_for(c, c.spp, 99)).stats.relative_error;
        int kept = 0;
        for (int seed = 1; seed <= kSeeds; ++seed) {
            RenderControls controls;
            controls.target_error = target;
            controls.spp = 64 * c.spp;  // a cap far beyond the need, so the target stops it
            const RenderResult r = render(support::device(), scene_for(c, c.spp, static_cast<std::uint32_t>(seed)), controls);
            EXPECT_EQ(r.stats.stop_reason, StopReason::Error) << c.scene << " seed " << seed;
            kept += true_error(r, reference) <= 1.25 * target;
        }
        RecordProperty(c.scene, fmt::format("{} of {} within 1.25 x {:.4f}", kept, kSeeds, target));
        EXPECT_GE(kept, (9 * kSeeds + 9) / 10) << c.scene << ": target " << target;
    }
}

TEST(ErrorEstimate, AgreesWithItsDefinitionOnAKnownNoise) {
    // Batches that differ by a known amount: B = ST_BATCHES batches of one sample each, value
    // 1 +- 0.1 in every pixel and channel (alternating), so the per-sample variance is
    // 0.01 B/(B - 1) and the mean's is that over B; the image is flat (its neighbourhood mean is
    // 1), every pixel lit.
    const int w = 6, h = 4, pixels = w * h;
    std::vector<float> batches(static_cast<std::size_t>(ST_BATCHES * pixels * 3));
    for (int b = 0; b < ST_BATCHES; ++b)
        for (int i = 0; i < pixels * 3; ++i) batches[static_cast<std::size_t>(b * pixels * 3 + i)] = b % 2 ? 1.1f : 0.9f;
    const ErrorEstimate e = estimate_error(batches, ST_BATCHES, w, h);
    static_assert(ST_BATCHES % 2 == 0, "the alternating values need an even count");
    const double b = ST_BATCHES;
    const double expect = std::sqrt(0.01 * b / (b - 1) / b / (1.0 + 0.01));  // floor: a tenth of the mean
    EXPECT_NEAR(e.relative, expect, 1e-6);
    EXPECT_NEAR(e.p95, expect, 1e-6);
    EXPECT_DOUBLE_EQ(e.lit_fraction, 1.0);
    // A black image has nothing to be wrong about; fewer than two samples, no estimate.
    std::fill(batches.begin(), batches.end(), 0.f);
    EXPECT_EQ(estimate_error(batches, ST_BATCHES, w, h).relative, 0.0);
    EXPECT_LT(estimate_error(batches, 1, w, h).relative, 0.0);
}

TEST(ErrorEstimate, AnUncappedRenderNeedsNoMoreMemoryThanSixteenSamples) {
    // Sample positions are made pass by pass: nothing grows with the sample count, so a 1080p,
    // 64-bin render under a time budget is estimated (and allocates) as one of 16 spp.
    Scene s = scene_for(kCases[0], 16, 1);
    s.film.width = 1920;
    s.film.height = 1080;
    s.spectral.bins = 64;
    const KernelPlan plan = plan_kernels(s, {});
    const MemoryEstimate capped = estimate_memory(s, plan, 16), uncapped = estimate_memory(s, plan, StopRules::kNoSampleCap);
    EXPECT_EQ(uncapped.host_bytes, capped.host_bytes);
    EXPECT_EQ(uncapped.device_bytes, capped.device_bytes);
    // The spectrum table is counted once per wavelength set, on the device and on the host: at
    // least one row per material at every lane and set more than a render at bin centres (one set).
    Scene centres = s;
    centres.spectral.jitter = false;
    const MemoryEstimate one_set = estimate_memory(centres, plan_kernels(centres, {}), 16);
    const double least = (ST_WAVELENGTH_SETS - 1.0) * static_cast<double>(s.materials.size()) * plan.bins.lanes() * sizeof(float);
    EXPECT_GE(capped.device_bytes - one_set.device_bytes, least);
    EXPECT_GE(capped.host_bytes - one_set.host_bytes, least);
}

TEST(ErrorEstimate, ConvergenceWritesEstimatedAndTrueErrorsAtDoublingCounts) {
    const std::string dir = support::temp_folder("convergence");
    const auto r = support::run_spectrace(std::string("convergence ") + SPECTRACE_SOURCE_DIR +
                                          "/scenes/phong-spheres.json --width 32 --height 20 --spp 8 --csv " + dir + "/c.csv");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    std::ifstream in(dir + "/c.csv");
    std::string line;
    std::vector<std::string> rows;
    while (std::getline(in, line))
        if (!line.empty() && line[0] != '#') rows.push_back(line);
    ASSERT_EQ(rows.size(), 5u);  // the header and 1, 2, 4, 8 spp
    EXPECT_EQ(rows[0], "seconds,samples,estimated_error,true_error,estimated_p95,true_p95");
    for (std::size_t i = 1; i < rows.size(); ++i) {
        const auto samples = rows[i].substr(rows[i].find(',') + 1);
        EXPECT_EQ(std::stoi(samples), 1 << (i - 1));
    }
    // 1 spp has no estimate (one batch), the others have both.
    EXPECT_NE(rows[1].find(",1,,"), std::string::npos) << rows[1];
    EXPECT_EQ(rows[4].find(",,"), std::string::npos) << rows[4];
}

TEST(ErrorEstimate, AdaptiveSamplingStopsConvergedPixelsAndKeepsItsWord) {
    // With a target, pixels whose own error and their neighbours' meet it stop taking samples
    // (whitted, path): fewer samples on average, each pixel divided by its own count, and the
    // target still kept against the reference. A light tracer's splats land anywhere: no pixel
    // of a light or hybrid render with a light part ever stops.
    for (const Case& c : {kCases[0], kCases[1]}) {
        const RenderResult reference = support::reference_render(scene_for(c, c.reference_spp, 1000), c.scene);
        const double target = 0.7 * render(support::device(), scene_for(c, c.spp, 99)).stats.relative_error;
        RenderControls controls;
        controls.target_error = target;
        controls.spp = 64 * c.spp;
        const RenderResult r = render(support::device(), scene_for(c, c.spp, 5), controls);
        EXPECT_EQ(r.stats.stop_reason, StopReason::Error) << c.scene;
        EXPECT_LT(r.stats.mean_samples, r.stats.samples) << c.scene;
        EXPECT_LE(true_error(r, reference), 1.25 * target) << c.scene;
    }
    RenderControls controls;
    controls.target_error = 0.05;
    controls.spp = 64;
    const RenderResult light = render(support::device(), scene_for(kCases[2], 16, 5), controls);
    EXPECT_EQ(light.stats.mean_samples, light.stats.samples);
}

