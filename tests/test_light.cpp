// The light integrator (particle tracing with splats to the camera).
#include <gtest/gtest.h>

#include <cmath>

#include "render/renderer.h"
#include "scene/scene_loader.h"
#include "test_support.h"

using namespace spectrace;

namespace {

double image_mean(const RenderResult& r) {
    double m = 0;
    for (std::size_t i = 1; i < r.xyz.size(); i += 3) m += r.xyz[i];  // Y
    return m / double(r.xyz.size() / 3);
}

}  // namespace

TEST(Light, AgreesWithWhittedOnDirectLight) {
    // A Lambert plane under a point light: whitted's shadow rays are exact; the light tracer
    // estimates the same image from particles. The image mean must agree within four standard
    // errors, taken from the light render's own two-halves error estimate over its pixels.
    Scene s = load_scene(SPECTRACE_SOURCE_DIR "/scenes/lambert-d65.json");
    s.film.width = 48;
    s.film.height = 32;
    s.render.spp = 64;
    const RenderResult w = render(support::device(), s);
    s.render.integrator = Integrator::Light;
    const RenderResult l = render(support::device(), s);
    const double pixels = 48.0 * 32.0;
    const double se = l.stats.relative_error / std::sqrt(pixels);  // of the image mean, relative
    EXPECT_LT(std::abs(image_mean(l) / image_mean(w) - 1), 4 * se + 2e-3) << "se " << se;
    EXPECT_EQ(l.stats.nonfinite, 0u);
}

TEST(Light, IsDeterministicForItsSeed) {
    // Splats add in 64-bit fixed point, so the order of the atomic additions does not matter.
    Scene s = load_scene(SPECTRACE_SOURCE_DIR "/scenes/newton-prism.json");
    s.film.width = 64;
    s.film.height = 36;
    s.render.spp = 2;
    const RenderResult a = render(support::device(), s);
    const RenderResult b = render(support::device(), s);
    EXPECT_EQ(a.spectral, b.spectral);
    EXPECT_GT(a.stats.lane_splits, 0u);
}

TEST(Light, NewtonPrismPutsEveryBinOnTheScreenRedHighest) {
    // The rainbow: every traced bin reaches the screen, and the centroid of each bin's light
    // moves monotonically up the image from violet to red (red is deviated least).
    Scene s = load_scene(SPECTRACE_SOURCE_DIR "/scenes/newton-prism.json");
    s.film.width = 120;
    s.film.height = 68;
    s.render.spp = 4;
    s.spectral.bins = 8;
    s.spectral.jitter = false;
    const RenderResult r = render(support::device(), s);
    const std::size_t bins = 8;
    std::vector<double> row(bins, 0.0), weight(bins, 0.0);
    for (int y = 0; y < r.height; ++y)
        for (int x = 0; x < r.width; ++x)
            for (std::size_t b = 0; b < bins; ++b) {
                const double v = r.spectral[(static_cast<std::size_t>(y) * r.width + x) * bins + b];
                row[b] += v * y;
                weight[b] += v;
            }
    for (std::size_t b = 0; b < bins; ++b) ASSERT_GT(weight[b], 0.0) << "bin " << b;
    for (std::size_t b = 1; b < bins; ++b) EXPECT_LT(row[b] / weight[b], row[b - 1] / weight[b - 1]) << "bin " << b;
}
