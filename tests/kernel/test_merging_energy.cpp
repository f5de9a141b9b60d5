// Energy in hybrid's parts (light tracer, photon merging, path tracer): a furnace-style closed
// scene whose answer is known, rendered with the light owned by different parts. Nothing may be
// counted twice or left out: every split of the work sums to the same analytic radiance.
//
// The room is the inside of a Lambert sphere of radius R and albedo a, with a point light of
// intensity I at its centre inside a lossless glass ball (also centred). The light leaves the ball
// radially, so the walls see the irradiance I / R^2 everywhere; a sphere's inside sees all of
// itself, so each diffuse bounce turns a uniform radiosity B into a uniform irradiance B; and the
// ball, being lossless, hands any wall radiance on unchanged (its R + T = 1 at every crossing, and
// the n^2 radiance factors cancel in and out). So every ray from the camera, into the ball, off it
// or past it, sees L_k = I / (pi R^2) (a + a^2 + ... + a^k) with k diffuse bounces allowed.
#include <gtest/gtest.h>

#include <cmath>

#include <fmt/format.h>

#include "render/kernel_plan.h"
#include "render/renderer.h"
#include "test_support.h"

using namespace spectrace;

namespace {

constexpr double kRoomRadius = 2, kBallRadius = 0.5, kAlbedo = 0.5, kIntensity = 1;
constexpr double kCameraZ = 1.2, kHalfFov = 45;  // degrees
constexpr int kSize = 32;

double analytic_radiance(int diffuse_bounces) {
    double sum = 0, ak = 1;
    for (int k = 1; k <= diffuse_bounces; ++k) sum += ak *= kAlbedo;
    return kIntensity / (M_PI * kRoomRadius * kRoomRadius) * sum;
}

// `ball`: the glass ball's index ("" for none).
std::string room_scene(const std::string& integrator, const std::string& ball, int diffuse_bounces, std::uint32_t seed, int spp) {
    const std::string ball_shape =
        ball.empty() ? "" : fmt::format(R"(, {{"type": "sphere", "center": [0, 0, 0], "radius": {}, "material": "ball"}})", kBallRadius);
    return fmt::format(R"({{"camera": {{"position": [0, 0, {}], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": {}}},
        "film": {{"width": {}, "height": {}}}, "spectral": {{"range": [400, 700], "bins": 16}},
        "render": {{"integrator": "{}", "spp": {}, "max_depth": 32, "max_diffuse_depth": {}, "seed": {}}},
        "materials": {{"wall": {{"type": "lambert", "reflectance": {}}}, "ball": {{"type": "dielectric", "ior": {}}}}},
        "shapes": [{{"type": "sphere", "center": [0, 0, 0], "radius": {}, "material": "wall"}}{}],
        "lights": [{{"type": "point", "position": [0, 0, 0], "spectrum": 1, "scale": {}}}]}})",
                       kCameraZ, 2 * kHalfFov, kSize, kSize, integrator, spp, diffuse_bounces, seed, kAlbedo,
                       ball.empty() ? "1.5" : ball, kRoomRadius, ball_shape, kIntensity);
}

// The mean radiance (over bins and pixels) of the pixels that see the wall through the ball (well
// inside its outline) and of those that see the wall past it (well outside).
struct Regions {
    double through = 0, past = 0;
};
Regions region_means(const RenderResult& r) {
    const double outline = std::atan(kBallRadius / std::sqrt(kCameraZ * kCameraZ - kBallRadius * kBallRadius));
    const double t = std::tan(kHalfFov * M_PI / 180);
    const std::size_t nb = static_cast<std::size_t>(r.bins.count());
    double sums[2] = {0, 0};
    int counts[2] = {0, 0};
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const double u = ((x + 0.5) / kSize * 2 - 1) * t, v = ((y + 0.5) / kSize * 2 - 1) * t;
            const double angle = std::atan(std::hypot(u, v));
            const int region = angle < 0.7 * outline ? 0 : angle > 1.3 * outline ? 1 : -1;
            if (region < 0) continue;
            for (std::size_t b = 0; b < nb; ++b) sums[region] += r.spectral[(static_cast<std::size_t>(y) * kSize + x) * nb + b];
            counts[region] += static_cast<int>(nb);
        }
    return {sums[0] / counts[0], sums[1] / counts[1]};
}

struct Split {
    const char* name;
    std::string integrator;
    std::string ball;
    bool merges;
};

// Over seeds, each region's mean against the analytic radiance: within Student's t at the Sidak
// level for all the checks of the test together (1e-3 in all), plus float rounding (1e-5 of it:
// next-event estimation of a point light in a sphere has almost no variance).
void expect_analytic(const Split& split, int diffuse_bounces, int spp, int checks) {
    constexpr int kSeeds = 16;
    std::vector<std::vector<double>> per_seed;
    for (std::uint32_t seed = 1; seed <= kSeeds; ++seed) {
        const Scene scene = support::scene_from_json(room_scene(split.integrator, split.ball, diffuse_bounces, seed, spp));
        ASSERT_EQ(plan_kernels(scene).features.photon_merging, split.merges) << split.name;
        const RenderResult r = render(support::device(), scene);
        ASSERT_EQ(r.stats.nonfinite, 0u) << split.name;
        ASSERT_EQ(r.stats.dropped_photons, 0u) << split.name;
        const Regions m = region_means(r);
        per_seed.push_back({m.through, m.past});
    }
    const support::OverSeeds over = support::over_seed_values(per_seed);
    const double t = support::student_t_two_sided_quantile(1 - std::pow(1 - 1e-3, 1.0 / checks), kSeeds - 1);
    const double expected = analytic_radiance(diffuse_bounces);
    const char* region[2] = {"through the ball", "past the ball"};
    for (int i = 0; i < 2; ++i)
        EXPECT_NEAR(over.mean[i], expected, t * std::sqrt(over.variance_of_mean[i]) + 1e-5 * expected)
            << split.name << ", the wall seen " << region[i] << " (" << diffuse_bounces << " diffuse bounces)";
}

}  // namespace

TEST(MergingEnergy, EverySplitOfTheWorkSumsToTheFurnacesAnalyticRadiance) {
    // hybrid: the light part links the wall seen past the ball (L S D+ E), merging owns it seen
    // through or in the ball (L S D+ S+ E, the photons left at every bounce). sppm: merging owns
    // both. Without the ball the path tracer owns it all by next-event estimation. With one diffuse
    // bounce, and with three (where a photon's particle has scattered before).
    const std::string glass = "{\"catalogue\": \"N-BK7\"}";
    const std::vector<Split> splits = {{"hybrid, glass ball", "hybrid", glass, true},
                                       {"sppm, glass ball", "sppm", glass, true},
                                       {"hybrid, no ball", "hybrid", "", false}};
    const int checks = 2 * 2 * static_cast<int>(splits.size());
    for (int bounces : {1, 3})
        for (const Split& s : splits) expect_analytic(s, bounces, 24, checks);
}

TEST(MergingEnergy, WithoutMergingTheWallSeenThroughTheBallIsNobodys) {
    // The control: the same room with merging off leaves the light seen through or in the ball
    // out (the path tracer cannot reach a point light inside glass, the light tracer's links do not
    // pass the ball), and keeps the wall seen past it.
    Scene s = support::scene_from_json(room_scene("hybrid", "{\"catalogue\": \"N-BK7\"}", 1, 1, 8));
    s.render.photon_merging = false;
    const Regions m = region_means(render(support::device(), s));
    EXPECT_LT(m.through, 1e-3 * analytic_radiance(1));
    EXPECT_NEAR(m.past, analytic_radiance(1), 0.05 * analytic_radiance(1));
}
