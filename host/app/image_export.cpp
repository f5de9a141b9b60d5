#include "app/image_export.h"

#include <cmath>
#include <map>

#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include "color/display_profile.h"
#include "io/image_output.h"
#include "shared/layout.h"
#include "spectral/cie.h"
#include "util/errors.h"
#include "util/temporary_file.h"

namespace spectrace {

namespace {

// Chromaticities (R, G, B, white xy) that the working space's transform to XYZ cannot give: the
// ACES spaces reach XYZ-D65 through a Bradford adaptation from their D60 white, which would move
// their published primaries; and OpenEXR's convention for XYZ data.
const std::map<std::string, std::vector<float>>& published_chromaticities() {
    static const std::map<std::string, std::vector<float>> table = {
        {"ACEScg", {0.713f, 0.293f, 0.165f, 0.830f, 0.128f, 0.044f, 0.32168f, 0.33767f}},
        {"ACES2065-1", {0.7347f, 0.2653f, 0.0f, 1.0f, 0.0001f, -0.077f, 0.32168f, 0.33767f}},
        // OpenEXR's convention for XYZ data: the primaries are X, Y, Z and the white is the
        // equal-energy point (1/3, 1/3), whatever the data's adapted white.
        {"CIE-XYZ-D65", {1.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 1.0f / 3.0f, 1.0f / 3.0f}},
    };
    return table;
}

// A working space's chromaticities from its own transform: the xy of RGB (1, 0, 0), (0, 1, 0),
// (0, 0, 1) and (1, 1, 1) in XYZ-D65 (exact for a space with a D65 white; one with another white
// is described as the config adapts it to D65). An .exr holds scene-linear values, so a space
// whose transform is not linear (a log or display encoding: ACEScct, "sRGB - Texture") is
// refused.
std::vector<float> working_space_chromaticities(const ColorPipeline& color, const std::string& space) {
    const std::vector<float> probes = {1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1, 0.2f, 0.5f, 0.8f, 0.8f, 0.04f, 0.1f};
    std::vector<float> probe_sums = probes;
    for (float& v : probe_sums) v *= 4;
    const std::vector<float> xyz = color.colorspace_to_xyz(probes, space), xyz4 = color.colorspace_to_xyz(probe_sums, space);
    const auto at = [&](const std::vector<float>& v, int i, int k) { return static_cast<double>(v[3 * i + k]); };
    bool linear = true;
    for (int i = 3; i < 6; ++i)
        for (int k = 0; k < 3; ++k) {
            // each probe against the primaries' sum, and four times it against four times the probe
            double want = 0, size = 0;
            for (int c = 0; c < 3; ++c) {
                want += probes[3 * i + c] * at(xyz, c, k);
                size += std::abs(probes[3 * i + c] * at(xyz, c, k));
            }
            const double tolerance = 1e-4 * size + 1e-7;
            linear = linear && std::abs(at(xyz, i, k) - want) <= tolerance && std::abs(at(xyz4, i, k) - 4 * want) <= 4 * tolerance;
        }
    if (!linear)
        throw InputError(fmt::format("working space \"{}\" is not scene-linear (its transform to XYZ is not a matrix): an "
                                     ".exr holds linear values, so name a linear space such as ACEScg",
                                     space));
    if (auto it = published_chromaticities().find(space); it != published_chromaticities().end()) return it->second;
    std::vector<float> out;
    for (int i = 0; i < 4; ++i) {
        const auto xy = cie::chromaticity({at(xyz, i, 0), at(xyz, i, 1), at(xyz, i, 2)});
        out.push_back(static_cast<float>(xy[0]));
        out.push_back(static_cast<float>(xy[1]));
    }
    return out;
}

// The JCGT 2021 spectral EXR channel name: "S0.550,000000nm" (comma as decimal mark).
std::string spectral_channel(double nm) {
    std::string s = fmt::format("{:.6f}", nm);
    std::replace(s.begin(), s.end(), '.', ',');
    return "S0." + s + "nm";
}

// A channel's passband in the layout's spectrum attribute form ("400nm:1;425nm:1;"): sensitivity
// 1 over [lower, upper], 0 outside.
std::string passband(double lower, double upper) { return fmt::format("{:.6f}nm:1;{:.6f}nm:1;", lower, upper); }

}  // namespace

std::vector<SpectralChannel> spectral_channels(const WavelengthLanes& bins) {
    std::vector<SpectralChannel> out;
    for (int b = 0; b < bins.count(); ++b)
        out.push_back({spectral_channel(bins.centre(b)), bins.lower(b), bins.lower(b) + bins.width(), false});
    for (double nm : bins.lines()) {
        SpectralChannel c{spectral_channel(nm), nm - 0.5 * kLinePassbandNm, nm + 0.5 * kLinePassbandNm, true};
        // A line exactly on a bin centre keeps its own channel under a name a millionth of a nm above.
        for (const auto& o : out)
            if (o.name == c.name) c.name = spectral_channel(nm + 1e-6);
        out.push_back(c);
    }
    return out;
}

namespace {

// The spectral channels' values at pixel p (as spectral_channels orders them) of one Stokes
// component's images (RenderResult's spectral and lines, or a StokesImage's).
void spectral_values(const WavelengthLanes& bins, const std::vector<float>& spectral, const std::vector<float>& lines,
                     std::size_t p, float* out) {
    const std::size_t nb = static_cast<std::size_t>(bins.count()), nl = bins.lines().size();
    for (std::size_t b = 0; b < nb; ++b) out[b] = spectral[p * nb + b];
    for (std::size_t l = 0; l < nl; ++l) out[nb + l] = static_cast<float>(lines[p * nl + l] / kLinePassbandNm);
}

// The albedo XYZ of the auxiliary images, 3 per pixel.
std::vector<float> aov_albedo(const RenderResult& result) {
    const std::size_t pixels = result.aov.size() / ST_AOV_FLOATS;
    std::vector<float> xyz(pixels * 3);
    for (std::size_t p = 0; p < pixels; ++p)
        for (int k = 0; k < 3; ++k) xyz[p * 3 + k] = result.aov[p * ST_AOV_FLOATS + k];
    return xyz;
}

// Appends the layers albedo.R/G/B (in the working space), N.X/Y/Z and Z (the names denoisers and
// compositors look for) to an image whose channels are filled in already.
void add_aov_layers(ImageToWrite& image, const RenderResult& result, const std::vector<float>& albedo) {
    const std::size_t old = image.channels.size(), pixels = albedo.size() / 3;
    for (const char* c : {"albedo.R", "albedo.G", "albedo.B", "N.X", "N.Y", "N.Z", "Z"}) image.channels.push_back(c);
    const std::size_t nch = image.channels.size();
    std::vector<float> out(pixels * nch);
    for (std::size_t p = 0; p < pixels; ++p) {
        std::copy_n(&image.pixels[p * old], old, &out[p * nch]);
        for (int k = 0; k < 3; ++k) out[p * nch + old + k] = albedo[p * 3 + k];
        for (int k = 0; k < 4; ++k) out[p * nch + old + 3 + k] = result.aov[p * ST_AOV_FLOATS + 3 + k];
    }
    image.pixels = std::move(out);
}

// The ICC profile of the choice's display, fitted to its own transform; nothing where none would
// be right (*why_not says why).
std::optional<DisplayProfile> profile_of_display(const ColorPipeline& color, const DisplayChoice& choice,
                                                 std::string* why_not = nullptr) {
    const auto xyz = color.display_encoding_to_xyz(display_profile_probes(), choice, why_not);
    if (!xyz) return std::nullopt;
    return fit_display_profile(*xyz, choice.display + ", spectrace", why_not);
}

}  // namespace

double luminance_of_unit_y() { return 683.0 * cie::y_integral_full(); }

void validate_export(const std::string& path, const ColorPipeline& color, const ExportSettings& settings) {
    if (!is_supported_image_path(path))
        throw InputError(fmt::format("{}: expected an image file name ending in {}", path, supported_image_extensions()));
    check_writable_output(path);
    // Every processor the output needs is built now (an unknown name, a missing LUT), not after
    // the render.
    if (is_scene_linear_path(path)) {
        color.xyz_to_colorspace({}, settings.working_space);
        working_space_chromaticities(color, settings.working_space);
    } else {
        color.xyz_to_display({}, settings.display);
        std::string why_not;
        const DisplayChoice choice = color.resolve(settings.display);
        if (!profile_of_display(color, choice, &why_not))
            fmt::print(stderr, "spectrace: warning: {}: no colour profile for display \"{}\" (view \"{}\"): {}; viewers will "
                       "assume sRGB\n", path, choice.display, choice.view, why_not);
        if (settings.spectral) throw InputError(fmt::format("{}: --spectral needs an .exr output", path));
        if (settings.aov) throw InputError(fmt::format("{}: --aov needs an .exr output", path));
    }
}

namespace {

// What a pipeline needs to know of the render, in every format that keeps attributes.
void add_render_attributes(ImageToWrite& image, const RenderResult& result, const ExportSettings& settings) {
    const RenderStats& stats = result.stats;
    image.string_attributes.emplace_back("Software", "spectrace " SPECTRACE_VERSION);
    if (!settings.scene_file.empty()) image.string_attributes.emplace_back("spectrace:scene", settings.scene_file);
    image.int_attributes.emplace_back("spectrace:samples", stats.samples);
    image.float_attributes.emplace_back("spectrace:meanSamples", static_cast<float>(stats.mean_samples));
    image.float_attributes.emplace_back("spectrace:renderSeconds", static_cast<float>(stats.render_seconds));
    if (stats.relative_error >= 0) {
        image.float_attributes.emplace_back("spectrace:relativeError", static_cast<float>(stats.relative_error));
        image.float_attributes.emplace_back("spectrace:errorP95", static_cast<float>(stats.error_p95));
    }
    if (stats.stop_reason)
        image.string_attributes.emplace_back("spectrace:stopReason", std::string(stop_reason_name(*stats.stop_reason)));
    image.int_attributes.emplace_back("spectrace:bins", result.bins.count());
    image.float_attributes.emplace_back("spectrace:exposureEV", static_cast<float>(settings.exposure_ev));
    if (settings.interrupted)
        image.string_attributes.emplace_back("spectrace:interrupted", fmt::format("true: {} samples per pixel", result.stats.samples));
}

// A Stokes component's channel: the S0 channel's name with S1, S2 or S3 in its place.
std::string stokes_channel(const std::string& s0_name, int component) { return fmt::format("S{}", component) + s0_name.substr(2); }

// RGB for viewers plus one channel per bin, radiance in W m^-2 sr^-1 nm^-1. The exposure is the
// preview's alone: the spectral channels keep the absolute radiance their units declare, and the
// EV attribute says what the RGB preview was scaled by. Each channel declares its passband (an
// attribute named as the channel, the layout's per-channel sensitivity): a bin's mean over the
// bin, a line's radiance over kLinePassbandNm, so value times the passband's CMF integral,
// summed, is the XYZ.
void add_spectral_channels(ImageToWrite& image, const RenderResult& result, const std::vector<float>& rgb,
                           const ExportSettings& settings) {
    const std::vector<SpectralChannel> spectral = spectral_channels(result.bins);
    std::string lines;
    // Polarised output: S1, S2, S3 after S0, channel for channel (the layout's Stokes components).
    const int components = 1 + static_cast<int>(result.stokes.size());
    for (int k = 0; k < components; ++k)
        for (const auto& c : spectral) {
            const std::string name = k == 0 ? c.name : stokes_channel(c.name, k);
            image.channels.push_back(name);
            image.string_attributes.emplace_back(name, passband(c.lower_nm, c.upper_nm));
            if (c.line) lines += (lines.empty() ? "" : ";") + name;
        }
    const std::size_t nch = image.channels.size(), pixels = rgb.size() / 3;
    image.pixels.resize(pixels * nch);
    for (std::size_t p = 0; p < pixels; ++p) {
        for (int k = 0; k < 3; ++k) image.pixels[p * nch + k] = rgb[p * 3 + k];
        for (int k = 0; k < components; ++k)
            spectral_values(result.bins, k == 0 ? result.spectral : result.stokes[static_cast<std::size_t>(k - 1)].spectral,
                            k == 0 ? result.lines : result.stokes[static_cast<std::size_t>(k - 1)].lines, p,
                            &image.pixels[p * nch + 3 + static_cast<std::size_t>(k) * spectral.size()]);
    }
    // S3 > 0: the field turns counter-clockwise as the camera sees the light come (right-handed
    // about its direction of travel); S1 > 0 horizontal, S2 > 0 at +45 degrees towards up.
    if (components > 1) image.string_attributes.emplace_back("polarisationHandedness", "right");
    image.string_attributes.emplace_back("spectralLayoutVersion", "1.0");
    image.string_attributes.emplace_back("emissiveUnits", "W.m^-2.sr^-1");
    if (!lines.empty()) image.string_attributes.emplace_back("spectrace:lineChannels", lines);
    image.float_attributes.emplace_back("EV", static_cast<float>(settings.exposure_ev));
}

// Scene-linear pixels in the working space, with its chromaticities and photometric scale.
void fill_scene_linear(ImageToWrite& image, const RenderResult& result, const ColorPipeline& color,
                       const ExportSettings& settings, const std::vector<float>& xyz, float gain) {
    std::vector<float> rgb = color.xyz_to_colorspace(xyz, settings.working_space);
    image.string_attributes.emplace_back("oiio:ColorSpace", settings.working_space);
    image.string_attributes.emplace_back("spectrace:colorSpace", settings.working_space);
    image.chromaticities = working_space_chromaticities(color, settings.working_space);
    // OpenEXR's photometric scale: the luminance of RGB (1, 1, 1), whose Y is 1 in every
    // working space (each keeps Y), over the exposure the pixels carry.
    image.float_attributes.emplace_back("whiteLuminance", static_cast<float>(luminance_of_unit_y() / gain));
    image.channels = {"R", "G", "B"};
    if (!settings.spectral) image.pixels = std::move(rgb);
    else add_spectral_channels(image, result, rgb, settings);
    if (settings.aov) add_aov_layers(image, result, color.xyz_to_colorspace(aov_albedo(result), settings.working_space));
    image.storage = ImageToWrite::Storage::Float;
}

// Display pixels through the display and view, tagged with the display.
void fill_display(ImageToWrite& image, const std::string& path, const ColorPipeline& color, const ExportSettings& settings,
                  const std::vector<float>& xyz) {
    const DisplayChoice choice = color.resolve(settings.display);
    image.pixels = color.xyz_to_display(xyz, choice);
    image.channels = {"R", "G", "B"};
    image.storage = display_storage_for(path);
    image.string_attributes.emplace_back("spectrace:display", choice.display);
    image.string_attributes.emplace_back("spectrace:view", choice.view);
    // Viewers are told the display: PNG's sRGB chunk for sRGB (OpenImageIO writes it, with
    // gAMA and cHRM, for the colour space "sRGB"), else the display's ICC profile. (Only for
    // PNG: OpenImageIO 2.4's TIFF writer given "sRGB" writes a directory readers reject.)
    const auto profile = profile_of_display(color, choice);
    const bool srgb_chunk = profile && profile->is_srgb && is_png_path(path);
    image.string_attributes.emplace_back("oiio:ColorSpace", srgb_chunk ? "sRGB" : choice.display);
    if (profile && !srgb_chunk) image.icc_profile = profile->icc;
}

}  // namespace

std::size_t export_image(const std::string& path, const RenderResult& result, const ColorPipeline& color,
                         const ExportSettings& settings) {
    const float gain = static_cast<float>(std::exp2(settings.exposure_ev));
    std::vector<float> xyz = result.xyz;
    for (float& v : xyz) v *= gain;

    ImageToWrite image;
    image.width = result.width;
    image.height = result.height;
    add_render_attributes(image, result, settings);
    if (is_scene_linear_path(path)) fill_scene_linear(image, result, color, settings, xyz, gain);
    else fill_display(image, path, color, settings, xyz);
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
