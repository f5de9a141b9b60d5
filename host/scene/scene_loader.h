// Loading and validating a JSON scene (format: docs/scene-format.md). Every error is an InputError
// whose message names the file, the JSON path and what was expected.
#pragma once

#include <optional>
#include <string>

#include "scene/scene.h"

namespace spectrace {

struct LoadOptions {
    // Files a scene names (OBJ meshes) must lie inside the scene file's folder, symbolic links
    // resolved: for scenes from elsewhere. Without it a scene may name any file the user can read.
    bool sandbox = false;
    // Replaces /render/integrator (spectrace render --integrator), before the materials are
    // checked against the integrator.
    std::optional<Integrator> integrator;
    // The OpenColorIO config whose colour spaces a map's or texture's `colour_space` names
    // (--ocio-config; "" = $OCIO when set, else spectrace's own). Defaults for files that name
    // none are spectrace's own spaces, read through its own config.
    std::string ocio_config;
};

Scene load_scene(const std::string& path, const LoadOptions& options = {});
Scene parse_scene(const std::string& json_text, const std::string& source_name, const LoadOptions& options = {});

// The scene at a fixed film size and sample count, with no time budget or target error of its
// own: how the tests and benchmarks render the shipped scenes.
Scene with_fixed_sampling(Scene scene, int width, int height, int spp);

}  // namespace spectrace
