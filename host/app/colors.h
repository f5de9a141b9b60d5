// `spectrace colors`: what an OpenColorIO config offers for spectrace's outputs.
#pragma once

#include <string>

namespace spectrace {

// Prints the config's colour spaces (for --working-space), displays and their views (for
// --display, --view; defaults marked) and looks (for --look). config_path "" = $OCIO, else
// spectrace's own config.
int run_colors(const std::string& config_path);

// Writes spectrace's own config into dir (made if missing) as spectrace.ocio with the hue-keeping
// views' LUTs beside it as .cube files, so that OpenColorIO tools and other applications read the
// same views as spectrace.
int write_own_config(const std::string& dir);

}  // namespace spectrace
