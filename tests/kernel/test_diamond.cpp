// Diamond fire: in scenes/diamond.json the stone's dispersion splits the light, so a facet pixel
// that sees a light through the stone sees it in some wavelengths and not in others. With the
// same stone at a constant index (diamond's at 589 nm) every lane follows one path, so each
// pixel's spectrum is the lights' D65 times one throughput: the spread across bins vanishes. (At
// a finite sample count part of the dispersive spread is each lane's own noise: the lanes are
// independent only because dispersion split them.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "spectral/ior.h"
#include "test_support.h"

using namespace spectrace;

namespace {

// Of the bright pixels (Y above a tenth of the brightest), the fraction whose spectrum, divided
// by a flat-lit reference's (the lights' own shape), spreads across the bins by more than half
// its mean: coloured light, which only dispersion makes here.
double coloured_fraction(const RenderResult& r, const RenderResult& white) {
    const std::size_t nb = static_cast<std::size_t>(r.bins.count()), pixels = r.xyz.size() / 3;
    // The lights' spectral shape: the velvet is nearly black, so take the brightest pixel of the
    // non-dispersive render, where the stone passes D65 unchanged up to one factor.
    std::size_t brightest = 0;
    for (std::size_t p = 0; p < pixels; ++p)
        if (white.xyz[p * 3 + 1] > white.xyz[brightest * 3 + 1]) brightest = p;
    const float* shape = &white.spectral[brightest * nb];
    double peak = 0;
    for (std::size_t p = 0; p < pixels; ++p) peak = std::max(peak, double(r.xyz[p * 3 + 1]));
    int bright = 0, coloured = 0;
    for (std::size_t p = 0; p < pixels; ++p) {
        if (r.xyz[p * 3 + 1] < 0.1 * peak) continue;
        double lo = 1e30, hi = 0, mean = 0;
        for (std::size_t b = 0; b < nb; ++b) {
            const double v = r.spectral[p * nb + b] / std::max(shape[b], 1e-12f);
            lo = std::min(lo, v);
            hi = std::max(hi, v);
            mean += v / static_cast<double>(nb);
        }
        ++bright;
        if (mean > 0 && (hi - lo) > 0.5 * mean) ++coloured;
    }
    return bright ? double(coloured) / bright : 0;
}

}  // namespace

TEST(Diamond, FacetsShowFireOnlyWithDispersion) {
    Scene fire = support::shipped_scene("diamond", 120, 90, 64);
    fire.spectral.min_nm = 400;  // where D65 and the CMFs are both well above zero
    fire.spectral.max_nm = 700;
    Scene flat = fire;
    for (auto& m : flat.materials)
        if (auto* d = std::get_if<DielectricMaterial>(&m.model)) {
            IorModel& n = flat.media[static_cast<std::size_t>(d->inside)].ior;
            n = IorModel{};  // Kind::Constant
            n.value = catalogue_glass("diamond")->at(589.3);
        }
    const RenderResult a = render(support::device(), fire), b = render(support::device(), flat);
    EXPECT_EQ(a.stats.nonfinite, 0u);
    EXPECT_GT(a.stats.lane_splits, 0u);
    EXPECT_EQ(b.stats.lane_splits, 0u);
    const double with = coloured_fraction(a, b), without = coloured_fraction(b, b);
    if (std::getenv("SPECTRACE_DIAMOND_DEBUG")) std::printf("coloured fraction: %.3f with dispersion, %.3f without\n", with, without);
    EXPECT_GT(with, 0.2) << "without dispersion: " << without;
    EXPECT_LT(without, 0.02) << "with dispersion: " << with;
}
