// The images a scene names, read with OpenImageIO and brought to linear Rec.709 through
// OpenColorIO: environment maps (scene/environment_map.h) and image textures (scene/texture.h).
// Apart from the scene readers so that the loader's JSON side builds without either library (the
// libFuzzer target, tests/fuzz, links its own).
//
// A file's colour space is `colour_space` where given, a space of the config at `ocio_config`
// (ColorPipeline's: "" = $OCIO when set, else spectrace's own; refused at that key if the config
// has no such space), else "sRGB - Texture" for integer texels (PNG, JPEG, 8- and 16-bit TIFF) and
// "Linear Rec.709 (sRGB)" for floating-point ones (EXR, HDR), spaces of spectrace's own config.
// One or two channels are grey (the second is alpha), three or more RGB (alpha ignored). Either
// fails at `image` for a file OpenImageIO cannot read or a component that is NaN or infinite.
#pragma once

#include <optional>

#include "scene/environment_map.h"
#include "scene/json_reader.h"
#include "scene/texture.h"

namespace spectrace {

// Fills map.width, map.height, map.rgb and map.file_digest from map.file, named at `image`.
void read_environment_image(const JsonReader& image, const std::optional<JsonReader>& colour_space, const std::string& ocio_config,
                            EnvironmentMap& map);

// Fills everything of t but t.file, named at `image`: its texels clamped to [0, 1] and upsampled
// as reflectances.
void read_texture_image(const JsonReader& image, const std::optional<JsonReader>& colour_space, const std::string& ocio_config,
                        TextureImage& t);

}  // namespace spectrace
