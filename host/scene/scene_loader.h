// Loading and validating a JSON scene (format: docs/scene-format.md). Every error is an InputError
// whose message names the file, the JSON path and what was expected.
#pragma once

#include <string>

#include "scene/scene.h"

namespace spectrace {

Scene load_scene(const std::string& path);
Scene parse_scene(const std::string& json_text, const std::string& source_name);

}  // namespace spectrace
