// Sampling of the scattering model (kernels/bsdf.cl): Lambert, glossy, retro-reflective, diffuse
// and mixed transmission. A chi-square test compares the directions the kernel samples with the
// model's density (integrated per cell on the host, in double, from the formula); the energy test
// checks mean(f |cos| / pdf) <= 1.01; for the purely diffuse and mixed transmitters the reflected,
// diffusely transmitted and straight-through shares must be rho, tau_d and tau_s within their
// binomial noise, and the kernel's own pdf (used by MIS) must equal the formula. Grazing incidence
// and Phong exponents 1 to 1e5 (and 1e6) included.
#include <gtest/gtest.h>

#include <cmath>

#include "shared/layout.h"
#include "probe_scene.h"
#include "test_support.h"

using namespace spectrace;

namespace {

enum class Axis { Mirror, Retro, Normal };  // what the chi-square grid is centred on

struct Case {
    const char* name;
    st_u32 kind;  // ST_MATERIAL_GLOSSY, _RETROREFLECTIVE, _THIN_SHEET, _LAMBERT
    double reflect, transmit, pass, lobe, n, incidence_deg;
    Axis axis;
    double theta_max;  // extent of the grid about its axis
};

// The model's density over non-delta directions wo (host, double), normal +z: the mixture of
// cosine lobes above and below and the Phong lobe (above the surface only).
double model_pdf(const Case& c, Vec3 wi, Vec3 wo) {
    const double sum = c.reflect + c.transmit + c.pass + c.lobe;
    if (wo.z < 0) return c.transmit / sum * -wo.z / M_PI;
    if (wo.z == 0) return 0;
    double pdf = c.reflect / sum * wo.z / M_PI;
    if (c.lobe > 0) {
        const Vec3 axis = c.kind == ST_MATERIAL_RETROREFLECTIVE ? wi * -1.0 : Vec3{wi.x, wi.y, -wi.z};
        const double ca = dot(wo, axis);
        if (ca > 0) pdf += c.lobe / sum * (c.n + 1) / (2 * M_PI) * std::pow(ca, c.n);
    }
    return pdf;
}

// Regularised upper incomplete gamma Q(k/2, x/2): the chi-square p-value, by Wilson-Hilferty
// (accurate to a few 1e-3 for the hundreds of degrees of freedom used here).
double chi2_p_value(double chi2, int dof) {
    const double k = dof, z = (std::cbrt(chi2 / k) - (1 - 2 / (9 * k))) / std::sqrt(2 / (9 * k));
    return 0.5 * std::erfc(z / std::sqrt(2.0));
}

struct Samples {
    std::vector<float> data;  // 8 floats per sample (see probe_scatter_sample)
    int count = 0;
    Vec3 dir(int i) const { return normalize(Vec3{data[8 * i], data[8 * i + 1], data[8 * i + 2]}); }
    double weight(int i) const { return data[8 * i + 3]; }
    bool delta(int i) const { return data[8 * i + 4] != 0; }
    double kernel_pdf(int i) const { return data[8 * i + 5]; }
};

Samples sample(const Case& c, Vec3 wi, int count) {
    support::ProbeScene probe(support::empty_scene(), support::centre_wavelengths(380, 780));
    cl::Kernel k = probe.kernel("probe_scatter_sample");
    k.setArg(0, cl_uint{c.kind});
    k.setArg(1, cl_float4{{float(c.reflect), float(c.transmit), float(c.pass), float(c.lobe)}});
    k.setArg(2, float(c.n));
    k.setArg(3, cl_float4{{float(wi.x), float(wi.y), float(wi.z), 0}});
    k.setArg(4, cl_float4{{0, 0, 1, 0}});
    k.setArg(5, cl_uint{7});
    const std::size_t floats = 8 * static_cast<std::size_t>(count);
    const cl::Buffer out = probe.output(floats);
    k.setArg(6, out);
    return {probe.run(k, static_cast<std::size_t>(count), out, floats), count};
}

void check_case(const Case& c, double alpha) {
    SCOPED_TRACE(testing::Message() << c.name << ": rho " << c.reflect << " tau_d " << c.transmit << " tau_s " << c.pass
                                    << " ks " << c.lobe << " n " << c.n << " at " << c.incidence_deg << " deg");
    const int samples = 1 << 20;
    const double inc = c.incidence_deg * M_PI / 180;
    const Vec3 wi{std::sin(inc), 0, -std::cos(inc)};  // arriving direction
    const Vec3 axis = c.axis == Axis::Mirror ? Vec3{wi.x, wi.y, -wi.z} : c.axis == Axis::Retro ? wi * -1.0 : Vec3{0, 0, 1};
    // The grid's frame: theta and phi about the axis.
    const Vec3 ta = normalize(std::abs(axis.y) < 0.9 ? cross(Vec3{0, 1, 0}, axis) : cross(Vec3{1, 0, 0}, axis));
    const Vec3 tb = cross(axis, ta);
    const Samples got = sample(c, wi, samples);

    const int nt = 32, np = 32;
    std::vector<double> observed(nt * np, 0.0), expected(nt * np, 0.0);
    double energy = 0, reflected = 0, diffused = 0, passed = 0;
    int pdf_mismatches = 0;
    for (int i = 0; i < samples; ++i) {
        const double w = got.weight(i);
        ASSERT_TRUE(std::isfinite(w));
        energy += w / samples;
        if (got.delta(i)) {
            passed += w / samples;
            continue;  // straight through: checked by its share below
        }
        if (w <= 0) continue;  // a lobe sample below the surface: lost, as the density says (it is 0 there)
        const Vec3 d = got.dir(i);
        (d.z > 0 ? reflected : diffused) += w / samples;
        // The kernel's pdf, which MIS uses, against the formula at the same direction: float32
        // cos(alpha) carries a few ulps, which pow(., n) multiplies by n.
        const double want = model_pdf(c, wi, d), tol = 1e-4 + c.n * 8 * 5.96e-8;
        if (want > 1e-3 && std::abs(got.kernel_pdf(i) / want - 1) > tol) ++pdf_mismatches;
        const double th = std::acos(std::clamp(dot(d, axis), -1.0, 1.0));
        if (th >= c.theta_max) continue;
        double ph = std::atan2(dot(d, tb), dot(d, ta));
        if (ph < 0) ph += 2 * M_PI;
        const int it = std::min(nt - 1, int(th / c.theta_max * nt)), ip = std::min(np - 1, int(ph / (2 * M_PI) * np));
        observed[it * np + ip] += 1;
    }
    EXPECT_EQ(pdf_mismatches, 0);
    // Midpoint rule on a sub-grid per cell; cells the horizon crosses (the density jumps there)
    // get a much finer one.
    auto cell_integral = [&](int it, int ip, int sub, bool* straddles) {
        double sum = 0;
        bool below = false, above = false;
        for (int a = 0; a < sub; ++a)
            for (int b = 0; b < sub; ++b) {
                const double th = (it + (a + 0.5) / sub) * c.theta_max / nt, ph = (ip + (b + 0.5) / sub) * 2 * M_PI / np;
                const Vec3 d = axis * std::cos(th) + (ta * std::cos(ph) + tb * std::sin(ph)) * std::sin(th);
                (d.z > 0 ? above : below) = true;
                sum += model_pdf(c, wi, d) * std::sin(th);
            }
        if (straddles) *straddles = above && below;
        return samples * sum * (c.theta_max / nt) * (2 * M_PI / np) / (sub * sub);
    };
    for (int it = 0; it < nt; ++it)
        for (int ip = 0; ip < np; ++ip) {
            bool straddles = false;
            double e = cell_integral(it, ip, 32, &straddles);
            if (straddles) e = cell_integral(it, ip, 256, nullptr);
            expected[it * np + ip] = e;
        }
    // Pool cells expecting fewer than 5 samples (pbrt's rule), then the statistic.
    double chi2 = 0, pool_o = 0, pool_e = 0;
    int dof = -1;
    for (std::size_t i = 0; i < observed.size(); ++i) {
        if (expected[i] < 5) {
            pool_o += observed[i];
            pool_e += expected[i];
            continue;
        }
        chi2 += (observed[i] - expected[i]) * (observed[i] - expected[i]) / expected[i];
        ++dof;
    }
    if (pool_e >= 5) {
        chi2 += (pool_o - pool_e) * (pool_o - pool_e) / pool_e;
        ++dof;
    }
    ASSERT_GT(dof, 20) << "too few populated cells";
    const double p = chi2_p_value(chi2, dof);
    EXPECT_GT(p, alpha) << "chi2 " << chi2 << " dof " << dof;
    EXPECT_LE(energy, 1.01);
    EXPECT_GE(energy, 0.0);
    if (c.lobe == 0) {
        // Reflected + transmitted + absorbed = incident: every sample carries rho + tau_d + tau_s
        // exactly, and each part gets its share of them, within the binomial noise of the choice.
        const double albedo = c.reflect + c.transmit + c.pass;
        EXPECT_NEAR(energy, albedo, 1e-5 * albedo);
        for (const auto& [share, want] : {std::pair{reflected, c.reflect}, {diffused, c.transmit}, {passed, c.pass}}) {
            const double q = want / albedo, sigma = albedo * std::sqrt(q * (1 - q) / samples);
            EXPECT_LT(std::abs(share - want), 4.5 * sigma + 1e-6) << "share " << share << " of " << want;
        }
    }
}

}  // namespace

TEST(ScatterSampling, ChiSquareEnergyAndSharesForEveryLobeAndAngle) {
    const Axis M = Axis::Mirror, R = Axis::Retro, N = Axis::Normal;
    const st_u32 G = ST_MATERIAL_GLOSSY, RR = ST_MATERIAL_RETROREFLECTIVE, T = ST_MATERIAL_THIN_SHEET;
    const Case cases[] = {
        {"lambert", ST_MATERIAL_LAMBERT, 1.0, 0, 0, 0, 1, 0, N, M_PI},
        {"glossy", G, 0.5, 0, 0, 0.5, 1, 30, M, M_PI},
        {"glossy", G, 0.3, 0, 0, 0.7, 10, 45, M, M_PI},
        {"glossy", G, 0.0, 0, 0, 1.0, 1e3, 20, M, 0.3},
        {"glossy", G, 0.0, 0, 0, 1.0, 1e5, 60, M, 0.03},
        {"glossy grazing", G, 0.2, 0, 0, 0.8, 10, 85, M, M_PI},
        {"glossy grazing", G, 0.0, 0, 0, 1.0, 1e3, 89, M, 0.3},
        {"retro", RR, 0.3, 0, 0, 0.7, 1, 50, R, M_PI},
        {"retro", RR, 0.2, 0, 0, 0.8, 10, 30, R, M_PI},
        {"retro", RR, 0.0, 0, 0, 1.0, 1e3, 60, R, 0.3},
        {"retro", RR, 0.0, 0, 0, 1.0, 1e5, 45, R, 0.03},
        {"retro grazing", RR, 0.1, 0, 0, 0.9, 100, 89, R, 0.6},
        {"diffuse transmission", T, 0.3, 0.6, 0, 0, 1, 40, N, M_PI},
        {"diffuse transmission grazing", T, 0.0, 0.9, 0, 0, 1, 89, N, M_PI},
        {"mixed transmission", T, 0.2, 0.3, 0.4, 0, 1, 20, N, M_PI},
        {"mixed transmission grazing", T, 0.05, 0.15, 0.8, 0, 1, 88, N, M_PI},
    };
    // Sidak correction for the number of tests, alpha = 0.01 overall.
    const double alpha = 1 - std::pow(1 - 0.01, 1.0 / std::size(cases));
    for (const Case& c : cases) check_case(c, alpha);
}

TEST(ScatterSampling, HugeExponentsStayFinite) {
    // Phong exponent 1e6 in float32: the sin formula keeps the lobe's spread instead of zero.
    check_case({"glossy", ST_MATERIAL_GLOSSY, 0.0, 0, 0, 1.0, 1e6, 40, Axis::Mirror, 0.01}, 1e-3);
    check_case({"retro", ST_MATERIAL_RETROREFLECTIVE, 0.0, 0, 0, 1.0, 1e6, 70, Axis::Retro, 0.01}, 1e-3);
}
