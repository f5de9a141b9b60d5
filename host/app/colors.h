// `spectrace colors`: what an OpenColorIO config offers for spectrace's outputs.
#pragma once

#include <string>

namespace spectrace {

// Prints the config's colour spaces (for --working-space), displays and their views (for
// --display, --view; defaults marked) and looks (for --look). config_path "" = $OCIO, else
// spectrace's own config.
int run_colors(const std::string& config_path);

}  // namespace spectrace
