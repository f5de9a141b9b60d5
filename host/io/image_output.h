// Writing images with OpenImageIO. Every file is written under a temporary name beside the target
// and renamed over it only when complete, so an existing output is never left half-written.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace spectrace {

struct ImageToWrite {
    int width = 0, height = 0;
    std::vector<std::string> channels;  // e.g. {"R", "G", "B"}
    std::vector<float> pixels;          // channels.size() floats per pixel, rows top to bottom
    enum class Storage { Float, Half, UInt8, UInt16 } storage = Storage::Float;
    std::vector<std::pair<std::string, std::string>> string_attributes;
    std::vector<std::pair<std::string, float>> float_attributes;
    std::vector<std::pair<std::string, int>> int_attributes;
    std::vector<float> chromaticities;  // 8 floats (R, G, B, white xy) or empty
    std::vector<unsigned char> icc_profile;  // written as the format's ICC profile (PNG iCCP, JPEG APP2, TIFF tag)
};

// The formats spectrace writes (and tests): .exr, .png, .jpg/.jpeg, .tif/.tiff, any case.
bool is_supported_image_path(const std::string& path);
std::string supported_image_extensions();  // for messages

// True for formats that hold scene-linear float pixels (.exr); display formats otherwise.
bool is_scene_linear_path(const std::string& path);

bool is_png_path(const std::string& path);

// The pixel storage a display format gets: 16 bits for TIFF, 8 bits otherwise.
ImageToWrite::Storage display_storage_for(const std::string& path);

// Throws std::runtime_error (unsupported extension, unwritable folder, OIIO error).
void write_image(const std::string& path, const ImageToWrite& image);

}  // namespace spectrace
