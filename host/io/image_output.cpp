#include "io/image_output.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include "io/png_chunks.h"
#include "util/temporary_file.h"

namespace spectrace {

namespace fs = std::filesystem;

namespace {

std::string extension_of(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    return ext;
}

OIIO::TypeDesc type_of(ImageToWrite::Storage s) {
    switch (s) {
    case ImageToWrite::Storage::Half: return OIIO::TypeDesc::HALF;
    case ImageToWrite::Storage::UInt8: return OIIO::TypeDesc::UINT8;
    case ImageToWrite::Storage::UInt16: return OIIO::TypeDesc::UINT16;
    default: return OIIO::TypeDesc::FLOAT;
    }
}

}  // namespace

bool is_supported_image_path(const std::string& path) {
    const std::string ext = extension_of(path);
    for (const char* e : {".exr", ".png", ".jpg", ".jpeg", ".tif", ".tiff"})
        if (ext == e) return true;
    return false;
}

std::string supported_image_extensions() { return ".exr, .png, .jpg, .jpeg, .tif or .tiff"; }

bool is_scene_linear_path(const std::string& path) { return extension_of(path) == ".exr"; }

bool is_png_path(const std::string& path) { return extension_of(path) == ".png"; }

ImageToWrite::Storage display_storage_for(const std::string& path) {
    const std::string ext = extension_of(path);
    return (ext == ".tif" || ext == ".tiff") ? ImageToWrite::Storage::UInt16 : ImageToWrite::Storage::UInt8;
}

void write_image(const std::string& path, const ImageToWrite& image) {
    auto out = OIIO::ImageOutput::create(path);
    if (!out || !out->supports("ioproxy"))
        throw std::runtime_error(fmt::format("{}: no image format for extension \"{}\" ({})", path, extension_of(path),
                                             OIIO::geterror()));
    const int nch = static_cast<int>(image.channels.size());
    OIIO::ImageSpec spec(image.width, image.height, nch, type_of(image.storage));
    spec.channelnames = image.channels;
    spec.alpha_channel = -1;
    for (const auto& [k, v] : image.string_attributes) spec.attribute(k, v);
    for (const auto& [k, v] : image.float_attributes) spec.attribute(k, v);
    for (const auto& [k, v] : image.int_attributes) spec.attribute(k, v);
    if (!image.icc_profile.empty())
        spec.attribute("ICCProfile", OIIO::TypeDesc(OIIO::TypeDesc::UINT8, static_cast<int>(image.icc_profile.size())),
                       image.icc_profile.data());
    if (image.chromaticities.size() == 8)
        spec.attribute("chromaticities", OIIO::TypeDesc(OIIO::TypeDesc::FLOAT, 8), image.chromaticities.data());
    // Encoded in memory first: OpenImageIO's writers do not all report a failed write (a PNG on a
    // full disk came out truncated with success), so the file itself is written with checked I/O.
    std::vector<unsigned char> encoded;
    OIIO::Filesystem::IOVecOutput memory(encoded);
    out->set_ioproxy(&memory);
    auto fail = [&](const std::string& what) { return std::runtime_error(fmt::format("{}: {}", path, what)); };
    if (!out->open(path, spec)) throw fail(out->geterror());
    if (!out->write_image(OIIO::TypeDesc::FLOAT, image.pixels.data())) {
        const std::string err = out->geterror();
        out->close();
        throw fail(err);
    }
    if (!out->close()) throw fail(out->geterror());
    // OpenImageIO 2.4 marks its sRGB chunk absolute colorimetric (colours kept as measured, the
    // white not adapted to the viewer's); a rendered image for a screen wants perceptual.
    if (is_png_path(path)) set_png_srgb_intent(encoded, PngIntent::Perceptual);
    write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(encoded.data()), encoded.size()));
}

}  // namespace spectrace
