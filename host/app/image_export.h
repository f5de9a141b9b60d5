// Turning a render into image files: scene-linear EXR in a working space, display-referred PNG,
// JPEG and TIFF through a display and view, and an optional spectral EXR.
#pragma once

#include <string>
#include <vector>

#include "color/color_pipeline.h"
#include "render/renderer.h"

namespace spectrace {

struct ExportSettings {
    std::string working_space = "ACEScg";  // for scene-linear outputs
    DisplayChoice display;                 // for display outputs
    double exposure_ev = 0;
    bool spectral = false;  // .exr: also write the spectral channels (JCGT 2021 layout)
    bool aov = false;       // .exr: also write the albedo, N and Z layers (RenderResult::aov)
    bool interrupted = false;  // the render was stopped by Ctrl-C or SIGTERM: said in the header
    std::string scene_file;    // named in the header
};

// The luminance (cd/m^2) of Y = 1: an equal-energy spectral radiance of 1 W m^-2 sr^-1 nm^-1,
// 683 lm/W times the integral of y-bar. EXR headers give it as whiteLuminance (over 2^EV).
double luminance_of_unit_y();

// The spectral EXR's channels after R, G, B (JCGT 2021 layout, emissive S0): one per bin, named
// by its centre, holding the bin's mean spectral radiance (W m^-2 sr^-1 nm^-1) with passband
// [lower, upper]; then one per emission line, named by its wavelength, holding the line's
// radiance divided by kLinePassbandNm with that passband around the line (a spike, so that the
// passband's CMF integral is the CMFs at the line to 1e-6).
struct SpectralChannel {
    std::string name;
    double lower_nm, upper_nm;
    bool line;
};
constexpr double kLinePassbandNm = 0.01;
std::vector<SpectralChannel> spectral_channels(const WavelengthLanes& bins);

// Checks the path's format and the colour names before any rendering is done; throws InputError.
void validate_export(const std::string& path, const ColorPipeline& color, const ExportSettings& settings);

// Writes the image; returns how many pixel values were not finite after exposure and colour
// conversion (written as 0: a warning for the user, never an Inf or NaN in a file).
std::size_t export_image(const std::string& path, const RenderResult& result, const ColorPipeline& color,
                         const ExportSettings& settings);

}  // namespace spectrace
