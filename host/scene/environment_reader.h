// Reads "background": {"image": ...} into an EnvironmentMap (environment_map.h has the format).
#pragma once

#include <string>

#include "scene/environment_map.h"
#include "scene/json_reader.h"

namespace spectrace {

// `folder`: the scene's, for relative names; `sandbox`: refuse files outside it (--sandbox);
// `ocio_config`: the config a `colour_space` names a space of (io/scene_images.h).
// Every texel must be finite; negative components are taken as 0.
EnvironmentMap read_environment_map(const JsonReader& r, const std::string& folder, bool sandbox, const std::string& ocio_config);

// Whether a "background" value describes an environment map (an object with "image").
bool is_environment_map(const JsonReader& r);

}  // namespace spectrace
