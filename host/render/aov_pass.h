// The auxiliary images of a render (kernels/aov.cl), for compositing and denoisers: per pixel the
// albedo (CIE XYZ under D65, a white surface at the D65 white with Y = 1), the shading normal
// (world space, facing the camera) and the depth along the camera's axis, at the first surface
// each camera ray meets. Averaged over kAovPasses sub-pixel positions (the render's own); the
// depth is the nearest of them, ST_AOV_NO_DEPTH where no surface is hit.
#pragma once

#include <cstdint>
#include <vector>

#include "device/device_session.h"
#include "render/device_film.h"
#include "render/device_scene.h"
#include "render/packed_scene.h"

namespace spectrace {

constexpr int kAovPasses = 16;

// ST_AOV_FLOATS floats per pixel. `program`: a render program of the scene (each includes aov.cl).
std::vector<float> render_aovs(DeviceSession& device, const cl::Program& program, const DeviceScene& scene,
                               const DeviceFilm& film, const PackedScene& packed, const WavelengthLanes& bins,
                               std::uint32_t seed, bool jitter, std::size_t pixels);

// The lane weights that give the albedo of a pass whose lanes sit at `nm` as XYZ: the colour
// weights times D65, each channel scaled so that a reflectance of 1 gives the D65 white
// (0.3127, 0.3290) with Y = 1 exactly (the traced bins only; line lanes take no part).
std::vector<float> albedo_rows(const WavelengthLanes& bins, const std::vector<float>& nm, bool jitter);

}  // namespace spectrace
