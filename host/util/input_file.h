// Reading an input file (a scene, an OBJ) whole, refusing what is not one: a missing or unreadable
// file, a directory, a FIFO or device (which would hang or never end), a symlink loop, or a file
// larger than a stated limit. Every refusal is an InputError that starts with `context` (the
// file and JSON pointer that named the file) and says what is wrong.
#pragma once

#include <cstdint>
#include <string>

namespace spectrace {

constexpr std::uintmax_t kMaxSceneBytes = 64ull << 20;  // 64 MiB of JSON
constexpr std::uintmax_t kMaxMeshBytes = 1ull << 30;    // 1 GiB of OBJ

constexpr std::uintmax_t kMaxImageBytes = 16ull << 30;  // 16 GiB: an image to compare

// Refuses (InputError, as below) what is not a regular file of at most max_bytes; returns its size.
std::uintmax_t check_input_file(const std::string& path, const std::string& what, std::uintmax_t max_bytes,
                                const std::string& context);

// `what` names the kind of file for messages ("scene file", "OBJ file").
std::string read_input_file(const std::string& path, const std::string& what, std::uintmax_t max_bytes,
                            const std::string& context);

}  // namespace spectrace
