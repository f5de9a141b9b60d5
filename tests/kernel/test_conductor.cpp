// Conductors in the kernel: the complex Fresnel reflectance against the amplitudes computed with
// std::complex on the host, and whole renders of a metal against a mirror whose reflectance is
// that Fresnel value at the view's angle.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include <fmt/format.h>

#include "probe_scene.h"
#include "render/features.h"
#include "render/renderer.h"
#include "scene/scene_loader.h"
#include "spectral/metals.h"
#include "test_support.h"

using namespace spectrace;

namespace {

constexpr double kDeg = M_PI / 180.0;

// (|r_s|^2 + |r_p|^2) / 2 from the complex amplitudes, eta = n + i k over the incident medium:
// r_s = (cos - q) / (cos + q), r_p = (eta^2 cos - q) / (eta^2 cos + q), q = sqrt(eta^2 - sin^2)
// (the principal root: the refracted wave decays into the metal).
double complex_fresnel(double cos_i, double n, double k) {
    const std::complex<double> eta(n, k), e2 = eta * eta;
    const std::complex<double> q = std::sqrt(e2 - (1 - cos_i * cos_i));
    const std::complex<double> rs = (cos_i - q) / (cos_i + q), rp = (e2 * cos_i - q) / (e2 * cos_i + q);
    return 0.5 * (std::norm(rs) + std::norm(rp));
}

std::vector<float> kernel_conductor(const std::vector<float>& c, const std::vector<float>& n, const std::vector<float>& k,
                                    bool fp64) {
    support::ProbeScene probe(support::empty_scene(), support::centre_wavelengths(380, 780), fp64);
    cl::Kernel kernel = probe.kernel("probe_fresnel_conductor");
    kernel.setArg(0, probe.input(c));
    kernel.setArg(1, probe.input(n));
    kernel.setArg(2, probe.input(k));
    const cl::Buffer out = probe.output(c.size());
    kernel.setArg(3, out);
    return probe.run(kernel, c.size(), out, c.size());
}

}  // namespace

TEST(Conductor, FresnelInTheKernelEqualsTheComplexAmplitudes) {
    // Gold, silver, copper and aluminium near 400, 550 and 700 nm (Johnson and Christy; Rakic), a
    // dielectric seen from both sides (k = 0: total reflection beyond 41.8 degrees from inside), an
    // index near 1, a whisper of absorption and a strongly absorbing metal, at 0-90 degrees.
    const double nk[][2] = {{1.47, 1.952}, {0.43, 2.455}, {0.13, 4.103}, {0.05, 2.070}, {0.06, 3.586}, {0.04, 4.838},
                            {1.32, 2.116}, {1.02, 2.577}, {0.21, 4.205}, {0.52135, 5.0008}, {1.0728, 6.7839},
                            {1.8301, 8.0601}, {1.5, 0}, {1 / 1.5, 0}, {1.0001, 0}, {1.5, 1e-6}, {3, 30}};
    std::vector<float> c, n, k;
    for (const auto& m : nk)
        for (double deg : {0.0, 10.0, 30.0, 45.0, 56.3, 60.0, 75.0, 80.0, 85.0, 88.0, 89.5, 89.99, 90.0}) {
            c.push_back(deg == 90 ? 0.0f : static_cast<float>(std::cos(deg * kDeg)));
            n.push_back(static_cast<float>(m[0]));
            k.push_back(static_cast<float>(m[1]));
        }
    for (bool fp64 : {false, true}) {
        const auto r = kernel_conductor(c, n, k, fp64);
        for (std::size_t i = 0; i < c.size(); ++i) {
            const double exact = complex_fresnel(c[i], n[i], k[i]);
            ASSERT_TRUE(std::isfinite(r[i])) << i;
            EXPECT_NEAR(r[i], exact, fp64 ? 1e-7 : 4e-6 * std::max(1.0, 10 * exact))
                << (fp64 ? "fp64" : "fp32") << " cos " << c[i] << " n " << n[i] << " k " << k[i];
            EXPECT_LE(r[i], 1.0f);
            EXPECT_GE(r[i], 0.0f);
        }
    }
}

TEST(Conductor, NormalAndGrazingIncidence) {
    // At normal incidence ((n-1)^2 + k^2) / ((n+1)^2 + k^2); at grazing incidence everything reflects.
    std::vector<float> c, n, k;
    for (const auto& m : std::vector<std::pair<float, float>>{{0.29f, 2.863f}, {0.05f, 3.858f}, {1.3660f, 7.4052f}}) {
        for (float ci : {1.0f, 0.0f}) {
            c.push_back(ci);
            n.push_back(m.first);
            k.push_back(m.second);
        }
    }
    const auto r = kernel_conductor(c, n, k, false);
    for (std::size_t i = 0; i < c.size(); i += 2) {
        EXPECT_NEAR(r[i], normal_reflectance(n[i], k[i]), 1e-6) << n[i];
        EXPECT_EQ(r[i + 1], 1.0f) << n[i];
    }
}

TEST(Conductor, AMetalReflectsTheSkyAsAMirrorOfItsFresnelReflectance) {
    // The renderer's whole path (catalogue, spectrum rows, kernel) against a mirror whose reflectance
    // is the host's complex Fresnel value at the view's angle, tabulated at the lane wavelengths
    // (bin centres): the two images agree to float rounding, in whitted and in path.
    const MetalIndex gold = *catalogue_metal("Au");
    for (const char* integrator : {"whitted", "path"})
        for (double deg : {0.0, 45.0, 75.0, 87.0})
            support::expect_reflects_like_mirror(R"({"type": "conductor", "metal": "Au"})", deg, [&](double nm) {
                return complex_fresnel(std::cos(deg * kDeg), gold.n_at(nm), gold.k_at(nm));
            }, integrator, 2e-5);
}

TEST(Conductor, OnlyScenesWithAMetalCompileItIn) {
    const Scene metal = support::scene_from_json(support::plane_under_sky(30, R"({"type": "conductor", "metal": "Cu"})", "path"));
    const Scene mirror = support::scene_from_json(support::plane_under_sky(30, R"({"type": "mirror"})", "path"));
    EXPECT_TRUE(analyse_features(metal, false).conductor);
    EXPECT_TRUE(analyse_features(metal, false).mirror);
    EXPECT_FALSE(analyse_features(mirror, false).conductor);
    EXPECT_NE(analyse_features(metal, false).build_options().find("-DST_HAS_CONDUCTOR"), std::string::npos);
    EXPECT_EQ(analyse_features(mirror, false).build_options().find("ST_HAS_CONDUCTOR"), std::string::npos);
}
