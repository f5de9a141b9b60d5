#include "io/environment_image.h"

#include <algorithm>
#include <cmath>

#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include "color/color_pipeline.h"
#include "spectral/cie.h"

namespace spectrace {

namespace {

constexpr const char* kLinearRec709 = "Linear Rec.709 (sRGB)";

// The image's first three channels (a one-channel image as grey), as floats.
std::vector<float> read_rgb(const JsonReader& at, const std::string& path, int& width, int& height) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) at.fail(fmt::format("an image file OpenImageIO can read; \"{}\": {}", path, OIIO::geterror()));
    const OIIO::ImageSpec spec = in->spec();
    width = spec.width;
    height = spec.height;
    const int channels = spec.nchannels;
    if (channels != 1 && channels < 3) at.fail(fmt::format("an image with one channel or at least three (RGB); \"{}\" has {}", path, channels));
    if (width < 1 || height < 1) at.fail(fmt::format("an image of at least one texel; \"{}\" is {}x{}", path, width, height));
    std::vector<float> all(static_cast<std::size_t>(width) * height * channels);
    if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, all.data()))
        at.fail(fmt::format("an image file OpenImageIO can read; \"{}\": {}", path, in->geterror()));
    std::vector<float> rgb(static_cast<std::size_t>(width) * height * 3);
    for (std::size_t t = 0; t < rgb.size() / 3; ++t)
        for (int k = 0; k < 3; ++k) rgb[3 * t + k] = all[t * channels + (channels == 1 ? 0 : k)];
    return rgb;
}

}  // namespace

void read_environment_image(const JsonReader& image, const std::optional<JsonReader>& colour_space, EnvironmentMap& map) {
    map.rgb = read_rgb(image, map.file, map.width, map.height);
    const auto texels = map.rgb.size() / 3;
    const std::size_t bad = static_cast<std::size_t>(std::count_if(map.rgb.begin(), map.rgb.end(), [](float v) { return !std::isfinite(v); }));
    if (bad > 0) image.fail(fmt::format("an image of finite values; \"{}\" has {} components that are NaN or infinite", map.file, bad));
    if (const auto& cs = colour_space; cs && cs->string() != kLinearRec709) {
        // Through the config's interchange to CIE XYZ (D65), then to linear Rec.709.
        std::vector<float> xyz;
        try {
            xyz = ColorPipeline().colorspace_to_xyz(map.rgb, cs->string());
        } catch (const std::exception& e) {
            cs->fail(fmt::format("a colour space of spectrace's OCIO config (`spectrace colors`): {}", e.what()));
        }
        for (std::size_t t = 0; t < texels; ++t) {
            const auto rgb = cie::xyz_to_linear_rec709({xyz[3 * t], xyz[3 * t + 1], xyz[3 * t + 2]});
            for (int k = 0; k < 3; ++k) map.rgb[3 * t + k] = static_cast<float>(rgb[k]);
        }
    }
}

}  // namespace spectrace
