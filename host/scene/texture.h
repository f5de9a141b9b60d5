// Image textures on surfaces: a reflectance or transmittance (a SPECTRUM key of lambert, phong,
// glossy, retroreflective, mirror and the thin sheets) given as
//   {"texture": FILE, "scale": [u, v], "colour_space": NAME}
// An image (any file OpenImageIO reads) converted from `colour_space` (default: "sRGB - Texture"
// for files of integer texels, PNG, JPEG, 8- and 16-bit TIFF; "Linear Rec.709 (sRGB)" for float
// ones, EXR, HDR) to linear Rec.709, each component clamped to [0, 1] and each texel upsampled to
// a smooth reflectance in [0, 1] at every wavelength (spectral/reflectance_table.h). Texture
// coordinates per kind of shape are in kernels/texture.cl; `scale` multiplies them (repeats).
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "spectral/spectrum.h"

namespace spectrace {

struct TextureImage {
    std::string file;
    std::string colour_space;  // the one it was converted from
    std::string file_digest;   // checksum of the file's bytes (Scene::input_digest)
    int width = 0, height = 0;
    std::vector<float> coefficients;  // 3 per texel (ReflectanceCoefficients), from the top row down
    Spectrum bound;  // the largest of its texels' reflectances per wavelength (energy checks)
};

struct Texture {
    std::shared_ptr<const TextureImage> image;  // shared by every use of one file and colour space
    std::array<double, 2> scale{1, 1};
};

// A reflectance or transmittance: a spectrum, or an image texture (index into Scene::textures;
// `spectrum` is then the image's bound, for what the host checks).
struct SurfaceSpectrum {
    Spectrum spectrum;
    int texture = -1;
    bool textured() const { return texture >= 0; }
};

}  // namespace spectrace
