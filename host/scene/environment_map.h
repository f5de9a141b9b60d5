// An environment map: "background": {"image": FILE, "scale": s, "rotation": deg, "colour_space": NAME}.
// An equirectangular image (any file OpenImageIO reads: EXR, HDR, PNG, ...) of the radiance
// around the scene, its centre looking along -z and its top up (+y), turned about +y by
// `rotation` degrees (right-handed: 90 brings the centre to -x). Texels are converted from
// `colour_space` (a colour space of spectrace's OCIO config; default "Linear Rec.709 (sRGB)") to
// linear Rec.709 and become RGB emitters (spectral/emitter_table.h): a texel (1, 1, 1) emits D65
// of luminance 1, times `scale`.
#pragma once

#include <string>
#include <vector>

#include "spectral/spectrum.h"

namespace spectrace {

struct EnvironmentMap {
    std::string file;
    int width = 0, height = 0;
    std::vector<float> rgb;  // linear Rec.709, 3 per texel from the top row down, times the scale
    double rotation_deg = 0;
    std::string file_digest;  // checksum of the file's bytes (Scene::input_digest)
};

// The solid angle a texel of row y covers, up to a constant: sin theta at the row's centre.
double environment_row_weight(const EnvironmentMap& map, int y);

// The map's mean radiance over the sphere of directions, as an RGB emitter: what the host's
// decisions about light take the background to be (which lanes carry light, the features).
Spectrum mean_radiance(const EnvironmentMap& map);

}  // namespace spectrace
