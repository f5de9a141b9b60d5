// Files a scene names (OBJ meshes, environment maps): relative names resolve against the scene's
// folder, and under --sandbox nothing outside that folder is read.
#pragma once

#include <string>

#include "scene/json_reader.h"

namespace spectrace {

// The path of the file the string value `f` names; fails at f under `sandbox` when it lies outside `folder`.
std::string scene_file_path(const JsonReader& f, const std::string& folder, bool sandbox);

}  // namespace spectrace
