#include "app/compare.h"

#include <algorithm>
#include <cmath>

#include <OpenImageIO/imageio.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "color/delta_e.h"
#include "color/display_profile.h"
#include "render/error_estimate.h"
#include "io/image_output.h"
#include "util/errors.h"
#include "util/input_file.h"

namespace spectrace {

namespace {

struct Loaded {
    int width = 0, height = 0;
    std::vector<float> rgb;  // the first three channels
    bool scene_linear = false;
    std::string colorspace;  // scene-linear images: their colour space in the config
};

// An image's first `channels` channels (3, or 1 for a mask), refusing special files (a FIFO would
// hang, /dev/zero never end) and non-finite pixels (a NaN reference would read as a perfect match).
Loaded load(const std::string& path, const ColorPipeline& color, int channels = 3) {
    check_input_file(path, "image", kMaxImageBytes, "");
    auto in = OIIO::ImageInput::open(path);
    if (!in) throw InputError(fmt::format("{}: expected a readable image ({})", path, OIIO::geterror()));
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.nchannels < channels)
        throw InputError(fmt::format("{}: expected at least {} channels, it has {}", path, channels, spec.nchannels));
    Loaded l;
    l.width = spec.width;
    l.height = spec.height;
    l.rgb.resize(static_cast<std::size_t>(spec.width) * static_cast<std::size_t>(spec.height) * 3);
    if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, l.rgb.data(), 3 * sizeof(float)))
        throw InputError(fmt::format("{}: expected a readable image ({})", path, in->geterror()));
    const auto bad = std::count_if(l.rgb.begin(), l.rgb.end(), [](float v) { return !std::isfinite(v); });
    if (bad > 0) throw InputError(fmt::format("{}: {} pixel values are NaN or infinite: nothing to compare with", path, bad));
    l.scene_linear = is_scene_linear_path(path);
    if (l.scene_linear) {
        l.colorspace = spec.get_string_attribute("spectrace:colorSpace");
        if (l.colorspace.empty()) l.colorspace = spec.get_string_attribute("oiio:ColorSpace");
        if (l.colorspace.empty() || !color.config()->getColorSpace(l.colorspace.c_str())) l.colorspace = "ACEScg";
    }
    return l;
}

// Display-encoded sRGB in [0, 1] for either kind of image.
std::vector<float> as_srgb_display(const Loaded& l, const ColorPipeline& color) {
    if (!l.scene_linear) return l.rgb;
    // The config's sRGB display ("sRGB - Display" in spectrace's), else its default one.
    DisplayChoice srgb;
    const auto config = color.config();
    for (int i = 0; i < config->getNumDisplays() && srgb.display.empty(); ++i)
        if (std::string(config->getDisplay(i)).rfind("sRGB", 0) == 0) srgb.display = config->getDisplay(i);
    return color.xyz_to_display(color.colorspace_to_xyz(l.rgb, l.colorspace), srgb);
}

// Display-encoded sRGB to CIELAB (D65).
Lab srgb_to_lab(const float* v) {
    double lin[3];
    for (int k = 0; k < 3; ++k) {
        const double c = std::clamp(static_cast<double>(v[k]), 0.0, 1.0);
        lin[k] = srgb_decode(c);
    }
    const std::array<double, 3> xyz = {0.4124 * lin[0] + 0.3576 * lin[1] + 0.1805 * lin[2],
                                       0.2126 * lin[0] + 0.7152 * lin[1] + 0.0722 * lin[2],
                                       0.0193 * lin[0] + 0.1192 * lin[1] + 0.9505 * lin[2]};
    return xyz_to_lab(xyz, {0.95047, 1.0, 1.08883});
}

}  // namespace

std::vector<float> read_xyz_image(const std::string& path, const ColorPipeline& color, int& width, int& height) {
    const Loaded l = load(path, color);
    if (!l.scene_linear) throw InputError(fmt::format("{}: expected a scene-linear EXR (spectrace render -o X.exr)", path));
    width = l.width;
    height = l.height;
    return color.colorspace_to_xyz(l.rgb, l.colorspace);
}

ImageDifference compare_images(const std::string& path_a, const std::string& path_b, const ColorPipeline& color,
                               const std::string& mask_path) {
    const Loaded a = load(path_a, color), b = load(path_b, color);
    const auto same_size = [&](const Loaded& x, const std::string& path) {
        if (x.width != b.width || x.height != b.height)
            throw InputError(fmt::format("{}: expected an image of {}x{} pixels like {}, it has {}x{}", path, b.width,
                                         b.height, path_b, x.width, x.height));
    };
    same_size(a, path_a);
    std::vector<bool> counted(static_cast<std::size_t>(b.width) * static_cast<std::size_t>(b.height), true);
    if (!mask_path.empty()) {
        const Loaded m = load(mask_path, color, 1);
        same_size(m, mask_path);
        for (std::size_t p = 0; p < counted.size(); ++p) counted[p] = m.rgb[3 * p] > 0;
    }
    ImageDifference d;
    d.width = a.width;
    d.height = a.height;
    const std::vector<float> da = as_srgb_display(a, color), db = as_srgb_display(b, color);
    std::vector<float> va, vb;
    if (a.scene_linear && b.scene_linear) {
        d.space = "CIE XYZ (scene-linear)";
        va = color.colorspace_to_xyz(a.rgb, a.colorspace);
        vb = color.colorspace_to_xyz(b.rgb, b.colorspace);
    } else {
        d.space = "sRGB (display-encoded)";
        va = da;
        vb = db;
    }
    const std::size_t n = va.size();
    const auto pixels = static_cast<std::size_t>(std::count(counted.begin(), counted.end(), true));
    if (pixels == 0) throw InputError(fmt::format("{}: expected some pixels above 0 in the mask", mask_path));
    d.pixels = pixels;
    double mean[3] = {0, 0, 0};
    for (std::size_t i = 0; i < n; ++i)
        if (counted[i / 3]) mean[i % 3] += vb[i] / static_cast<double>(pixels);
    double se = 0, rel = 0, de = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (!counted[i / 3]) continue;
        const double diff = static_cast<double>(va[i]) - vb[i];
        const double floor = 0.1 * std::abs(mean[i % 3]);
        const double denom = static_cast<double>(vb[i]) * vb[i] + floor * floor;
        se += diff * diff;
        rel += denom > 0 ? diff * diff / denom : 0.0;
        d.max_abs = std::max(d.max_abs, std::abs(diff));
    }
    for (std::size_t p = 0; p < counted.size(); ++p)
        if (counted[p]) de += delta_e2000(srgb_to_lab(&da[3 * p]), srgb_to_lab(&db[3 * p]));
    if (a.scene_linear && b.scene_linear && mask_path.empty()) {
        const ErrorEstimate e = error_against(va, vb, a.width, a.height);
        d.error = e.relative;
        d.error_p95 = e.p95;
    }
    d.rmse = std::sqrt(se / static_cast<double>(3 * pixels));
    d.relmse = rel / static_cast<double>(3 * pixels);
    d.mean_delta_e = de / static_cast<double>(pixels);
    return d;
}

int run_compare(const std::string& a, const std::string& b, bool json, const std::string& ocio_config,
                const std::string& mask) {
    const ColorPipeline color(ocio_config);
    const ImageDifference d = compare_images(a, b, color, mask);
    if (json) {
        nlohmann::json j = {{"image", a}, {"reference", b}, {"width", d.width}, {"height", d.height}, {"space", d.space},
                            {"pixels", d.pixels}, {"mask", mask}, {"error", d.error}, {"error_p95", d.error_p95},
                            {"rmse", d.rmse}, {"relmse", d.relmse}, {"relative_error", std::sqrt(d.relmse)},
                            {"max_abs", d.max_abs}, {"mean_delta_e2000", d.mean_delta_e}};
        fmt::print("{}\n", j.dump(2));
        return kExitOk;
    }
    fmt::print("compared      {} against {} ({}x{}{}), in {}\n", a, b, d.width, d.height,
               mask.empty() ? "" : fmt::format(", {} pixels of mask {}", d.pixels, mask), d.space);
    fmt::print("rmse          {:.6g}\n", d.rmse);
    fmt::print("relmse        {:.6g} (relative error {:.3g} %)\n", d.relmse, 100 * std::sqrt(d.relmse));
    if (d.error >= 0)
        fmt::print("error         {:.3g} % over the lit pixels, 95th percentile {:.3g} % (what a render prints as its error)\n",
                   100 * d.error, 100 * d.error_p95);
    fmt::print("max           {:.6g}\n", d.max_abs);
    fmt::print("mean dE2000   {:.4g} (as the sRGB display shows them)\n", d.mean_delta_e);
    return kExitOk;
}

}  // namespace spectrace
