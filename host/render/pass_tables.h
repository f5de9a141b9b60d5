// What a pass tabulates on the host before its kernels run: every wavelength set's spectra and
// colour weights at that pass's wavelengths (StFrame.wavelength_sets). The device waits for them,
// so the sets are split between two threads. (Making the next pass's tables on a thread while the
// current pass's kernels run was measured slower: the kernels lose more to the shared cores than
// the wait costs.)
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "render/packed_scene.h"
#include "render/wavelength_lanes.h"

namespace spectrace {

struct PassTables {
    std::vector<float> spectra;                           // set after set (DeviceScene::upload_spectra)
    std::vector<std::vector<std::array<float, 3>>> xyz;  // per set (DeviceFilm::set_xyz_weights)
};

// Into `t`, whose memory is kept from pass to pass (a fresh 200 KB table would be mapped and
// faulted in every pass).
void tabulate_pass(const PackedScene& packed, const WavelengthLanes& bins, std::uint32_t seed, bool jitter,
                   std::uint32_t sample, PassTables& t);

}  // namespace spectrace
