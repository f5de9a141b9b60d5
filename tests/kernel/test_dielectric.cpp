// Dielectrics, evaluated in the kernel: Fresnel against the reference values, energy
// conservation, the critical angle, and rays traced through prisms against the analytic
// deviation per wavelength.
#include <gtest/gtest.h>

#include <cmath>

#include <fmt/format.h>

#include "probe_scene.h"
#include "render/renderer.h"
#include "spectral/ior.h"
#include "test_support.h"

using namespace spectrace;

namespace {

constexpr double kDeg = M_PI / 180.0;

// R and cos^2(theta_t) from the kernel for (cos_i, eta) pairs.
std::vector<float> kernel_fresnel(const std::vector<float>& cos_i, const std::vector<float>& eta) {
    support::ProbeScene probe(support::empty_scene(), support::centre_wavelengths(380, 780));
    cl::Kernel k = probe.kernel("probe_fresnel");
    k.setArg(0, probe.input(cos_i));
    k.setArg(1, probe.input(eta));
    const cl::Buffer out = probe.output(2 * cos_i.size());
    k.setArg(2, out);
    return probe.run(k, cos_i.size(), out, 2 * cos_i.size());
}

}  // namespace

TEST(Fresnel, ReferenceValuesInTheKernel) {
    // (angle of incidence, eta = eta_i / eta_t, expected R) from tests/reference-values.md.
    struct Case { double deg, eta, r; };
    const Case cases[] = {{0, 1 / 1.5, 0.04}, {45, 1 / 1.5, 0.0502399}, {10, 1.5, 0.0400830}, {45, 1.5, 1.0}};
    std::vector<float> c, e;
    for (const Case& k : cases) {
        c.push_back(static_cast<float>(std::cos(k.deg * kDeg)));
        e.push_back(static_cast<float>(k.eta));
    }
    const auto out = kernel_fresnel(c, e);
    for (std::size_t i = 0; i < std::size(cases); ++i) EXPECT_NEAR(out[2 * i], cases[i].r, 2e-6) << cases[i].deg;
    // Snell at 45 degrees external: theta_t = 28.1255057020557 degrees.
    EXPECT_NEAR(std::acos(std::sqrt(out[3])) / kDeg, 28.1255057020557, 1e-4);
    // Internal 10 degrees: theta_t = 15.098086605159006 degrees.
    EXPECT_NEAR(std::acos(std::sqrt(out[5])) / kDeg, 15.098086605159006, 1e-4);
}

TEST(Fresnel, IndexOneIsNoInterface) {
    std::vector<float> c, e;
    for (double deg = 0; deg < 90; deg += 7.5) {
        c.push_back(static_cast<float>(std::cos(deg * kDeg)));
        e.push_back(1.0f);
    }
    const auto out = kernel_fresnel(c, e);
    for (std::size_t i = 0; i < c.size(); ++i) {
        EXPECT_EQ(out[2 * i], 0.0f) << i;                          // nothing reflects
        EXPECT_NEAR(out[2 * i + 1], c[i] * c[i], 1e-6) << i;       // theta_t = theta_i: straight on
    }
}

TEST(Fresnel, BrewsterAngleAndEnergyConservationAtAllAngles) {
    // At Brewster (56.3099 degrees for n = 1.5) the p amplitude vanishes: R = |r_s|^2 / 2.
    const auto b = kernel_fresnel({static_cast<float>(std::cos(std::atan(1.5)))}, {1 / 1.5f});
    EXPECT_NEAR(b[0], 0.5 * 0.3846150939598947 * 0.3846150939598947, 2e-6);
    // R + T = 1 with T from the transmitted amplitudes (T = 1 - R is how the kernel weighs the
    // refracted branch; check it against the independent amplitude formula on the host).
    std::vector<float> c, e;
    for (int i = 0; i <= 90; ++i)
        for (float eta : {1 / 1.5f, 1.5f, 1 / 2.42f, 2.42f, 1.0001f}) {
            c.push_back(static_cast<float>(std::cos(std::min(i, 89) * kDeg + (i == 90 ? 0.999 * kDeg : 0.0))));
            e.push_back(eta);
        }
    const auto out = kernel_fresnel(c, e);
    for (std::size_t i = 0; i < c.size(); ++i) {
        const double R = out[2 * i], ci = c[i], n = e[i], c2 = 1 - n * n * (1 - ci * ci);
        ASSERT_TRUE(std::isfinite(R));
        ASSERT_GE(R, 0.0);
        ASSERT_LE(R, 1.0);
        if (c2 <= 0) {
            EXPECT_EQ(R, 1.0) << i;
            continue;
        }
        const double ct = std::sqrt(c2);
        const double ts = 2 * n * ci / (n * ci + ct), tp = 2 * n * ci / (ci + n * ct);
        const double T = 0.5 * (ts * ts + tp * tp) * ct / (n * ci);  // transmitted power fraction
        EXPECT_NEAR(R + T, 1.0, 2e-5) << "cos_i " << ci << " eta " << n << " R " << R << " T " << T;
    }
}

TEST(Fresnel, CriticalAngle) {
    // From glass n = 1.5 into air total internal reflection starts at 41.8103 degrees
    // (tests/reference-values.md). Where the kernel's reflectance first reaches 1, scanned in steps
    // of 1e-4 degrees, must be there; below it some light leaves, above it none.
    std::vector<float> c, e;
    for (int i = 0; i <= 400; ++i) {
        c.push_back(static_cast<float>(std::cos((41.79 + 1e-4 * i) * kDeg)));
        e.push_back(1.5f);
    }
    const auto out = kernel_fresnel(c, e);
    int first_total = -1;
    for (int i = 0; i <= 400; ++i) {
        const bool total = out[2 * i] == 1.0f;
        EXPECT_EQ(total, out[2 * i + 1] <= 0.0f) << i;  // R = 1 exactly where cos^2 theta_t <= 0
        if (total && first_total < 0) first_total = i;
        if (first_total >= 0) EXPECT_TRUE(total) << "light leaves again at " << 41.79 + 1e-4 * i;
        else EXPECT_LT(out[2 * i], 1.0f);
    }
    ASSERT_GE(first_total, 0);
    EXPECT_NEAR(41.79 + 1e-4 * first_total, 41.8103, 2e-4);
}

TEST(Catalogue, IndicesAtFraunhoferLinesOnTheHost) {
    struct Row { const char* name; double f, d, c; };
    const Row rows[] = {{"N-BK7", 1.522376, 1.516800, 1.514322},   {"N-SF11", 1.806513, 1.784720, 1.775955},
                        {"F2", 1.632081, 1.620040, 1.615032},      {"fused silica", 1.463126, 1.458464, 1.456367},
                        {"diamond", 2.435538, 2.417486, 2.409906}, {"water", 1.337111, 1.333029, 1.331140}};
    for (const Row& r : rows) {
        const auto g = catalogue_glass(r.name);
        ASSERT_TRUE(g) << r.name;
        EXPECT_NEAR(g->at(486.1327), r.f, 1e-6) << r.name;
        EXPECT_NEAR(g->at(587.5618), r.d, 1e-6) << r.name;
        EXPECT_NEAR(g->at(656.2725), r.c, 1e-6) << r.name;
    }
    // Published n_d and Abbe numbers.
    auto abbe = [](const IorModel& m) { return (m.at(587.5618) - 1) / (m.at(486.1327) - m.at(656.2725)); };
    EXPECT_NEAR(abbe(*catalogue_glass("N-BK7")), 64.17, 0.02);
    EXPECT_NEAR(abbe(*catalogue_glass("N-SF11")), 25.68, 0.02);
    EXPECT_NEAR(abbe(*catalogue_glass("F2")), 36.37, 0.02);
    EXPECT_NEAR(catalogue_glass("N-BK7")->at(632.8), 1.51509, 1e-5);
    // The crystals: calcium fluoride n_d 1.43385 (Malitson 1963), sapphire n_o(d) 1.76817.
    EXPECT_NEAR(catalogue_glass("calcium fluoride")->at(587.5618), 1.43385, 2e-5);
    EXPECT_NEAR(catalogue_glass("sapphire")->at(587.5618), 1.76817, 2e-5);
}

TEST(Catalogue, WaterIsRelativeToAirLikeEveryOtherEntry) {
    // Daimon and Masumura's coefficients give the absolute index (1.333349 at 589.29 nm, 20 C); a
    // prism in air sees the index relative to air, measured by Tilton and Taylor (1938) as 1.33299
    // for the sodium D lines at 20 C (tests/reference-values.md): the formula's value is 3.6e-4 off
    // it, the value over n_air 1.5e-5.
    const auto water = catalogue_glass("water");
    ASSERT_TRUE(water);
    EXPECT_NEAR(water->at(589.29), 1.33299, 3e-5);
    // Times n_air it is the formula's absolute value at the vacuum wavelength, 589.453 nm (computed).
    EXPECT_NEAR(water->at(589.29) * air_index(589.29), 1.333344, 2e-6);
}

TEST(Catalogue, IndicesAtFraunhoferLinesInTheFloat32Kernel) {
    // The kernel reads the host's table at its lane wavelengths: place lanes on F, d, C.
    std::vector<float> wl(16, 550.f);
    wl[0] = 486.1327f;
    wl[1] = 587.5618f;
    wl[2] = 656.2725f;
    for (const char* name : {"N-BK7", "N-SF11", "F2", "fused silica", "diamond", "water"}) {
        const Scene s = support::scene_from_json(fmt::format(R"({{"camera": {{"position": [0, 0, 1], "look_at": [0, 0, 0]}},
            "materials": {{"g": {{"type": "dielectric", "ior": {{"catalogue": "{}"}}}}}},
            "shapes": [{{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "g"}}]}})", name));
        support::ProbeScene probe(s, wl);
        cl::Kernel k = probe.kernel("probe_spectrum_row");
        const int arg = probe.bind_scene(k);
        k.setArg(arg, static_cast<cl_uint>(probe.packed().materials[0].spectrum_a));
        const cl::Buffer out = probe.output(16);
        k.setArg(arg + 1, out);
        const auto got = probe.run(k, 1, out, 16);
        const auto g = catalogue_glass(name);
        for (int l = 0; l < 3; ++l) EXPECT_NEAR(got[l], g->at(wl[l]), 2e-6) << name << " lane " << l;
    }
}

namespace {

// Traces rays through a prism with the kernel (transmitted branch only) at the given lane
// wavelengths; returns the deviation in degrees per lane, or NaN under total internal reflection.
// The prism's apex edge is along z, apex up (+y), in air; the beam comes from -x, in the x-y
// plane, at incidence alpha on the left face.
std::vector<double> kernel_deviation(const std::string& glass, double apex_deg, double alpha_deg,
                                     const std::vector<float>& wavelengths) {
    const Scene s = support::scene_from_json(fmt::format(R"({{"camera": {{"position": [0, 0, 10], "look_at": [0, 0, 0]}},
        "spectral": {{"range": [360, 830]}},
        "materials": {{"g": {{"type": "dielectric", "ior": {{"catalogue": "{}"}}}}}},
        "shapes": [{{"type": "prism", "apex": {}, "side": 2, "length": 2, "material": "g"}}]}})", glass, apex_deg));
    support::ProbeScene probe(s, wavelengths);
    // The left face's outward normal is (-cos(A/2), sin(A/2), 0); aim a ray at the face's middle
    // at angle alpha from the normal, on the base side of it (the usual prism geometry).
    const double half = apex_deg * kDeg / 2;
    const Vec3 normal{-std::cos(half), std::sin(half), 0};
    const Vec3 mid{-std::sin(half), std::cos(half), 0};  // the face's midpoint (side 2, so 1 along)
    const double a = alpha_deg * kDeg;
    // Incoming direction: -normal rotated by alpha towards the apex side... the beam rises to the face.
    const Vec3 tangent{std::sin(half), std::cos(half), 0};  // along the face, towards the apex
    const Vec3 dir = normalize(-normal * std::cos(a) + tangent * std::sin(a));
    const Vec3 origin = mid - dir * 3.0;
    std::vector<float> o{float(origin.x), float(origin.y), float(origin.z), 0}, d{float(dir.x), float(dir.y), float(dir.z), 0};
    std::vector<double> out;
    for (cl_uint lane = 0; lane < 16; ++lane) {
        cl::Kernel k = probe.kernel("probe_transmitted");
        int arg = probe.bind_scene(k);
        k.setArg(arg++, probe.input(o));
        k.setArg(arg++, probe.input(d));
        k.setArg(arg++, lane);
        const cl::Buffer buf = probe.output(4);
        k.setArg(arg++, buf);
        const auto r = probe.run(k, 1, buf, 4);
        if (r[3] != 0) {
            out.push_back(NAN);
            continue;
        }
        const Vec3 e{r[0], r[1], r[2]};
        out.push_back(std::acos(std::clamp(dot(e, dir), -1.0, 1.0)) / kDeg);
    }
    return out;
}

double analytic_deviation(double n, double apex_deg, double alpha_deg) {
    const double A = apex_deg * kDeg, a = alpha_deg * kDeg;
    return (a + std::asin(std::sin(A) * std::sqrt(n * n - std::sin(a) * std::sin(a)) - std::cos(A) * std::sin(a)) - A) / kDeg;
}

}  // namespace

TEST(Prism, BK7DeviationPerWavelengthMatchesTheAnalyticFormula) {
    // The reference table: 60 degree N-BK7 at the d-line minimum-deviation incidence 49.3233.
    const std::vector<float> wl = {380, 400, 450, 500, 587.5618f, 650, 700, 780, 420, 480, 520, 550, 600, 620, 680, 750};
    const double table[] = {40.1568, 39.8957, 39.4007, 39.0538, 38.6467, 38.4467, 38.3192, 38.1551};
    const auto dev = kernel_deviation("N-BK7", 60, 49.3233, wl);
    const auto g = catalogue_glass("N-BK7");
    for (std::size_t l = 0; l < 16; ++l) {
        ASSERT_TRUE(std::isfinite(dev[l])) << wl[l];
        EXPECT_NEAR(dev[l], analytic_deviation(g->at(wl[l]), 60, 49.3233), 1e-3) << wl[l] << " nm";
        if (l < 8) EXPECT_NEAR(dev[l], table[l], 1e-3) << wl[l] << " nm";
    }
}

TEST(Prism, SF11DeviationDownTo380nmNearTotalReflection) {
    const auto g = catalogue_glass("N-SF11");
    const double alpha = std::asin(g->at(587.5618) * std::sin(30 * kDeg)) / kDeg;  // d-line minimum deviation
    std::vector<float> wl;
    for (int i = 0; i < 16; ++i) wl.push_back(380.f + 25.f * i);
    const auto dev = kernel_deviation("N-SF11", 60, alpha, wl);
    for (std::size_t l = 0; l < 16; ++l) {
        ASSERT_TRUE(std::isfinite(dev[l])) << wl[l];
        EXPECT_NEAR(dev[l], analytic_deviation(g->at(wl[l]), 60, alpha), 1e-3) << wl[l] << " nm";
    }
    // Minimum deviation at d itself: 66.3426 degrees (the reference).
    const auto at_d = kernel_deviation("N-SF11", 60, alpha, std::vector<float>(16, 587.5618f));
    EXPECT_NEAR(at_d[0], 66.3426, 1e-3);
}

TEST(Prism, DiamondAt60DegreesTransmitsNothing) {
    // A beam passes only if A < 2 theta_c; for diamond 2 theta_c = 48.88 degrees.
    std::vector<float> wl;
    for (int i = 0; i < 16; ++i) wl.push_back(380.f + 25.f * i);
    for (double alpha : {10.0, 30.0, 50.0, 70.0, 85.0}) {
        const auto dev = kernel_deviation("diamond", 60, alpha, wl);
        for (std::size_t l = 0; l < 16; ++l) EXPECT_TRUE(std::isnan(dev[l])) << alpha << " deg, " << wl[l] << " nm";
    }
}

namespace {

// The radiance seen straight through a glass slab (n = 1.5, thickness 1) in front of an emissive
// wall of radiance 1, at the image centre, with a narrow field of view (normal incidence).
double slab_transmission(const std::string& medium_extra) {
    const Scene s = support::scene_from_json(fmt::format(R"({{
      "camera": {{"position": [0, 0, 5], "look_at": [0, 0, 0], "fov": 0.5}},
      "film": {{"width": 5, "height": 5}},
      "spectral": {{"range": [500, 600], "bins": 16, "sampling": "centres"}},
      "render": {{"spp": 2, "max_depth": 64, "min_branch_weight": 0}},
      "metres_per_unit": 0.01,
      "materials": {{"glass": {{"type": "dielectric", "ior": 1.5{}}}, "wall": {{"type": "emissive", "radiance": 1}}}},
      "shapes": [{{"type": "box", "size": [4, 4, 1], "material": "glass"}},
                 {{"type": "rectangle", "corner": [-5, -5, -3], "edge_u": [10, 0, 0], "edge_v": [0, 10, 0], "material": "wall"}}]}})",
                                                         medium_extra));
    const RenderResult r = render(support::device(), s);
    EXPECT_EQ(r.stats.dropped_branches, 0u);
    const std::size_t centre = (2 * 5 + 2) * 16;
    double sum = 0;
    for (int b = 0; b < 16; ++b) sum += r.spectral[centre + static_cast<std::size_t>(b)];
    return sum / 16;
}

}  // namespace

TEST(Slab, AllInternalReflectionsGiveTheReferenceTransmittance) {
    // tests/reference-values.md: with all internal reflections R = 2 R0 / (1 + R0) = 0.0769,
    // so T = 1 - R, for R0 = 0.04. (The camera's ray crosses at 0.25 degrees at most: R0 differs
    // from its normal-incidence value by < 1e-6.)
    const double r0 = 0.04;
    EXPECT_NEAR(slab_transmission(""), 1 - 2 * r0 / (1 + r0), 2e-5);
}

TEST(Slab, BeerLambertAttenuationInside) {
    // Attenuation 50 per metre over 1 unit = 1 cm: e^-0.5 per crossing. Summing the internal
    // reflections: T = (1 - R0)^2 a / (1 - R0^2 a^2), a = e^{-sigma d}.
    const double r0 = 0.04, a = std::exp(-0.5);
    const double expect = (1 - r0) * (1 - r0) * a / (1 - r0 * r0 * a * a);
    EXPECT_NEAR(slab_transmission(R"(, "attenuation": 50)"), expect, 2e-5);
    // The same as a transmittance: 60.65 % left after 1 cm.
    EXPECT_NEAR(slab_transmission(R"(, "transmittance": {"spectrum": 0.6065306597126334, "distance": 0.01})"), expect, 2e-5);
}

TEST(Prism, InWaterTheRelativeIndexDecides) {
    // An N-BK7 prism whose outside medium is water: the deviation follows n_glass / n_water.
    const Scene s = support::scene_from_json(R"({"camera": {"position": [0, 0, 10], "look_at": [0, 0, 0]},
        "media": {"water": {"ior": {"catalogue": "water"}}},
        "medium": "water",
        "materials": {"g": {"type": "dielectric", "ior": {"catalogue": "N-BK7"}}},
        "shapes": [{"type": "prism", "apex": 60, "side": 2, "length": 2, "material": "g"}]})");
    EXPECT_EQ(s.materials[0].as<DielectricMaterial>()->outside, s.scene_medium);
    const auto glass = catalogue_glass("N-BK7"), water = catalogue_glass("water");
    const double n = glass->at(550) / water->at(550);
    // Through the probe: a ray in the prism's plane at 40 degrees incidence.
    support::ProbeScene probe(s, std::vector<float>(16, 550.f));
    const double half = 30 * kDeg, a = 40 * kDeg;
    const Vec3 normal{-std::cos(half), std::sin(half), 0}, mid{-std::sin(half), std::cos(half), 0};
    const Vec3 tangent{std::sin(half), std::cos(half), 0};
    const Vec3 dir = normalize(-normal * std::cos(a) + tangent * std::sin(a)), origin = mid - dir * 3.0;
    cl::Kernel k = probe.kernel("probe_transmitted");
    int arg = probe.bind_scene(k);
    k.setArg(arg++, probe.input(std::vector<float>{float(origin.x), float(origin.y), float(origin.z), 0}));
    k.setArg(arg++, probe.input(std::vector<float>{float(dir.x), float(dir.y), float(dir.z), 0}));
    k.setArg(arg++, cl_uint{0});
    const cl::Buffer out = probe.output(4);
    k.setArg(arg++, out);
    const auto r = probe.run(k, 1, out, 4);
    ASSERT_EQ(r[3], 0.f);
    const double dev = std::acos(std::clamp(dot(Vec3{r[0], r[1], r[2]}, dir), -1.0, 1.0)) / kDeg;
    const double A = 60 * kDeg;
    const double expect = (a + std::asin(std::sin(A) * std::sqrt(n * n - std::sin(a) * std::sin(a)) - std::cos(A) * std::sin(a)) - A) / kDeg;
    EXPECT_NEAR(dev, expect, 1e-3);
    EXPECT_LT(dev, 15.0);  // far less than the ~38 degrees in air
}

// ---- Stiff cases (docs/numerics.md) ----

TEST(Fresnel, GrazingIncidenceAndOneUlpAroundTheCriticalAngle) {
    // Grazing (cos theta = 1e-7): everything reflects, R -> 1 - O(cos), finite, at every index.
    std::vector<float> c, e;
    for (float eta : {1 / 1.5f, 1.5f, 1 / 2.42f, 1 / 4.0f, 1 / 1.0001f, 1.0001f}) {
        c.push_back(1e-7f);
        e.push_back(eta);
    }
    auto out = kernel_fresnel(c, e);
    for (std::size_t i = 0; i < c.size(); ++i) {
        ASSERT_TRUE(std::isfinite(out[2 * i])) << e[i];
        EXPECT_LE(out[2 * i], 1.0f);
        EXPECT_GT(out[2 * i], 0.9999f) << "eta " << e[i];
    }
    // The float cosine of the critical angle from glass (1.5) into air, and one ulp either side:
    // below it (a larger angle) total reflection, R = 1 and cos^2 theta_t <= 0; above it some light
    // leaves, with cos^2 theta_t >= 0 and R < 1; at it, R in [0, 1]. Never a NaN.
    const float cc = std::sqrt(1.0f - 1.0f / (1.5f * 1.5f));
    c = {std::nextafter(cc, 0.0f), cc, std::nextafter(cc, 1.0f)};
    e = {1.5f, 1.5f, 1.5f};
    out = kernel_fresnel(c, e);
    EXPECT_EQ(out[0], 1.0f);
    EXPECT_LE(out[1], 0.0f);
    EXPECT_TRUE(out[2] >= 0.0f && out[2] <= 1.0f) << out[2];
    EXPECT_TRUE(std::isfinite(out[3]));
    EXPECT_LT(out[4], 1.0f);
    EXPECT_GE(out[5], 0.0f);
    // cos^2 theta_t = 1 - eta^2 (1 - cos^2) there is a difference of nearly equal numbers: the
    // kernel's must match the double formula to float resolution.
    for (int k = 0; k < 3; ++k) {
        const double ci = c[static_cast<std::size_t>(k)];
        EXPECT_NEAR(out[2 * k + 1], 1 - 2.25 * (1 - ci * ci), 3e-7) << k;
    }
}

TEST(Prism, SF11At400nmWithinAHundredthOfADegreeOfTotalReflection) {
    // 60 degree N-SF11 at 400 nm: aim so that the ray meets the exit face 0.01 degrees inside the
    // critical angle (it leaves, grazing) and 0.01 degrees beyond it (totally reflected).
    const auto g = catalogue_glass("N-SF11");
    const double n = g->at(400), tc = std::asin(1 / n) / kDeg;
    for (double margin : {0.01, -0.01}) {
        const double t1 = 60 - (tc - margin);  // internal angle at the entry face
        const double alpha = std::asin(n * std::sin(t1 * kDeg)) / kDeg;
        const auto dev = kernel_deviation("N-SF11", 60, alpha, std::vector<float>(16, 400.0f));
        if (margin > 0) {
            ASSERT_TRUE(std::isfinite(dev[0])) << "alpha " << alpha;
            // Near grazing exit a float error of 1e-7 in n sin(theta) moves the exit by ~5e-4 degrees.
            EXPECT_NEAR(dev[0], analytic_deviation(n, 60, alpha), 5e-3) << "alpha " << alpha;
        } else {
            EXPECT_TRUE(std::isnan(dev[0])) << "alpha " << alpha << ": expected total reflection";
        }
    }
}
