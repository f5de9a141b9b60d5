#include "render/pass_tables.h"

#include <algorithm>
#include <future>

#include "render/progressive_sequence.h"

namespace spectrace {

namespace {

// Sets [first, last) into their places in t (sized for every set).
void tabulate_sets(const PackedScene& packed, const WavelengthLanes& bins, std::uint32_t seed, bool jitter,
                   std::uint32_t sample, int first, int last, PassTables& t) {
    std::vector<float> set_table;
    for (int set = first; set < last; ++set) {
        const std::vector<float> wavelengths = sample_wavelengths(bins, sample, wavelength_set_seed(seed, set), jitter);
        packed.tabulate_spectra(bins, wavelengths.data(), set_table);
        std::copy(set_table.begin(), set_table.end(), t.spectra.begin() + static_cast<std::ptrdiff_t>(set * set_table.size()));
        t.xyz[static_cast<std::size_t>(set)] = bins.sampled_xyz_weights(wavelengths);
    }
}

}  // namespace

void tabulate_pass(const PackedScene& packed, const WavelengthLanes& bins, std::uint32_t seed, bool jitter,
                   std::uint32_t sample, PassTables& t) {
    const int sets = static_cast<int>(packed.frame.wavelength_sets);
    t.spectra.resize(static_cast<std::size_t>(sets) * packed.frame.spectrum_rows * static_cast<std::size_t>(bins.lanes()));
    t.xyz.resize(static_cast<std::size_t>(sets));
    if (sets < 16) {
        tabulate_sets(packed, bins, seed, jitter, sample, 0, sets, t);
        return;
    }
    auto upper = std::async(std::launch::async, [&] { tabulate_sets(packed, bins, seed, jitter, sample, sets / 2, sets, t); });
    tabulate_sets(packed, bins, seed, jitter, sample, 0, sets / 2, t);
    upper.get();
}

}  // namespace spectrace
