// Building OpenCL programs, with a binary cache keyed by everything that determines the binary:
// the device and driver, the assembled source and the option string.
//
// Cache folder: --kernel-cache DIR, else $SPECTRACE_CACHE_DIR, else $XDG_CACHE_HOME/spectrace/kernels,
// else ~/.cache/spectrace/kernels. "off" disables it. (PoCL keeps a cache of its own as well, in
// $POCL_CACHE_DIR, default ~/.cache/pocl.)
#pragma once

#include <string>

#include "device/opencl.h"

namespace spectrace {

struct BuiltProgram {
    cl::Program program;
    std::string options;
    double build_seconds = 0;  // wall time of this build, cache look-up included
    bool from_cache = false;   // true when the binary came from spectrace's cache
    std::string cache_file;    // where the binary is (or would be) cached; empty when caching is off
};

class ProgramCache {
public:
    explicit ProgramCache(std::string folder);  // "" = the default folder; "off" = no cache
    static std::string default_folder();

    // Builds `entry` (e.g. "whitted.cl", from the embedded kernels) with `options`. A compile
    // failure throws std::runtime_error carrying the compiler's log.
    BuiltProgram build(const cl::Context& context, const cl::Device& device, const std::string& entry,
                       const std::string& options) const;

    const std::string& folder() const { return folder_; }

private:
    std::string folder_;
};

}  // namespace spectrace
