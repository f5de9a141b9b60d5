// The built-in maths the sampling code uses in place of PoCL's slower forms (kernels/common.cl):
// sin_turn/cos_turn (sinpi/cospi of 2u, for sincos of 2 pi u) and pow_positive (exp2(e log2 x),
// for pow), in the float32 kernel, as one value and across the lanes, against double on the host
// within the bounds their comments state.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "probe_scene.h"
#include "test_support.h"

using namespace spectrace;

namespace {

struct Case {
    float u, x, e;
};

// Six values per case: (sin, cos, x^e) as one value, then across the lanes.
std::vector<float> kernel_maths(const std::vector<Case>& cases) {
    support::ProbeScene probe(support::empty_scene(), support::centre_wavelengths(380, 780));
    std::vector<float> in;
    for (const Case& c : cases) in.insert(in.end(), {c.u, c.x, c.e});
    cl::Kernel k = probe.kernel("probe_maths");
    k.setArg(0, probe.input(in));
    const cl::Buffer out = probe.output(6 * cases.size());
    k.setArg(1, out);
    return probe.run(k, cases.size(), out, 6 * cases.size());
}

}  // namespace

TEST(KernelMaths, SinAndCosOfATurnAreWithinFourUlpAndExactAtQuarterTurns) {
    std::vector<Case> cases;
    for (int i = 0; i < 4096; ++i) cases.push_back({static_cast<float>(i) / 4096.0f + 1.0f / 8192.0f, 1, 1});
    const float quarters[] = {0.0f, 0.25f, 0.5f, 0.75f};
    for (float q : quarters) cases.push_back({q, 1, 1});
    cases.push_back({std::nextafter(1.0f, 0.0f), 1, 1});
    const auto out = kernel_maths(cases);
    // OpenCL allows sinpi and cospi 4 ulp; results are at most 1, so 4 ulp of 1 bounds the error.
    const double tol = 4 * std::ldexp(1.0, -23);
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const double a = 2 * M_PI * static_cast<double>(cases[i].u);
        for (int w = 0; w < 2; ++w) {
            EXPECT_NEAR(out[6 * i + 3 * w], std::sin(a), tol) << cases[i].u << " width " << w;
            EXPECT_NEAR(out[6 * i + 3 * w + 1], std::cos(a), tol) << cases[i].u << " width " << w;
        }
    }
    // Whole quarter turns exactly, as sin(2 pi u) in float (2 pi rounded) does not give them.
    const std::size_t q0 = 4096;
    const float expected[4][2] = {{0, 1}, {1, 0}, {0, -1}, {-1, 0}};
    for (int q = 0; q < 4; ++q)
        for (int w = 0; w < 2; ++w) {
            EXPECT_EQ(out[6 * (q0 + q) + 3 * w], expected[q][0]) << q;
            EXPECT_EQ(out[6 * (q0 + q) + 3 * w + 1], expected[q][1]) << q;
        }
}

TEST(KernelMaths, PowerOfAPositiveBaseIsWithinItsBoundUpToHugeExponents) {
    // Bases over (0, 1] (cosines), the near-one ones a few float steps below 1 as a huge Phong
    // exponent sees them, and exponents from 0 to 1e7.
    std::vector<float> bases;
    for (int i = 1; i <= 64; ++i) bases.push_back(static_cast<float>(i) / 64.0f);
    for (int k = 1; k <= 4096; k *= 4) bases.push_back(1.0f - static_cast<float>(k) * std::ldexp(1.0f, -24));
    bases.push_back(1e-3f);
    bases.push_back(1.0f);
    const float exponents[] = {0.0f, 0.5f, 1.0f, 2.0f, 20.0f, 37.0f, 1e3f, 1e5f, 1e6f, 1e7f};
    std::vector<Case> cases;
    for (float x : bases)
        for (float e : exponents) cases.push_back({0.25f, x, e});
    const auto out = kernel_maths(cases);
    int compared = 0;
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const double x = cases[i].x, e = cases[i].e;
        const double exact = std::pow(x, e), y = std::abs(e * std::log2(x));
        for (int w = 0; w < 2; ++w) {
            const double got = out[6 * i + 3 * w + 2];
            if (e == 0 || x == 1) {
                EXPECT_EQ(got, 1.0) << x << "^" << e;  // exactly
                continue;
            }
            if (exact < 1e-30) {  // below float's normal range: only that it stays tiny and finite
                EXPECT_LT(got, 1e-29) << x << "^" << e;
                continue;
            }
            // The bound of kernels/common.cl: |e log2 x| 3e-7 through log2 and the product, and
            // exp2's own 3 ulp (3.6e-7).
            EXPECT_NEAR(got / exact, 1.0, 3e-7 * y + 3.6e-7) << x << "^" << e << " width " << w;
            ++compared;
        }
    }
    EXPECT_GT(compared, 400);
}
