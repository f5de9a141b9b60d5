// Reading refractive indices and media (docs/scene-format.md, "Media and indices").
#pragma once

#include "scene/json_reader.h"
#include "scene/scene.h"

namespace spectrace {

IorModel read_ior(const JsonReader& r);

// A medium object {"ior": ..., "attenuation" | "transmittance": ...}, or, for a dielectric given
// inline, the same keys read from the material object.
Medium read_medium(const JsonReader& r, const std::string& name);

// Checks every medium's index over the scene's spectral range; throws InputError naming the JSON
// path `where(i)` of medium i and the first wavelength where the index is not finite or < 1.
void validate_media(const Scene& scene, const std::vector<std::string>& where);

}  // namespace spectrace
