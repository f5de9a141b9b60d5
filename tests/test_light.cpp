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

namespace {

// A glass sphere just above a Lambert floor under a point light, seen from a camera that looks
// under the sphere at the floor (the sphere itself is out of the frame): direct light (the path
// tracer's share in hybrid) and the caustic the sphere focuses there (the light tracer's share).
Scene caustic_scene(Integrator integrator) {
    Scene s = support::scene_from_json(R"({
      "camera": {"position": [0, 0.04, 2.5], "look_at": [0, 0, 0], "fov": 3},
      "film": {"width": 48, "height": 32},
      "render": {"spp": 32, "max_depth": 16, "seed": 4},
      "materials": {"glass": {"type": "dielectric", "ior": 1.5}, "floor": {"type": "lambert", "reflectance": 0.8}},
      "shapes": [{"type": "sphere", "center": [0, 0.6, 0], "radius": 0.5, "material": "glass"},
                 {"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "floor"}],
      "lights": [{"type": "point", "position": [0.3, 3, 0.2], "spectrum": {"illuminant": "D65"}, "scale": 10}]})");
    s.render.integrator = integrator;
    return s;
}

}  // namespace

TEST(Hybrid, EqualsTheLightTracerWhereOnlyABeamShines) {
    // In newton-prism every path starts at the beam: the light tracer's share; the path tracer
    // adds exactly nothing, so hybrid gives light's image bit for bit.
    Scene s = load_scene(SPECTRACE_SOURCE_DIR "/scenes/newton-prism.json");
    s.film.width = 48;
    s.film.height = 27;
    s.render.spp = 2;
    s.render.integrator = Integrator::Light;
    const RenderResult light = render(support::device(), s);
    s.render.integrator = Integrator::Hybrid;
    const RenderResult hybrid = render(support::device(), s);
    EXPECT_EQ(light.spectral, hybrid.spectral);
}

TEST(Hybrid, CountsEveryPathOnceAndFindsTheCaustic) {
    // The camera sees only the floor, so light tracing alone finds every path here (direct light
    // and caustic); hybrid splits the same paths between its two parts, so the two agree in the
    // mean; the path tracer alone misses the caustic (a point light through glass): darker.
    // A caustic's estimate is heavy-tailed, so the standard error comes from independent renders
    // (8 seeds each), not from the per-pixel estimate.
    auto over_seeds = [](Integrator integrator) {
        std::vector<double> m;
        for (std::uint32_t seed = 1; seed <= 8; ++seed) {
            Scene s = caustic_scene(integrator);
            s.render.seed = seed;
            m.push_back(image_mean(render(support::device(), s)));
        }
        double mean = 0, var = 0;
        for (double x : m) mean += x / double(m.size());
        for (double x : m) var += (x - mean) * (x - mean) / double(m.size() - 1);
        return std::pair{mean, std::sqrt(var / double(m.size()))};
    };
    const auto [light, se_light] = over_seeds(Integrator::Light);
    const auto [hybrid, se_hybrid] = over_seeds(Integrator::Hybrid);
    const auto [path, se_path] = over_seeds(Integrator::Path);
    const double se = std::hypot(se_light, se_hybrid);
    EXPECT_LT(std::abs(hybrid - light), 4 * se + 1e-3 * light) << hybrid << " vs " << light << " se " << se;
    EXPECT_LT(path + 8 * std::hypot(se_path, se_hybrid), hybrid) << path << " vs " << hybrid;
}
