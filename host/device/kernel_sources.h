// The OpenCL C sources, embedded in the binary at build time (cmake/EmbedFiles.cmake), so the
// program needs no kernel files on disk after installation. Quoted #includes are resolved here,
// against the embedded files, before the source goes to the OpenCL compiler.
#pragma once

#include <string>
#include <vector>

#include "util/embedded_file.h"

namespace spectrace {

const std::vector<EmbeddedFile>& embedded_kernel_files();

// The complete translation unit for `entry` (e.g. "whitted.cl"): every #include "..." replaced by
// the file it names, each file included once, with #line markers so compiler logs name the file.
// Throws std::runtime_error for a file that is not embedded.
std::string assemble_kernel_source(const std::string& entry);

}  // namespace spectrace
