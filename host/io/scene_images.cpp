#include "io/scene_images.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <future>
#include <iterator>

#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include "color/color_pipeline.h"
#include "spectral/cie.h"
#include "spectral/reflectance_table.h"
#include "util/checksum.h"

namespace spectrace {

namespace {

constexpr const char* kLinearRec709 = "Linear Rec.709 (sRGB)";
constexpr const char* kSrgbTexture = "sRGB - Texture";

struct RgbImage {
    int width = 0, height = 0;
    std::vector<float> rgb;  // 3 per texel, from the top row down
    bool integer = false;    // stored as integers (display-encoded, as a rule), not floats
};

// The image's first three channels (one or two: grey, and grey with alpha), as floats; every one
// finite. Alpha is not used.
RgbImage read_rgb(const JsonReader& at, const std::string& path) {
    // The colour as stored: OpenImageIO would multiply it by alpha (which no texel here is seen through).
    OIIO::ImageSpec hints;
    hints.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path, &hints);
    if (!in) at.fail(fmt::format("an image file OpenImageIO can read; \"{}\": {}", path, OIIO::geterror()));
    const OIIO::ImageSpec spec = in->spec();
    RgbImage image;
    image.width = spec.width;
    image.height = spec.height;
    image.integer = !spec.format.is_floating_point();
    const int channels = spec.nchannels;

    if (image.width < 1 || image.height < 1)
        at.fail(fmt::format("an image of at least one texel; \"{}\" is {}x{}", path, image.width, image.height));
    std::vector<float> all(static_cast<std::size_t>(image.width) * image.height * channels);
    if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, all.data()))
        at.fail(fmt::format("an image file OpenImageIO can read; \"{}\": {}", path, in->geterror()));
    image.rgb.resize(static_cast<std::size_t>(image.width) * image.height * 3);
    for (std::size_t t = 0; t < image.rgb.size() / 3; ++t)
        for (int k = 0; k < 3; ++k) image.rgb[3 * t + k] = all[t * channels + (channels < 3 ? 0 : k)];
    const auto bad = std::count_if(image.rgb.begin(), image.rgb.end(), [](float v) { return !std::isfinite(v); });
    if (bad > 0) at.fail(fmt::format("an image of finite values; \"{}\" has {} components that are NaN or infinite", path, bad));
    return image;
}

// The texels converted to linear Rec.709 from `colour_space` (of the config at `ocio_config`), or
// from the default for the file (of spectrace's own config).
void to_linear_rec709(RgbImage& image, const JsonReader& at, const std::optional<JsonReader>& colour_space,
                      const std::string& ocio_config) {
    const std::string from = colour_space ? colour_space->string() : (image.integer ? kSrgbTexture : kLinearRec709);
    if (from == kLinearRec709) return;  // already there (spectrace's name for it)
    // Through the config's interchange to CIE XYZ (D65), then to linear Rec.709.
    std::vector<float> xyz;
    std::string origin = colour_space && !ocio_config.empty() ? ocio_config : "spectrace's own";
    try {
        const ColorPipeline config = colour_space ? ColorPipeline(ocio_config) : ColorPipeline::embedded();
        origin = config.origin();
        xyz = config.colorspace_to_xyz(image.rgb, from);
    } catch (const std::exception& e) {
        (colour_space ? *colour_space : at).fail(fmt::format("a colour space of the OCIO config {} (`spectrace colors`): {}", origin, e.what()));
    }
    for (std::size_t t = 0; t < image.rgb.size() / 3; ++t) {
        const auto rgb = cie::xyz_to_linear_rec709({xyz[3 * t], xyz[3 * t + 1], xyz[3 * t + 2]});
        for (int k = 0; k < 3; ++k) image.rgb[3 * t + k] = static_cast<float>(rgb[k]);
    }
}

// A checksum of the file's bytes (Scene::input_digest covers the files a scene reads).
std::string file_digest(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return checksum64_hex({bytes});
}

// The largest reflectance of any texel per wavelength, every 5 nm: a sigmoid grows with its
// argument, so the largest argument c0 t^2 + c1 t + c2 over the texels gives it. One pass over
// the texels, every wavelength's maximum kept at once.
Spectrum texture_bound(const std::vector<float>& coefficients) {
    constexpr int kSteps = 95;  // 360-830 nm every 5 nm
    std::array<double, kSteps> t, most;
    for (int k = 0; k < kSteps; ++k) t[k] = 5.0 * k / (cie::kTableMaxNm - cie::kTableMinNm), most[k] = -INFINITY;
    for (std::size_t i = 0; i + 2 < coefficients.size(); i += 3) {
        const double c0 = coefficients[i], c1 = coefficients[i + 1], c2 = coefficients[i + 2];
        for (int k = 0; k < kSteps; ++k) most[k] = std::max(most[k], (c0 * t[k] + c1) * t[k] + c2);
    }
    TabulatedSpectrum bound;
    for (int k = 0; k < kSteps; ++k) bound.points.emplace_back(cie::kTableMinNm + 5.0 * k, sigmoid(most[k]));
    return Spectrum(std::move(bound));
}

// Every texel's reflectance coefficients (linear Rec.709 in), the texels split over two threads.
std::vector<float> reflectance_texels(const std::vector<float>& rgb) {
    std::vector<float> c(rgb.size());
    auto convert = [&](std::size_t from, std::size_t to) {
        for (std::size_t i = from; i < to; i += 3) {
            const ReflectanceCoefficients r = reflectance_coefficients({rgb[i], rgb[i + 1], rgb[i + 2]});
            c[i] = r.c0;
            c[i + 1] = r.c1;
            c[i + 2] = r.c2;
        }
    };
    const std::size_t half = rgb.size() / 6 * 3;
    auto upper = std::async(std::launch::async, convert, half, rgb.size());
    convert(0, half);
    upper.get();
    return c;
}

}  // namespace

void read_environment_image(const JsonReader& image, const std::optional<JsonReader>& colour_space, const std::string& ocio_config,
                            EnvironmentMap& map) {
    RgbImage rgb = read_rgb(image, map.file);
    to_linear_rec709(rgb, image, colour_space, ocio_config);
    map.width = rgb.width;
    map.height = rgb.height;
    map.rgb = std::move(rgb.rgb);
    map.file_digest = file_digest(map.file);
}

void read_texture_image(const JsonReader& image, const std::optional<JsonReader>& colour_space, const std::string& ocio_config,
                        TextureImage& t) {
    RgbImage rgb = read_rgb(image, t.file);
    to_linear_rec709(rgb, image, colour_space, ocio_config);
    t.colour_space = colour_space ? colour_space->string() : (rgb.integer ? kSrgbTexture : kLinearRec709);
    t.width = rgb.width;
    t.height = rgb.height;
    t.coefficients = reflectance_texels(rgb.rgb);
    t.bound = texture_bound(t.coefficients);
    t.file_digest = file_digest(t.file);
}

}  // namespace spectrace
