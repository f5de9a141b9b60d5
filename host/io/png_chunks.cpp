#include "io/png_chunks.h"

#include <cstdint>
#include <cstring>

#include <zlib.h>

namespace spectrace {

namespace {

constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

std::uint32_t big_endian(const unsigned char* p) {
    return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | p[3];
}

// The offset of the sRGB chunk's length field, or 0 where there is none. Chunks are length (4),
// type (4), data (length), CRC of type and data (4).
std::size_t find_srgb_chunk(const std::vector<unsigned char>& png) {
    if (png.size() < sizeof kSignature || std::memcmp(png.data(), kSignature, sizeof kSignature) != 0) return 0;
    for (std::size_t at = sizeof kSignature; at + 12 <= png.size();) {
        const std::uint32_t length = big_endian(&png[at]);
        if (length > png.size() - at - 12) return 0;  // truncated
        if (std::memcmp(&png[at + 4], "sRGB", 4) == 0) return length == 1 ? at : 0;
        if (std::memcmp(&png[at + 4], "IDAT", 4) == 0) return 0;  // sRGB comes before the image data
        at += 12 + length;
    }
    return 0;
}

}  // namespace

bool set_png_srgb_intent(std::vector<unsigned char>& png, PngIntent intent) {
    const std::size_t at = find_srgb_chunk(png);
    if (at == 0) return false;
    png[at + 8] = static_cast<unsigned char>(intent);
    const auto crc = static_cast<std::uint32_t>(crc32(crc32(0L, Z_NULL, 0), &png[at + 4], 5));
    for (int i = 0; i < 4; ++i) png[at + 9 + static_cast<std::size_t>(i)] = static_cast<unsigned char>(crc >> (24 - 8 * i));
    return true;
}

int png_srgb_intent(const std::vector<unsigned char>& png) {
    const std::size_t at = find_srgb_chunk(png);
    return at == 0 ? -1 : png[at + 8];
}

}  // namespace spectrace
