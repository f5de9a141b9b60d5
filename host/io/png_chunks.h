// Edits of a PNG file's chunks in memory, for what OpenImageIO's PNG writer does not let us choose.
#pragma once

#include <vector>

namespace spectrace {

// PNG's sRGB chunk rendering intents (PNG specification, 11.3.3.5).
enum class PngIntent : unsigned char { Perceptual = 0, Relative = 1, Saturation = 2, Absolute = 3 };

// Sets the rendering intent of the sRGB chunk of the PNG file `png` and its CRC; false (nothing
// changed) when the file has no sRGB chunk or is not a PNG.
bool set_png_srgb_intent(std::vector<unsigned char>& png, PngIntent intent);

// The intent of the sRGB chunk, or -1 where there is none.
int png_srgb_intent(const std::vector<unsigned char>& png);

}  // namespace spectrace
