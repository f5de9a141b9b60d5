#include "app/image_export.h"

#include <cmath>
#include <map>

#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include "io/image_output.h"
#include "util/errors.h"
#include "util/temporary_file.h"

namespace spectrace {

namespace {

// Chromaticities (R, G, B, white xy) of the scene-linear spaces spectrace's config defines.
const std::map<std::string, std::vector<float>>& known_chromaticities() {
    static const std::map<std::string, std::vector<float>> table = {
        {"ACEScg", {0.713f, 0.293f, 0.165f, 0.830f, 0.128f, 0.044f, 0.32168f, 0.33767f}},
        {"ACES2065-1", {0.7347f, 0.2653f, 0.0f, 1.0f, 0.0001f, -0.077f, 0.32168f, 0.33767f}},
        {"Linear Rec.709 (sRGB)", {0.64f, 0.33f, 0.30f, 0.60f, 0.15f, 0.06f, 0.3127f, 0.3290f}},
        // OpenEXR's convention for XYZ data: the primaries are X, Y, Z and the white is the
        // equal-energy point (1/3, 1/3), whatever the data's adapted white.
        {"CIE-XYZ-D65", {1.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 1.0f / 3.0f, 1.0f / 3.0f}},
    };
    return table;
}

// The JCGT 2021 spectral EXR channel name: "S0.550,000000nm" (comma as decimal mark).
std::string spectral_channel(double nm) {
    std::string s = fmt::format("{:.6f}", nm);
    std::replace(s.begin(), s.end(), '.', ',');
    return "S0." + s + "nm";
}

}  // namespace

void validate_export(const std::string& path, const ColorPipeline& color, const ExportSettings& settings) {
    if (!is_supported_image_path(path))
        throw InputError(fmt::format("{}: expected an image file name ending in {}", path, supported_image_extensions()));
    check_writable_output(path);
    // Every processor the output needs is built now (an unknown name, a missing LUT), not after
    // the render.
    if (is_scene_linear_path(path)) {
        color.xyz_to_colorspace({}, settings.working_space);
    } else {
        color.xyz_to_display({}, settings.display);
        if (settings.spectral) throw InputError(fmt::format("{}: --spectral needs an .exr output", path));
    }
}

std::size_t export_image(const std::string& path, const RenderResult& result, const ColorPipeline& color,
                         const ExportSettings& settings) {
    const float gain = static_cast<float>(std::exp2(settings.exposure_ev));
    std::vector<float> xyz = result.xyz;
    for (float& v : xyz) v *= gain;

    ImageToWrite image;
    image.width = result.width;
    image.height = result.height;
    image.string_attributes.emplace_back("Software", "spectrace " SPECTRACE_VERSION);
    if (settings.interrupted)
        image.string_attributes.emplace_back("spectrace:interrupted", fmt::format("true: {} samples per pixel", result.stats.samples));
    if (is_scene_linear_path(path)) {
        std::vector<float> rgb = color.xyz_to_colorspace(xyz, settings.working_space);
        image.string_attributes.emplace_back("oiio:ColorSpace", settings.working_space);
        image.string_attributes.emplace_back("spectrace:colorSpace", settings.working_space);
        if (auto it = known_chromaticities().find(settings.working_space); it != known_chromaticities().end())
            image.chromaticities = it->second;
        image.channels = {"R", "G", "B"};
        if (!settings.spectral) {
            image.pixels = std::move(rgb);
        } else {
            // RGB for viewers plus one channel per bin, radiance in W m^-2 sr^-1 nm^-1. The
            // exposure is the preview's alone: the spectral channels keep the absolute radiance
            // their units declare, and the EV attribute says what the RGB preview was scaled by.
            const int nb = result.bins.count();
            for (int b = 0; b < nb; ++b) image.channels.push_back(spectral_channel(result.bins.centre(b)));
            const std::size_t nch = image.channels.size(), pixels = rgb.size() / 3;
            image.pixels.resize(pixels * nch);
            for (std::size_t p = 0; p < pixels; ++p) {
                for (int k = 0; k < 3; ++k) image.pixels[p * nch + k] = rgb[p * 3 + k];
                for (int b = 0; b < nb; ++b)
                    image.pixels[p * nch + 3 + b] = result.spectral[p * nb + b];
            }
            image.string_attributes.emplace_back("spectralLayoutVersion", "1.0");
            image.string_attributes.emplace_back("emissiveUnits", "W.m^-2.sr^-1");
            image.float_attributes.emplace_back("EV", static_cast<float>(settings.exposure_ev));
        }
        image.storage = ImageToWrite::Storage::Float;
    } else {
        const DisplayChoice choice = color.resolve(settings.display);
        image.pixels = color.xyz_to_display(xyz, choice);
        image.channels = {"R", "G", "B"};
        image.storage = display_storage_for(path);
        image.string_attributes.emplace_back("oiio:ColorSpace", choice.display);
        image.string_attributes.emplace_back("spectrace:view", choice.view);
    }
    // Nothing non-finite reaches a file: an exposure or light strong enough to overflow float in
    // the colour conversion would otherwise write Inf or NaN.
    std::size_t nonfinite = 0;
    for (float& v : image.pixels)
        if (!std::isfinite(v)) {
            v = 0;
            ++nonfinite;
        }
    write_image(path, image);
    return nonfinite;
}

}  // namespace spectrace
