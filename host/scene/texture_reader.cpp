#include "scene/texture_reader.h"

#include "io/scene_images.h"
#include "scene/scene_files.h"
#include "scene/spectrum_reader.h"

namespace spectrace {

bool is_texture(const JsonReader& r) { return r.value().is_object() && r.has("texture"); }

SurfaceSpectrum SurfaceSpectrumReader::read(const JsonReader& value) {
    if (!is_texture(value)) return {read_spectrum(value, SpectrumRole::Reflectance)};
    value.expect_object({"texture", "scale", "colour_space"});
    const JsonReader file = value.at("texture");
    const std::string path = scene_file_path(file, folder_, sandbox_);
    const std::optional<JsonReader> colour_space = value.find("colour_space");
    Texture t;
    if (auto s = value.find("scale")) {
        if (s->array_size() != 2) s->fail("[u, v]: how many times the image repeats along each texture coordinate");
        for (std::size_t k = 0; k < 2; ++k) t.scale[k] = s->at(k).number_in(0, 1e6, true);
    }
    auto& image = images_[{path, colour_space ? colour_space->string() : ""}];
    if (!image) {
        auto read = std::make_shared<TextureImage>();
        read->file = path;
        read_texture_image(file, colour_space, ocio_config_, *read);
        image = std::move(read);
    }
    t.image = image;
    scene_.textures.push_back(std::move(t));
    return {image->bound, static_cast<int>(scene_.textures.size() - 1)};
}

SurfaceSpectrum SurfaceSpectrumReader::read_or(const JsonReader& r, const char* key, double fallback) {
    return r.has(key) ? read(r.at(key)) : SurfaceSpectrum{Spectrum::constant(fallback)};
}

}  // namespace spectrace
