// Reading a spectrum wherever the scene format takes one (docs/scene-format.md, "Spectra").
#pragma once

#include "scene/json_reader.h"
#include "spectral/spectrum.h"

namespace spectrace {

// What a spectrum describes decides how an RGB triple is upsampled and what values are allowed.
enum class SpectrumRole {
    Reflectance,  // values in [0, 1]
    Emission,     // values >= 0, no upper bound
};

Spectrum read_spectrum(const JsonReader& r, SpectrumRole role);

}  // namespace spectrace
