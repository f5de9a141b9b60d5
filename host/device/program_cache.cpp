#include "device/program_cache.h"

#include <charconv>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include "device/kernel_sources.h"
#include "util/checksum.h"
#include "util/temporary_file.h"

namespace spectrace {

namespace fs = std::filesystem;

namespace {

// FNV-1a, 64-bit: stable across runs and platforms, which std::hash is not required to be.
std::uint64_t fnv1a(const std::string& s, std::uint64_t h = 0xcbf29ce484222325ull) {
    for (unsigned char c : s) {
        h ^= c;
        h *= 0x100000001b3ull;
    }
    return h;
}

std::string build_log(const cl::Program& program, const cl::Device& device) {
    try {
        return program.getBuildInfo<CL_PROGRAM_BUILD_LOG>(device);
    } catch (const cl::Error&) {
        return "(no build log)";
    }
}

// A cache entry: this magic line, the binary's checksum (util/checksum.h) and size, then the binary. PoCL binaries are
// native code and PoCL trusts them (one byte short crashed it): an entry runs only when its
// checksum holds, and anything else (truncated, flipped bytes, an older entry, a FIFO, a device,
// a directory at the key) is rebuilt from source and, where possible, overwritten.
constexpr std::string_view kEntryMagic = "spectrace kernel 2\n";
constexpr std::uintmax_t kMaxEntryBytes = 1ull << 30;

std::string checksum_of(const std::vector<unsigned char>& data) {
    return checksum64_hex({std::string_view(reinterpret_cast<const char*>(data.data()), data.size())});
}

bool read_entry(const std::string& path, std::vector<unsigned char>& out) {
    struct stat st{};
    if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode) || static_cast<std::uintmax_t>(st.st_size) > kMaxEntryBytes)
        return false;
    std::ifstream in(path, std::ios::binary);
    std::string magic(kEntryMagic.size(), '\0'), sum, size_line;
    if (!in.read(magic.data(), static_cast<std::streamsize>(magic.size())) || magic != kEntryMagic) return false;
    if (!std::getline(in, sum) || !std::getline(in, size_line)) return false;
    std::size_t size = 0;
    const auto [end, error] = std::from_chars(size_line.data(), size_line.data() + size_line.size(), size);
    if (error != std::errc() || end != size_line.data() + size_line.size() || size == 0 ||
        static_cast<std::uintmax_t>(in.tellg()) + size != static_cast<std::uintmax_t>(st.st_size))
        return false;
    out.resize(size);
    if (!in.read(reinterpret_cast<char*>(out.data()), static_cast<std::streamsize>(size))) return false;
    return checksum_of(out) == sum;
}

// Writes atomically, so a concurrent reader never sees half an entry; an unwritable cache is not an
// error (the build still succeeded).
void write_entry(const std::string& path, const std::vector<unsigned char>& data) {
    std::error_code ec;
    fs::create_directories(fs::path(path).parent_path(), ec);
    const std::string head = fmt::format("{}{}\n{}\n", kEntryMagic, checksum_of(data), data.size());
    try {
        write_file_atomically(path, {head, std::string_view(reinterpret_cast<const char*>(data.data()), data.size())});
    } catch (const std::runtime_error&) {
    }
}

// A folder others can write to (and that is not ours) could hand us their native code: not used.
bool safe_folder(const std::string& folder) {
    struct stat st{};
    if (::stat(folder.c_str(), &st) != 0) return true;  // made by us on the first write
    if (!S_ISDIR(st.st_mode)) return false;
    return st.st_uid == ::geteuid() || (st.st_mode & (S_IWGRP | S_IWOTH)) == 0;
}

}  // namespace

std::string ProgramCache::default_folder() {
    if (const char* d = std::getenv("SPECTRACE_CACHE_DIR"); d && *d) return d;
    if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return std::string(x) + "/spectrace/kernels";
    if (const char* h = std::getenv("HOME"); h && *h) return std::string(h) + "/.cache/spectrace/kernels";
    return "off";
}

ProgramCache::ProgramCache(std::string folder) : folder_(folder.empty() ? default_folder() : std::move(folder)) {}

BuiltProgram ProgramCache::build(const cl::Context& context, const cl::Device& device, const std::string& entry,
                                 const std::string& options) const {
    const auto start = std::chrono::steady_clock::now();
    const std::string source = assemble_kernel_source(entry);
    BuiltProgram out;
    out.options = options;

    const std::string key = device.getInfo<CL_DEVICE_NAME>() + '\n' + device.getInfo<CL_DRIVER_VERSION>() + '\n' +
                            device.getInfo<CL_DEVICE_VERSION>() + '\n' + options + '\n' + source;
    if (folder_ != "off") {
        if (safe_folder(folder_)) {
            out.cache_file = fmt::format("{}/{:016x}.bin", folder_, fnv1a(key));
        } else {
            static bool warned = false;
            if (!warned)
                fmt::print(stderr, "spectrace: warning: kernel cache {}: writable by others and not yours; not used (a "
                           "cached kernel is native code)\n", folder_);
            warned = true;
        }
    }

    std::vector<unsigned char> binary;
    if (!out.cache_file.empty() && read_entry(out.cache_file, binary)) {
        try {
            cl::Program::Binaries bins{binary};
            cl::Program p(context, {device}, bins);
            p.build({device}, options.c_str());
            out.program = p;
            out.from_cache = true;
        } catch (const cl::Error&) {
            out.from_cache = false;  // a stale or foreign binary: rebuild from source below
        }
    }
    if (!out.from_cache) {
        cl::Program p(context, source);
        try {
            p.build({device}, options.c_str());
        } catch (const cl::Error& e) {
            throw std::runtime_error(fmt::format("OpenCL kernel build of kernels/{} failed ({}) with options \"{}\":\n{}",
                                                 entry, e.err(), options, build_log(p, device)));
        }
        out.program = p;
        if (!out.cache_file.empty()) {
            const auto bins = p.getInfo<CL_PROGRAM_BINARIES>();
            if (!bins.empty() && !bins[0].empty()) write_entry(out.cache_file, bins[0]);
        }
    }
    out.build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return out;
}

}  // namespace spectrace
