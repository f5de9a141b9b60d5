// Sampling of the glossy model, checked by a chi-square test of the sampled directions against
// the model's density (integrated per cell on the host, in double, from the formula), and by the
// energy test mean(f cos / pdf) <= 1.01; grazing incidence and Phong exponents 1 to 1e5 included.
#include <gtest/gtest.h>

#include <cmath>

#include "probe_scene.h"
#include "test_support.h"

using namespace spectrace;

namespace {

// The model's density over directions wo (host, double): the mixture of cosine and lobe.
double glossy_pdf(double kd, double ks, double n, Vec3 wi, Vec3 wo) {
    const Vec3 nn{0, 0, 1};
    if (wo.z <= 0) return 0;
    const double pd = kd + ks > 0 ? kd / (kd + ks) : 1;
    const Vec3 r = wi - nn * (2 * dot(wi, nn));
    const double c = std::max(0.0, dot(wo, r));
    const double lobe = c > 0 ? (n + 1) / (2 * M_PI) * std::pow(c, n) : 0;
    return pd * wo.z / M_PI + (1 - pd) * lobe;
}

// Regularised upper incomplete gamma Q(k/2, x/2): the chi-square p-value, by Wilson-Hilferty
// (accurate to a few 1e-3 for the hundreds of degrees of freedom used here).
double chi2_p_value(double chi2, int dof) {
    const double k = dof, z = (std::cbrt(chi2 / k) - (1 - 2 / (9 * k))) / std::sqrt(2 / (9 * k));
    return 0.5 * std::erfc(z / std::sqrt(2.0));
}

struct Case {
    double kd, ks, n, incidence_deg, theta_max;  // theta_max: extent of the grid about the mirror direction
};

void chi2_case(const Case& c, double alpha) {
    const int samples = 1 << 20;
    const double inc = c.incidence_deg * M_PI / 180;
    const Vec3 wi{std::sin(inc), 0, -std::cos(inc)};  // arriving direction
    const Vec3 r{std::sin(inc), 0, std::cos(inc)};    // its mirror direction
    // The grid's frame: theta about r, phi about r.
    const Vec3 ta = normalize(cross(Vec3{0, 1, 0}, r)), tb = cross(r, ta);
    const Scene empty = support::scene_from_json(R"({"camera": {"position": [0, 0, 1], "look_at": [0, 0, 0]},
                                                     "materials": {}, "shapes": []})");
    support::ProbeScene probe(empty, support::centre_wavelengths(380, 780));
    cl::Kernel k = probe.kernel("probe_glossy_sample");
    k.setArg(0, float(c.kd));
    k.setArg(1, float(c.ks));
    k.setArg(2, float(c.n));
    k.setArg(3, cl_float4{{float(wi.x), float(wi.y), float(wi.z), 0}});
    k.setArg(4, cl_float4{{0, 0, 1, 0}});
    k.setArg(5, cl_uint{7});
    const cl::Buffer out = probe.output(4 * static_cast<std::size_t>(samples));
    k.setArg(6, out);
    const auto got = probe.run(k, samples, out, 4 * static_cast<std::size_t>(samples));

    const int nt = 32, np = 32;
    std::vector<double> observed(nt * np, 0.0), expected(nt * np, 0.0);
    double energy = 0;
    for (int i = 0; i < samples; ++i) {
        const double w = got[4 * i + 3];
        ASSERT_TRUE(std::isfinite(w));
        energy += w / samples;
        if (w <= 0) continue;  // below the surface: lost, as the density says (it is 0 there)
        const Vec3 d = normalize(Vec3{got[4 * i], got[4 * i + 1], got[4 * i + 2]});
        const double th = std::acos(std::clamp(dot(d, r), -1.0, 1.0));
        if (th >= c.theta_max) continue;
        double ph = std::atan2(dot(d, tb), dot(d, ta));
        if (ph < 0) ph += 2 * M_PI;
        const int it = std::min(nt - 1, int(th / c.theta_max * nt)), ip = std::min(np - 1, int(ph / (2 * M_PI) * np));
        observed[it * np + ip] += 1;
    }
    // Midpoint rule on a sub-grid per cell; cells the horizon crosses (the density jumps to 0
    // there) get a much finer one.
    auto cell_integral = [&](int it, int ip, int sub, bool* straddles) {
        double sum = 0;
        bool zero = false, nonzero = false;
        for (int a = 0; a < sub; ++a)
            for (int b = 0; b < sub; ++b) {
                const double th = (it + (a + 0.5) / sub) * c.theta_max / nt, ph = (ip + (b + 0.5) / sub) * 2 * M_PI / np;
                const Vec3 d = r * std::cos(th) + (ta * std::cos(ph) + tb * std::sin(ph)) * std::sin(th);
                const double v = glossy_pdf(c.kd, c.ks, c.n, wi, d);
                (v > 0 ? nonzero : zero) = true;
                sum += v * std::sin(th);
            }
        if (straddles) *straddles = zero && nonzero;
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
    if (getenv("SPECTRACE_CHI2_DEBUG"))
        for (int it = 0; it < nt; ++it) {
            double o = 0, e = 0;
            for (int ip = 0; ip < np; ++ip) { o += observed[it * np + ip]; e += expected[it * np + ip]; }
            printf("theta row %2d: observed %9.0f expected %9.1f\n", it, o, e);
            for (int ip = 0; ip < np; ++ip) {
                const double oo = observed[it * np + ip], ee = expected[it * np + ip];
                if (ee >= 5 && (oo - ee) * (oo - ee) / ee > 15) printf("   cell %d %d: %.0f vs %.1f\n", it, ip, oo, ee);
            }
        }
    EXPECT_GT(p, alpha) << "kd " << c.kd << " ks " << c.ks << " n " << c.n << " at " << c.incidence_deg
                        << " deg: chi2 " << chi2 << " dof " << dof;
    EXPECT_LE(energy, 1.01) << "n " << c.n;
    EXPECT_GE(energy, 0.0);
}

}  // namespace

TEST(GlossySampling, ChiSquareAndEnergyForExponentsAndAngles) {
    const Case cases[] = {
        {0.5, 0.5, 1, 30, M_PI},         {0.3, 0.7, 10, 45, M_PI},      {0.0, 1.0, 1e3, 20, 0.3},
        {0.0, 1.0, 1e5, 60, 0.03},       {0.2, 0.8, 10, 85, M_PI},      {0.0, 1.0, 1e3, 89, 0.3},
        {1.0, 0.0, 1, 0, M_PI},
    };
    // Sidak correction for the number of tests, alpha = 0.01 overall.
    const double alpha = 1 - std::pow(1 - 0.01, 1.0 / std::size(cases));
    for (const Case& c : cases) chi2_case(c, alpha);
}

TEST(GlossySampling, HugeExponentsStayFinite) {
    // Phong exponent 1e6 in float32: the sin formula keeps the lobe's spread instead of zero.
    chi2_case({0.0, 1.0, 1e6, 40, 0.01}, 1e-3);
}
