// Error types that map to the command line's exit codes.
#pragma once

#include <stdexcept>
#include <string>

namespace spectrace {

// Exit codes of the spectrace command (documented in the README).
enum ExitCode : int {
    kExitOk = 0,
    kExitRuntime = 1,    // anything else: kernel build failure, I/O failure, a bug
    kExitBadInput = 2,   // a scene or command-line value is wrong
    kExitNoDevice = 3,   // no OpenCL platform or no usable device
};

// A bad input: a scene file that cannot be read, parsed or validated, or a bad flag value.
struct InputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// A command stopped by a signal before it finished (exit 128 + the signal, render/interrupt.h).
struct Interrupted : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// No OpenCL platform or device could be found or chosen.
struct NoDeviceError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

}  // namespace spectrace
