#include "scene/environment_reader.h"

#include <algorithm>
#include <cmath>

#include "io/scene_images.h"
#include "scene/scene_files.h"

namespace spectrace {

bool is_environment_map(const JsonReader& r) { return r.value().is_object() && r.has("image"); }

EnvironmentMap read_environment_map(const JsonReader& r, const std::string& folder, bool sandbox, const std::string& ocio_config) {
    r.expect_object({"image", "scale", "rotation", "colour_space"});
    EnvironmentMap map;
    const JsonReader image = r.at("image");
    map.file = scene_file_path(image, folder, sandbox);
    const double scale = r.number_or("scale", 1.0, 0, 1e30);
    if (auto rot = r.find("rotation")) map.rotation_deg = rot->number_in(-360, 360);
    read_environment_image(image, r.find("colour_space"), ocio_config, map);
    for (float& v : map.rgb) v = std::max(0.f, v) * static_cast<float>(scale);
    return map;
}

}  // namespace spectrace
