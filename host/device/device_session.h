// One chosen OpenCL device with its context, queue and program cache.
#pragma once

#include <string>

#include "device/devices.h"
#include "device/program_cache.h"

namespace spectrace {

class DeviceSession {
public:
    // selector as in choose_device(); cache_folder as in ProgramCache.
    DeviceSession(const std::string& selector, const std::string& cache_folder);

    const DeviceEntry& entry() const { return entry_; }
    const cl::Context& context() const { return context_; }
    cl::CommandQueue& queue() { return queue_; }
    const ProgramCache& programs() const { return programs_; }

    BuiltProgram build(const std::string& entry_file, const std::string& options) const {
        return programs_.build(context_, entry_.device, entry_file, options);
    }

private:
    DeviceEntry entry_;
    cl::Context context_;
    cl::CommandQueue queue_;
    ProgramCache programs_;
};

// Work-group size used by every kernel launch: fixed, so PoCL compiles one work-group function.
constexpr std::size_t kLocalSize = 64;
inline std::size_t padded_global_size(std::size_t n) { return (n + kLocalSize - 1) / kLocalSize * kLocalSize; }

}  // namespace spectrace
