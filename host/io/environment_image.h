// The pixels of an environment map (scene/environment_map.h): read with OpenImageIO and brought
// to linear Rec.709 through OpenColorIO. Apart from the scene reader so that the loader's JSON
// side builds without either library (the libFuzzer target, tests/fuzz, links its own).
#pragma once

#include <optional>

#include "scene/environment_map.h"
#include "scene/json_reader.h"

namespace spectrace {

// Fills map.width, map.height and map.rgb from map.file, named at `image`; a `colour_space` other
// than linear Rec.709 is converted (refused at that key if the config has no such space). Fails at
// `image` for a file OpenImageIO cannot read, two channels, or a component that is NaN or infinite.
void read_environment_image(const JsonReader& image, const std::optional<JsonReader>& colour_space, EnvironmentMap& map);

}  // namespace spectrace
