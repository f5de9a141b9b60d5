// Reading what polarises light (docs/scene-format.md, "Polarisation"): the polariser material, a
// beam's polarisation and render.polarisation.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "scene/json_reader.h"
#include "scene/scene.h"

namespace spectrace {

// {"type": "polariser", "axis": [x, y, z], "transmittance": k1, "blocked": k2}; k2 <= k1 <= 1.
PolariserMaterial read_polariser(const JsonReader& r, const SpectralSettings& range);

// A beam's "polarisation": {"linear": degrees} (from the horizontal towards up, about the beam)
// or {"stokes": [S0, S1, S2, S3]} (physical: S1^2 + S2^2 + S3^2 <= S0^2, S0 > 0), in the frame
// of beam_polarisation_frame. Returns the Stokes vector divided by S0.
std::array<double, 3> read_beam_polarisation(const JsonReader& r);

// "auto", "on" or "off" (the scene's render.polarisation, the --polarisation flag).
std::optional<PolarisationMode> polarisation_mode_named(const std::string& name);
PolarisationMode read_polarisation_mode(const JsonReader& r);

// Why a scene cannot be rendered with polarisation off (polarised output, a polariser on a
// shape, a polarised beam: they mean nothing without it), or empty. "auto" turns polarisation on for these first.
std::string polarisation_needed_by(const Scene& scene);

// render.polarisation "off" in a scene with a polariser on a shape or a polarised beam: fails at
// /render/polarisation (they mean nothing without it). `root` is the scene document's reader.
void check_polarisation_off(const Scene& scene, const JsonReader& root);

}  // namespace spectrace
