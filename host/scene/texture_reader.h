// Reads reflectances and transmittances that may be image textures (scene/texture.h): a SPECTRUM
// (spectrum_reader.h), or {"texture": FILE, "scale": [u, v], "colour_space": NAME}.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <utility>

#include "scene/json_reader.h"
#include "scene/scene.h"

namespace spectrace {

class SurfaceSpectrumReader {
public:
    // Textures go to scene.textures; `folder`: the scene's, for relative names; `sandbox`: refuse
    // files outside it (--sandbox); `ocio_config`: the config a `colour_space` names a space of.
    SurfaceSpectrumReader(Scene& scene, std::string folder, bool sandbox, std::string ocio_config)
        : scene_(scene), folder_(std::move(folder)), sandbox_(sandbox), ocio_config_(std::move(ocio_config)) {}

    SurfaceSpectrum read(const JsonReader& value);
    // r's `key`, or the constant `fallback` where r has none.
    SurfaceSpectrum read_or(const JsonReader& r, const char* key, double fallback);

private:
    Scene& scene_;
    std::string folder_;
    bool sandbox_;
    std::string ocio_config_;
    // Each (file, colour space) is read once, however many materials use it.
    std::map<std::pair<std::string, std::string>, std::shared_ptr<const TextureImage>> images_;
};

// Whether a SPECTRUM value describes an image texture (an object with "texture").
bool is_texture(const JsonReader& r);

}  // namespace spectrace
