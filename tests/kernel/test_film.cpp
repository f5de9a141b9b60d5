// Thin films in the kernel: Airy's sum against an independent characteristic-matrix computation
// (Macleod, Thin-Film Optical Filters, ch. 2) on the host, the quarter-wave coating's closed form,
// and whole renders of coated glass and a coated metal against mirrors of the host's reflectance.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <functional>

#include <fmt/format.h>

#include "probe_scene.h"
#include "render/features.h"
#include "render/renderer.h"
#include "spectral/metals.h"
#include "test_support.h"

using namespace spectrace;

namespace {

constexpr double kDeg = M_PI / 180.0;
using cplx = std::complex<double>;

// R of a film (n2, d nm) on a substrate n3 (complex) seen from n1 at angle cos_i, wavelength nm,
// by the characteristic matrix: per polarisation the tilted admittances (s: n cos theta,
// p: n / cos theta), M = [[cos b, -i sin b / y2], [-i y2 sin b, cos b]], b = 2 pi n2 d cos theta2 /
// lambda, (B, C) = M (1, y3), r = (y1 B - C) / (y1 B + C). M is used divided by cos b (r does not
// change), so that a thick evanescent film (cos b overflowing) stays finite.
double matrix_reflectance(double cos_i, double n1, double n2, cplx n3, double d, double nm) {
    const double s = n1 * std::sqrt(std::max(0.0, 1 - cos_i * cos_i));
    auto cos_in = [&](cplx n) { return std::sqrt(1.0 - (s / n) * (s / n)); };
    const cplx c1 = cos_i, c2 = cos_in(n2), c3 = cos_in(n3);
    const cplx b = 2 * M_PI * n2 * d * c2 / nm;
    double r_total = 0;
    for (bool p : {false, true}) {
        const cplx y1 = p ? n1 / c1 : n1 * c1, y2 = p ? n2 / c2 : n2 * c2, y3 = p ? n3 / c3 : n3 * c3;
        const cplx i(0, 1);
        const cplx tb = std::tan(b);
        const cplx B = 1.0 + (-i * tb / y2) * y3;
        const cplx C = -i * y2 * tb + y3;
        r_total += 0.5 * std::norm((y1 * B - C) / (y1 * B + C));
    }
    return r_total;
}

struct FilmCase {
    float cos_i, n1, n2, n3, k3, k0d;
};

// One value per case from the film probe `kernel_name` (kernels/probes.cl).
std::vector<float> film_probe(const char* kernel_name, const std::vector<FilmCase>& cases, bool fp64) {
    support::ProbeScene probe(support::empty_scene(), support::centre_wavelengths(380, 780), fp64);
    std::vector<float> in;
    for (const FilmCase& c : cases) in.insert(in.end(), {c.cos_i, c.n1, c.n2, c.n3, c.k3, c.k0d});
    cl::Kernel k = probe.kernel(kernel_name);
    k.setArg(0, probe.input(in));
    const cl::Buffer out = probe.output(cases.size());
    k.setArg(1, out);
    return probe.run(k, cases.size(), out, cases.size());
}

std::vector<float> kernel_film(const std::vector<FilmCase>& cases, bool fp64) { return film_probe("probe_film", cases, fp64); }

}  // namespace

TEST(Film, AirysSumEqualsTheCharacteristicMatrix) {
    // Five thicknesses (none, thinner than a quarter wave, about a quarter and a half wave of MgF2
    // at 550 nm, a micrometre) at three angles and three wavelengths, on four stacks: MgF2 on crown
    // glass, a soap film in air, the same coating seen from inside the glass (total reflection at
    // 45 and 70 degrees, tunnelling through the film), and a film on gold.
    struct Stack {
        double n1, n2, n3, k3;
    };
    const Stack stacks[] = {{1, 1.38, 1.52, 0}, {1, 1.33, 1, 0}, {1.52, 1.38, 1, 0}, {1, 1.38, 0.29, 2.863}};
    std::vector<FilmCase> cases;
    for (const Stack& st : stacks)
        for (double d : {0.0, 40.0, 99.6, 199.3, 1000.0})
            for (double deg : {0.0, 45.0, 70.0})
                for (double nm : {420.0, 550.0, 680.0})
                    cases.push_back({static_cast<float>(std::cos(deg * kDeg)), static_cast<float>(st.n1), static_cast<float>(st.n2),
                                     static_cast<float>(st.n3), static_cast<float>(st.k3), static_cast<float>(2 * M_PI * d / nm)});
    for (bool fp64 : {false, true}) {
        const auto r = kernel_film(cases, fp64);
        for (std::size_t i = 0; i < cases.size(); ++i) {
            const FilmCase& c = cases[i];
            // The same float inputs on both sides: d / nm from k0d.
            const double exact = matrix_reflectance(c.cos_i, c.n1, c.n2, cplx(c.n3, c.k3), c.k0d / (2 * M_PI), 1.0);
            ASSERT_TRUE(std::isfinite(r[i])) << i;
            EXPECT_NEAR(r[i], exact, fp64 ? 1e-6 : 2e-5 * std::max(1.0, 10 * exact))
                << (fp64 ? "fp64" : "fp32") << " cos " << c.cos_i << " n " << c.n1 << "/" << c.n2 << "/" << c.n3 << "+" << c.k3
                << "i, 2 pi d / lambda " << c.k0d;
        }
    }
}

TEST(Film, StiffCasesStayFiniteAndWithinZeroAndOne) {
    // Grazing incidence to 89.999 degrees, films from 0 to 100 um (phases of thousands of radians),
    // film indices near 1 and high, substrates near the film's index, inside total reflection and
    // strongly absorbing: every reflectance finite and in [0, 1], and the complex and real forms
    // agree with the matrix within float rounding of the phase (2 pi d / lambda up to 1.7e3).
    std::vector<FilmCase> cases;
    const double stacks[][4] = {{1, 1.0001, 1.0002, 0}, {1, 4, 1.5, 0}, {1.5, 1.38, 1, 0}, {1, 1.33, 1, 0},
                                {1, 2.4, 2.9, 3.9}, {1, 1.5, 0.05, 4}, {2.4, 1.0001, 1, 0}};
    for (const auto& st : stacks)
        for (double d : {0.0, 1.0, 5000.0, 1e5})
            for (double deg : {0.0, 60.0, 89.0, 89.9, 89.999})
                for (double nm : {380.0, 830.0})
                    cases.push_back({static_cast<float>(std::cos(deg * kDeg)), static_cast<float>(st[0]), static_cast<float>(st[1]),
                                     static_cast<float>(st[2]), static_cast<float>(st[3]), static_cast<float>(2 * M_PI * d / nm)});
    const auto r = kernel_film(cases, false);
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const FilmCase& c = cases[i];
        ASSERT_TRUE(std::isfinite(r[i])) << i;
        EXPECT_GE(r[i], 0.0f) << i;
        EXPECT_LE(r[i], 1.0f) << i;
        // Float rounding of a phase of 2 k0d q2 radians moves cos by up to ~1e-7 times it.
        const double exact = matrix_reflectance(c.cos_i, c.n1, c.n2, cplx(c.n3, c.k3), c.k0d / (2 * M_PI), 1.0);
        EXPECT_NEAR(r[i], exact, 3e-5 + 4e-7 * 2 * c.k0d * c.n2) << "cos " << c.cos_i << " n " << c.n1 << "/" << c.n2 << "/" << c.n3
                                                                  << "+" << c.k3 << "i, 2 pi d / lambda " << c.k0d;
    }
}

TEST(Film, AQuarterWaveOfMgF2OnCrownGlassAt550nm) {
    // R = ((n0 ns - n1^2) / (n0 ns + n1^2))^2 = 1.26 % against 4.26 % for the bare glass.
    const double n1 = 1.38, ns = 1.52, d = 550 / (4 * n1);
    const auto r = kernel_film({{1.0f, 1.0f, 1.38f, 1.52f, 0.0f, static_cast<float>(2 * M_PI * d / 550)},
                                {1.0f, 1.0f, 1.38f, 1.52f, 0.0f, 0.0f}},
                               false);
    const double coated = std::pow((ns - n1 * n1) / (ns + n1 * n1), 2), bare = std::pow((ns - 1) / (ns + 1), 2);
    EXPECT_NEAR(coated, 0.0126, 1e-4);
    EXPECT_NEAR(r[0], coated, 1e-6);
    EXPECT_NEAR(r[1], bare, 1e-6);
}

TEST(Film, CoatedGlassAndCoatedGoldReflectTheSkyByTheFilmsReflectance) {
    // The renderer's whole path (the film's rows, its thickness, the interface) against a mirror of
    // the characteristic matrix's value, at the thickness the film has at the hit point (it varies
    // with height: 100 nm at y = -1 to 300 nm at y = 1, so 200 nm at y = 0).
    for (double deg : {0.0, 50.0, 80.0}) {
        support::expect_reflects_like_mirror(R"({"type": "dielectric", "ior": 1.52, "coating": {"ior": 1.38, "thickness": 99.6}})", deg,
                           [&](double nm) { return matrix_reflectance(std::cos(deg * kDeg), 1, 1.38, 1.52, 99.6, nm); });
        support::expect_reflects_like_mirror(R"({"type": "dielectric", "ior": 1.52, "coating": {"ior": 1.38, "thickness": {"from": [-1, 100], "to": [1, 300]}}})",
                           deg, [&](double nm) { return matrix_reflectance(std::cos(deg * kDeg), 1, 1.38, 1.52, 200, nm); });
        const MetalIndex gold = *catalogue_metal("Au");
        support::expect_reflects_like_mirror(R"({"type": "conductor", "metal": "Au", "coating": {"ior": 1.5, "thickness": 150}})", deg, [&](double nm) {
            return matrix_reflectance(std::cos(deg * kDeg), 1, 1.5, cplx(gold.n_at(nm), gold.k_at(nm)), 150, nm);
        });
    }
}

TEST(Film, OnlyScenesWithAFilmCompileItIn) {
    const Scene coated = support::scene_from_json(support::plane_under_sky(0, R"({"type": "dielectric", "ior": 1.5, "coating": {"ior": 1.38, "thickness": 100}})"));
    const Scene bare = support::scene_from_json(support::plane_under_sky(0, R"({"type": "dielectric", "ior": 1.5})"));
    EXPECT_NE(analyse_features(coated, false).build_options().find("-DST_HAS_COATING"), std::string::npos);
    EXPECT_EQ(analyse_features(bare, false).build_options().find("ST_HAS_COATING"), std::string::npos);
}

namespace {

// The phase between a film's transmitted s and p amplitudes by the characteristic matrix (as
// matrix_reflectance; real indices): t = 2 y1 / (y1 B + C) per polarisation, of the tangential
// field, which for p differs from the field's amplitude by a real positive factor.
double matrix_transmission_phase(double cos_i, double n1, double n2, double n3, double d, double nm) {
    const double s = n1 * std::sqrt(std::max(0.0, 1 - cos_i * cos_i));
    auto cos_in = [&](double n) { return std::sqrt(cplx(1.0 - (s / n) * (s / n))); };
    const cplx c1 = cos_i, c2 = cos_in(n2), c3 = cos_in(n3);
    const cplx b = 2 * M_PI * n2 * d * c2 / nm, i(0, 1), tb = std::tan(b);
    cplx t[2];
    for (int p : {0, 1}) {
        const cplx y1 = p ? n1 / c1 : n1 * c1, y2 = p ? n2 / c2 : n2 * c2, y3 = p ? n3 / c3 : n3 * c3;
        const cplx B = 1.0 + (-i * tb / y2) * y3, C = -i * y2 * tb + y3;
        t[p] = 2.0 * y1 / (y1 * B + C);
    }
    return std::arg(t[0] * std::conj(t[1]));
}

}  // namespace

TEST(Film, TransmittedPhaseBetweenSAndPEqualsTheCharacteristicMatrix) {
    // What a film does to the light it lets through, with polarisation on: the phase between its
    // s and p parts (0 for a bare interface and for any film at normal incidence). MgF2 and TiO2 on
    // crown glass, a soap film in air, MgF2 seen from inside the glass (up to 40 degrees: beyond 41
    // nothing leaves), and a film of 1.2 between 1.52 and 1.45 that light tunnels through at 60
    // degrees; five thicknesses, three angles, 550 nm.
    struct Stack {
        double n1, n2, n3, steepest;
    };
    const Stack stacks[] = {{1, 1.38, 1.52, 60}, {1, 2.4, 1.52, 60}, {1, 1.33, 1, 60}, {1.52, 1.38, 1, 40}, {1.52, 1.2, 1.45, 60}};
    std::vector<FilmCase> cases;
    std::vector<double> expected;
    for (const Stack& st : stacks)
        for (double d : {0.0, 40.0, 99.6, 199.3, 1000.0})
            for (double deg : {0.0, 30.0, st.steepest}) {
                const double c = std::cos(deg * kDeg);
                cases.push_back({static_cast<float>(c), static_cast<float>(st.n1), static_cast<float>(st.n2),
                                 static_cast<float>(st.n3), 0.0f, static_cast<float>(2 * M_PI * d / 550)});
                expected.push_back(matrix_transmission_phase(static_cast<float>(c), st.n1, st.n2, st.n3, d, 550));
            }
    const std::vector<float> phase = film_probe("probe_film_transmission_phase", cases, false);
    double largest = 0;
    for (std::size_t i = 0; i < cases.size(); ++i) {
        EXPECT_NEAR(phase[i], expected[i], 2e-5) << "case " << i << ": n " << cases[i].n1 << ", " << cases[i].n2 << ", "
                                                 << cases[i].n3 << ", cos " << cases[i].cos_i << ", k0d " << cases[i].k0d;
        largest = std::max(largest, std::abs(expected[i]));
    }
    EXPECT_GT(largest, 0.05);  // the stacks do part s from p
}
