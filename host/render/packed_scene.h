// The scene in the device's layout (kernels/shared/layout.h), plus the list of spectra that the
// host tabulates at each pass's lane wavelengths.
#pragma once

#include <vector>

#include "scene/scene.h"
#include "shared/layout.h"

namespace spectrace {

struct PackedScene {
    StFrame frame{};
    std::vector<StShape> shapes;
    std::vector<StMaterial> materials;
    std::vector<StPointLight> point_lights;
    std::vector<Spectrum> spectra;  // row i of the per-pass spectrum table

    // Fills `table` (spectra.size() rows of `lanes` floats) with every spectrum at the given lane
    // wavelengths; lanes at or beyond `bins` (padding) get zero.
    void tabulate_spectra(const float* wavelengths, int bins, int lanes, std::vector<float>& table) const;
};

// `spp` is the planned number of samples per pixel.
PackedScene pack_scene(const Scene& scene, int spp);

}  // namespace spectrace
