// What each pass tabulates on the host: every spectrum at many wavelengths in one call, and the
// 256 wavelength sets split between two threads, each bit for bit what one value at a time and
// one set at a time give (images must not change with how the host computes them).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "render/pass_tables.h"
#include "render/progressive_sequence.h"
#include "spectral/rgb_upsampling.h"
#include "spectral/spectrum.h"
#include "test_support.h"

using namespace spectrace;

TEST(SpectrumAtManyWavelengths, IsEachWavelengthsValueBitForBit) {
    const std::vector<Spectrum> kinds = {
        Spectrum(ConstantSpectrum{0.3}, 2.0),
        Spectrum(TabulatedSpectrum{{{400, 0.1}, {500, 0.9}, {650, 0.4}}}, 1.5),
        Spectrum(BlackbodySpectrum{3200}, 60.0),
        Spectrum(CieIlluminantSpectrum{CieIlluminantSpectrum::Which::D65}),
        Spectrum(CieIlluminantSpectrum{CieIlluminantSpectrum::Which::A}, 0.5),
        Spectrum::from_rgb({0.6, 0.08, 0.06}, false),
        Spectrum::from_rgb({0.02, 0.025, 0.04}, true, 3.0),
        Spectrum::from_rgb({0.5, 0.5, 0.5}, false),
        Spectrum(FunctionSpectrum{[](double nm) { return 1.5 + 4200 / (nm * nm); }, "Cauchy"}),
        Spectrum(LineSpectrum{{{589.0, 1.0}, {589.6, 0.5}}}),
    };
    std::vector<double> nm;
    for (double w = 360; w <= 830; w += 2.7183) nm.push_back(w);
    nm.insert(nm.end(), {380.0, 780.0, 589.0, 400.0, 500.0, 650.0});
    std::vector<double> many(nm.size());
    for (const Spectrum& s : kinds) {
        s.at(nm, many);
        for (std::size_t i = 0; i < nm.size(); ++i) {
            const double one = s.at(nm[i]);
            EXPECT_EQ(std::memcmp(&one, &many[i], sizeof one), 0) << s.describe() << " at " << nm[i] << " nm: " << one
                                                                   << " one at a time, " << many[i] << " many";
        }
    }
}

TEST(SpectrumAtManyWavelengths, SigmoidSelectKeepsTheFormulaAndTheInfinities) {
    EXPECT_EQ(sigmoid(std::numeric_limits<double>::infinity()), 1.0);
    EXPECT_EQ(sigmoid(-std::numeric_limits<double>::infinity()), 0.0);
    for (const double x : {-1e300, -37.5, -1.0, -1e-9, 0.0, 3e-7, 0.75, 12.0, 1e200})
        EXPECT_EQ(sigmoid(x), 0.5 + x / (2.0 * std::sqrt(1.0 + x * x))) << x;
}

TEST(PassTables, TwoThreadsTabulateWhatOneSetAtATimeGives) {
    const Scene s = support::shipped_scene("phong-spheres", 64, 40, 1);
    const RenderPlan plan = plan_render(s, RenderControls{});
    const WavelengthLanes& bins = plan.kernels.bins;
    PackedScene packed = pack_scene(s, bins.lane_groups(), bins.used_lanes());
    packed.frame.wavelength_sets = static_cast<st_u32>(wavelength_sets(s));
    ASSERT_EQ(packed.frame.wavelength_sets, static_cast<st_u32>(ST_WAVELENGTH_SETS));
    PassTables t;  // kept from sample to sample, as the pass loop keeps it
    for (const std::uint32_t sample : {0u, 1u, 37u}) {
        tabulate_pass(packed, bins, s.render.seed, true, sample, t);
        std::vector<float> spectra, one;
        std::vector<std::vector<std::array<float, 3>>> xyz;
        for (int set = 0; set < ST_WAVELENGTH_SETS; ++set) {
            const std::vector<float> nm = sample_wavelengths(bins, sample, wavelength_set_seed(s.render.seed, set), true);
            packed.tabulate_spectra(bins, nm.data(), one);
            spectra.insert(spectra.end(), one.begin(), one.end());
            xyz.push_back(bins.sampled_xyz_weights(nm));
        }
        EXPECT_EQ(t.spectra, spectra) << "sample " << sample;
        EXPECT_EQ(t.xyz, xyz) << "sample " << sample;
    }
}
