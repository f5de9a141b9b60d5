// Importance sampling of an environment map (kernels/environment.cl), in the kernel: directions
// fall on the texels in proportion to luminance x sin theta (a chi-square test), each with the
// density environment_pdf gives it back, and the densities integrate to one over the sphere.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <fmt/format.h>

#include "probe_scene.h"
#include "spectral/cie.h"
#include "test_support.h"

using namespace spectrace;

namespace {

constexpr int kW = 32, kH = 16;

// A map whose luminance varies over rows and columns, with a bright patch and a black band.
std::array<float, 3> texel(int x, int y) {
    if (y == 3) return {0, 0, 0};
    const float base = 0.05f + 0.02f * static_cast<float>(x % 7) + 0.01f * static_cast<float>(y);
    if (x >= 20 && x < 23 && y >= 5 && y < 8) return {40, 30, 20};
    return {base, 0.5f * base, 2 * base};
}

double luminance(const std::array<float, 3>& c) { return cie::linear_rec709_to_xyz({c[0], c[1], c[2]})[1]; }

}  // namespace

TEST(EnvironmentSampling, DirectionsFollowLuminanceTimesSinThetaWithTheirOwnDensity) {
    const std::string map = support::write_environment_map("sampling", kW, kH, texel);
    const double turn = 30 * M_PI / 180;
    const Scene scene = support::scene_from_json(fmt::format(R"({{"camera": {{"position": [0, 0, 1], "look_at": [0, 0, 0]}},
        "background": {{"image": "{}", "rotation": 30}}, "materials": {{}}, "shapes": []}})", map));
    support::ProbeScene probe(scene, support::centre_wavelengths(380, 780));
    const int n = 400000;
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(0.f, 1.f);
    std::vector<float> us(2 * static_cast<std::size_t>(n));
    for (float& v : us) v = std::min(u(rng), 0.99999994f);
    cl::Kernel k = probe.kernel("probe_environment_sample");
    int a = probe.bind_scene(k);
    k.setArg(a++, probe.input(us));
    const cl::Buffer out = probe.output(6 * static_cast<std::size_t>(n));
    k.setArg(a++, out);
    const std::vector<float> got = probe.run(k, static_cast<std::size_t>(n), out, 6 * static_cast<std::size_t>(n));

    // Each direction's texel, by the convention of scene/environment_map.h (turned back by 30 degrees).
    std::vector<double> count(kW * kH, 0.0);
    double inverse_pdf = 0, inverse_pdf2 = 0;
    int mismatched = 0;
    for (int i = 0; i < n; ++i) {
        const double dx = got[6 * i], dy = got[6 * i + 1], dz = got[6 * i + 2], pdf = got[6 * i + 3], back = got[6 * i + 4];
        ASSERT_GT(pdf, 0) << i;
        const double x = std::cos(turn) * dx - std::sin(turn) * dz, z = std::sin(turn) * dx + std::cos(turn) * dz;
        const double uu = 0.5 + std::atan2(x, -z) / (2 * M_PI), vv = std::acos(std::clamp(dy, -1.0, 1.0)) / M_PI;
        const int tx = std::min(static_cast<int>(uu * kW), kW - 1), ty = std::min(static_cast<int>(vv * kH), kH - 1);
        count[static_cast<std::size_t>(ty * kW + tx)] += 1;
        if (std::abs(back - pdf) > 1e-3 * pdf) ++mismatched;  // a direction on a texel's edge may read its neighbour
        inverse_pdf += 1 / pdf;
        inverse_pdf2 += 1 / (pdf * pdf);
    }
    EXPECT_LT(mismatched, n / 1000) << "directions whose density environment_pdf reads otherwise";
    // E[1 / pdf] is the solid angle the density covers: the sphere but the black band (row 3).
    const double band = 2 * M_PI * (std::cos(3 * M_PI / kH) - std::cos(4 * M_PI / kH));
    const double mean = inverse_pdf / n, se = std::sqrt((inverse_pdf2 / n - mean * mean) / n);
    EXPECT_NEAR(mean, 4 * M_PI - band, 4 * se) << "mean of 1 / pdf, the solid angle sampled";

    // Chi-square over the texels against luminance x sin(theta at the row's centre).
    std::vector<double> weight(kW * kH);
    double total = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) total += weight[static_cast<std::size_t>(y * kW + x)] = luminance(texel(x, y)) * std::sin(M_PI * (y + 0.5) / kH);
    double chi2 = 0;
    int cells = 0;
    for (int t = 0; t < kW * kH; ++t) {
        const double expected = n * weight[static_cast<std::size_t>(t)] / total;
        if (expected == 0) {
            EXPECT_EQ(count[static_cast<std::size_t>(t)], 0) << "a black texel drawn: " << t;
            continue;
        }
        chi2 += (count[static_cast<std::size_t>(t)] - expected) * (count[static_cast<std::size_t>(t)] - expected) / expected;
        ++cells;
    }
    // The 1 - 1e-4 quantile of chi-square with cells - 1 degrees of freedom (Wilson-Hilferty).
    const double dof = cells - 1, z = 3.719;
    const double limit = dof * std::pow(1 - 2 / (9 * dof) + z * std::sqrt(2 / (9 * dof)), 3);
    RecordProperty("chi2", fmt::format("{:.1f} over {} dof (limit {:.1f})", chi2, dof, limit));
    EXPECT_LT(chi2, limit) << dof << " degrees of freedom";
}
