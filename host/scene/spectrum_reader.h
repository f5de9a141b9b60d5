// Reading a spectrum wherever the scene format takes one (docs/scene-format.md, "Spectra").
#pragma once

#include "scene/json_reader.h"
#include "spectral/spectrum.h"

namespace spectrace {

// What a spectrum describes decides how an RGB triple is upsampled and what values are allowed.
enum class SpectrumRole {
    Reflectance,  // values in [0, 1]
    Emission,     // values >= 0, at most kMaxEmission
    Coefficient,  // values >= 0, unbounded (a metal's n and k)
};

// The largest emitted value (radiance, intensity or irradiance per nm, scale included) a scene may
// ask for: the kernels are float32 (up to 3.4e38), and light is multiplied on its way (1/d^2,
// sampling weights, exposure); beyond it a render would overflow to Inf.
constexpr double kMaxEmission = 1e20;

Spectrum read_spectrum(const JsonReader& r, SpectrumRole role);
// The spectrum without the emission bound (for readers that scale it further and check after).
Spectrum read_spectrum_value(const JsonReader& r, SpectrumRole role);
// Fails at `where` unless the emitted spectrum s stays within kMaxEmission (lines included).
void check_emission_range(const JsonReader& where, const Spectrum& s);

}  // namespace spectrace
