// Writing files so that nothing is lost: the bytes go to a temporary file beside the target, are
// flushed to the disk, and only then renamed over the target. On any failure (a full disk, a
// folder that is not writable, a target that is a directory) the temporary is removed, the target
// is left as it was, and the error names the target.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace spectrace {

// A name beside `path` (so the rename stays on one file system), hidden, unique to this process
// and call (the process id and a counter: processes that share a folder, such as `ctest -j`
// runs sharing a kernel cache, never collide), keeping the extension.
std::string temporary_sibling(const std::string& path);

// Before any work is done: throws InputError unless `path` could be written (its folder exists and
// is writable, and it is not a directory or other non-regular file).
void check_writable_output(const std::string& path);

// A file a command reads or writes, named for messages ("scene file", "--stats output").
struct NamedPath {
    std::string what, path;
};
// Throws InputError (exit 2, before any work) when an output is one of the inputs, or two outputs
// are one file (the same path, a link to it, or another spelling of it). Empty paths are skipped.
void check_outputs_apart(const std::vector<NamedPath>& outputs, const std::vector<NamedPath>& inputs);

// Removes every temporary that a write is filling now (the signal thread calls it before a second
// signal ends the process: a film half-written is gigabytes left behind otherwise).
void remove_temporaries_in_flight();

// Writes `bytes` to `path` as above; throws std::runtime_error "PATH: cannot write (REASON)".
void write_file_atomically(const std::string& path, std::string_view bytes);
// The same for bytes in several pieces, written in order (no copy into one buffer).
void write_file_atomically(const std::string& path, const std::vector<std::string_view>& pieces);

}  // namespace spectrace
