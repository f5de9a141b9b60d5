// A fast 64-bit checksum of bytes, eight at a time (FNV-1a's multiply and a final mix): for
// telling whether inputs changed (a scene's files, a film's header and data), not for security.
#pragma once

#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <string>
#include <string_view>

#include <fmt/format.h>

namespace spectrace {

inline std::uint64_t checksum64(std::initializer_list<std::string_view> pieces) {
    std::uint64_t h = 0xcbf29ce484222325ull;
    for (const std::string_view piece : pieces) {
        std::size_t i = 0;
        for (; i + 8 <= piece.size(); i += 8) {
            std::uint64_t w;
            std::memcpy(&w, piece.data() + i, 8);
            h = (h ^ w) * 0x100000001b3ull;
            h ^= h >> 29;
        }
        for (; i < piece.size(); ++i) h = (h ^ static_cast<unsigned char>(piece[i])) * 0x100000001b3ull;
        h = (h ^ piece.size()) * 0x100000001b3ull;  // where one piece ends and the next begins
    }
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdull;
    return h ^ (h >> 33);
}

// The same as 16 hex digits.
inline std::string checksum64_hex(std::initializer_list<std::string_view> pieces) {
    return fmt::format("{:016x}", checksum64(pieces));
}

}  // namespace spectrace
