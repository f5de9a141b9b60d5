// A text file embedded in the binary at build time by cmake/EmbedFiles.cmake.
#pragma once

#include <vector>

namespace spectrace {

struct EmbeddedFile {
    const char* path;  // relative to the folder it was embedded from
    const char* text;
};

}  // namespace spectrace
