// Whole renders: reproducibility, specialised against generic kernels, fp32 against fp64, the
// error estimate against a reference, and the stopping rules.
#include <gtest/gtest.h>

#include <cmath>

#include "render/renderer.h"
#include "scene/scene_loader.h"
#include "test_support.h"

using namespace spectrace;

namespace {

Scene small_phong_spheres(int width, int height, int spp) {
    Scene s = load_scene(SPECTRACE_SOURCE_DIR "/scenes/phong-spheres.json");
    s.film.width = width;
    s.film.height = height;
    s.render.spp = spp;
    return s;
}

double max_relative_difference(const std::vector<float>& a, const std::vector<float>& b) {
    double peak = 0, diff = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        peak = std::max(peak, double(std::abs(a[i])));
        diff = std::max(diff, double(std::abs(a[i] - b[i])));
    }
    return diff / peak;
}

}  // namespace

TEST(Render, PhongSpheresTwiceIsBitIdentical) {
    const Scene s = small_phong_spheres(64, 40, 4);
    const RenderResult a = render(support::device(), s);
    const RenderResult b = render(support::device(), s);
    ASSERT_EQ(a.spectral.size(), b.spectral.size());
    EXPECT_EQ(a.spectral, b.spectral);  // exact equality, every float
    EXPECT_EQ(a.stats.nonfinite, 0u);
    EXPECT_GT(a.stats.rays, 64u * 40u * 4u);
}

TEST(Render, SpecialisedAndGenericKernelsGiveTheSameImage) {
    const Scene s = small_phong_spheres(48, 30, 3);
    RenderControls generic;
    generic.generic = true;
    const RenderResult a = render(support::device(), s);
    const RenderResult b = render(support::device(), s, generic);
    EXPECT_NE(a.stats.build_options, b.stats.build_options);
    EXPECT_LT(max_relative_difference(a.spectral, b.spectral), 1e-5);
}

TEST(Render, Float32AgreesWithTheFp64Kernel) {
    if (!support::device().entry().fp64) GTEST_SKIP() << "no fp64";
    const Scene s = small_phong_spheres(32, 20, 2);
    RenderControls fp64;
    fp64.fp64 = true;
    const RenderResult a = render(support::device(), s);
    const RenderResult b = render(support::device(), s, fp64);
    // Same samples, same wavelengths: only rounding differs. A few silhouette pixels may flip
    // between hit and miss, so compare the image means and the median pixel.
    double ma = 0, mb = 0;
    for (std::size_t i = 0; i < a.xyz.size(); ++i) {
        ma += a.xyz[i];
        mb += b.xyz[i];
    }
    EXPECT_NEAR(ma / mb, 1.0, 1e-3);
    std::vector<double> d;
    for (std::size_t i = 0; i < a.xyz.size(); ++i) d.push_back(std::abs(a.xyz[i] - b.xyz[i]) / (std::abs(b.xyz[i]) + 1e-3));
    std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
    EXPECT_LT(d[d.size() / 2], 1e-4);
}

TEST(Render, ErrorEstimateTracksTheTrueError) {
    // The two-halves estimate against the error measured from a much longer reference render with
    // another seed. Each half is an independent stratified estimate, so the estimate is unbiased
    // for the variance of the full image up to the noise of the per-pixel ratios, which shrinks
    // with samples; at 8 samples per half and more it stays within a factor of 1.5 of the truth,
    // and the two track each other as samples grow (stratified sampling converges faster than
    // 1/sqrt(spp) here, so the decay itself is not fixed in advance).
    Scene s = small_phong_spheres(40, 25, 16);
    const RenderResult r16 = render(support::device(), s);
    s.render.spp = 64;
    const RenderResult r64 = render(support::device(), s);
    s.render.spp = 1024;
    s.render.seed = 12345;
    const RenderResult ref = render(support::device(), s);
    auto true_error = [&](const RenderResult& r) {
        double mean[3] = {0, 0, 0};
        const std::size_t n = ref.xyz.size();
        for (std::size_t i = 0; i < n; ++i) mean[i % 3] += ref.xyz[i] / double(n / 3);
        double sum = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const double e = r.xyz[i] - ref.xyz[i], floor = 0.1 * mean[i % 3];
            sum += e * e / (ref.xyz[i] * ref.xyz[i] + floor * floor);
        }
        return std::sqrt(sum / double(n));
    };
    const double t16 = true_error(r16), t64 = true_error(r64);
    const double e16 = r16.stats.relative_error, e64 = r64.stats.relative_error;
    EXPECT_GT(e16, t16 / 1.5);
    EXPECT_LT(e16, t16 * 1.5);
    EXPECT_GT(e64, t64 / 1.5);
    EXPECT_LT(e64, t64 * 1.5);
    EXPECT_NEAR((e16 / e64) / (t16 / t64), 1.0, 0.3) << e16 << " " << e64 << " " << t16 << " " << t64;
    EXPECT_GE(r64.stats.error_curve.size(), 5u);  // checkpoints at 2, 4, 8, 16, 32, 64 samples
}

TEST(Render, StopsOnTimeBudgetAndOnTargetError) {
    Scene s = small_phong_spheres(32, 20, 1 << 20);
    RenderControls timed;
    timed.time_budget_s = 0.3;
    const RenderResult t = render(support::device(), s, timed);
    EXPECT_EQ(t.stats.stop_reason, StopReason::Time);
    EXPECT_LT(t.stats.samples, 1 << 20);
    EXPECT_LT(t.stats.render_seconds, 5.0);

    // A target stops at the first checkpoint where it is met for the second time in a row, from
    // StopRules::kMinSamplesForTarget samples on (not at a first lucky estimate); a tighter target
    // takes more samples.
    auto stop_at = [&](double target) {
        RenderControls targeted;
        targeted.target_error = target;
        const RenderResult e = render(support::device(), s, targeted);
        EXPECT_EQ(e.stats.stop_reason, StopReason::Error) << target;
        const auto& curve = e.stats.error_curve;
        EXPECT_GE(curve.size(), 2u);
        auto met = [&](const ErrorPoint& p) {
            return p.relative_error >= 0 && p.relative_error <= target && p.samples >= StopRules::kMinSamplesForTarget;
        };
        for (std::size_t i = 1; i + 1 < curve.size(); ++i)
            EXPECT_FALSE(met(curve[i - 1]) && met(curve[i])) << "went on past " << curve[i].samples;
        EXPECT_TRUE(met(curve[curve.size() - 2]) && met(curve.back()));
        EXPECT_GE(e.stats.samples, StopRules::kMinSamplesForTarget);
        EXPECT_EQ(e.stats.samples, curve.back().samples);
        return e.stats.samples;
    };
    const int loose = stop_at(0.1), tight = stop_at(0.02);
    EXPECT_LT(loose, tight);
}

TEST(Render, ManyBinsUseSeveralLaneGroups) {
    Scene s = small_phong_spheres(16, 10, 2);
    s.spectral.bins = 40;  // 3 lane groups, 8 padding lanes
    const RenderResult r = render(support::device(), s);
    EXPECT_EQ(r.spectral.size(), 16u * 10u * 40u);
    EXPECT_NE(r.stats.build_options.find("-DST_LANE_GROUPS=3"), std::string::npos);
    double sum = 0;
    for (float v : r.spectral) sum += v;
    EXPECT_GT(sum, 0);
    EXPECT_EQ(r.stats.nonfinite, 0u);
}

TEST(Render, NonFiniteLanesAreCountedAndNeverReachTheImage) {
    // A light so strong that its float32 intensity overflows to Inf: every lit lane is Inf.
    Scene s = small_phong_spheres(24, 16, 2);
    s.point_lights[0].intensity = Spectrum(s.point_lights[0].intensity.kind(), 1e39);
    const RenderResult r = render(support::device(), s);
    EXPECT_GT(r.stats.nonfinite, 0u);
    for (float v : r.spectral) ASSERT_TRUE(std::isfinite(v));
    for (float v : r.xyz) ASSERT_TRUE(std::isfinite(v));
}

TEST(Render, WavelengthImportanceSamplingIsUnbiasedAndLessNoisyOnASpikyLamp) {
    // A lamp whose tabulated spectrum is mostly two narrow peaks (a fluorescent tube's kind), over
    // a white plane. "importance" draws each bin's wavelengths by the lamp's spectrum (with a
    // uniform half) and weights them; the image means over 8 seeds agree with uniform jitter
    // within four standard errors, and the estimated error is smaller.
    const std::string base = R"({
      "camera": {"position": [0, 2, 3], "look_at": [0, 0, 0], "fov": 50},
      "film": {"width": 32, "height": 24},
      "spectral": {"bins": 8, "sampling": "SAMPLING"},
      "render": {"spp": 4},
      "materials": {"white": {"type": "lambert", "reflectance": {"rgb": [0.8, 0.5, 0.3]}}},
      "shapes": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "white"}],
      "lights": [{"type": "point", "position": [0, 2, 0], "scale": 3, "spectrum": {"table": [
        [380, 0.05], [540, 0.05], [542, 1], [544, 1], [546, 0.05], [608, 0.05], [610, 0.8], [613, 0.8], [615, 0.05], [780, 0.05]]}}]})";
    auto run = [&](const char* sampling) {
        std::string json = base;
        json.replace(json.find("SAMPLING"), 8, sampling);
        return support::over_seeds(support::scene_from_json(json));
    };
    const auto uniform = run("jittered"), importance = run("importance");
    EXPECT_LT(std::abs(uniform.mean - importance.mean), 4 * std::hypot(uniform.standard_error, importance.standard_error))
        << uniform.mean << " vs " << importance.mean;
    EXPECT_LT(importance.relative_error, uniform.relative_error);
    EXPECT_LT(importance.standard_error, uniform.standard_error);
}

TEST(Render, TheOneLaneKernelBuildsForEveryIntegratorAndWhittedMatchesIt) {
    // The scalar (1-lane) build that the benchmarks compare with must build, generic, for every
    // integrator; whitted is deterministic, so its image equals the 16-lane one.
    Scene s = load_scene(SPECTRACE_SOURCE_DIR "/scenes/retroreflector.json");
    s.film.width = 24;
    s.film.height = 16;
    s.render.spp = 2;
    RenderControls one_lane;
    one_lane.lane_width = 1;
    one_lane.generic = true;
    for (Integrator i : {Integrator::Whitted, Integrator::Path, Integrator::Light, Integrator::Hybrid, Integrator::Sppm}) {
        s.render.integrator = i;
        const RenderResult a = render(support::device(), s, one_lane);
        EXPECT_EQ(a.stats.nonfinite, 0u);
        EXPECT_GT(support::image_mean_luminance(a.xyz), 0.0);
        if (i == Integrator::Whitted) EXPECT_LT(max_relative_difference(a.spectral, render(support::device(), s).spectral), 1e-4);
    }
}

TEST(Render, FoldingTheFloatSumsIntoDoubleChangesNothingButRounding) {
    // Long renders move the device's float sums into double sums on the host every
    // kFoldSamplesPerHalf samples per half (a float sum stops taking small contributions after
    // about 2^19 of them). Folding after every 2 samples per half must give the same image and
    // the same error estimates, to float rounding, for a camera-path and a light-tracing scene.
    for (const char* name : {"phong-spheres", "laser-prism"}) {
        Scene s = load_scene(std::string(SPECTRACE_SOURCE_DIR "/scenes/") + name + ".json");
        s.film.width = 32;
        s.film.height = 20;
        s.render.spp = 16;
        RenderControls often;
        often.fold_samples_per_half = 2;
        const RenderResult plain = render(support::device(), s), folded = render(support::device(), s, often);
        ASSERT_EQ(plain.spectral.size(), folded.spectral.size());
        float peak = 0;
        for (float v : plain.spectral) peak = std::max(peak, std::abs(v));
        for (std::size_t i = 0; i < plain.spectral.size(); ++i)
            ASSERT_NEAR(folded.spectral[i], plain.spectral[i], 1e-5f * peak) << name << " value " << i;
        ASSERT_EQ(plain.stats.error_curve.size(), folded.stats.error_curve.size());
        for (std::size_t i = 0; i < plain.stats.error_curve.size(); ++i)
            EXPECT_NEAR(folded.stats.error_curve[i].relative_error, plain.stats.error_curve[i].relative_error,
                        1e-4 * plain.stats.error_curve[i].relative_error + 1e-9)
                << name << " checkpoint " << i;
    }
}
