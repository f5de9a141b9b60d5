#include "util/temporary_file.h"

#include <atomic>
#include <climits>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <set>
#include <stdexcept>

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include "util/errors.h"

namespace spectrace {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& tmp, const std::string& why) {
    if (!tmp.empty()) ::unlink(tmp.c_str());
    throw std::runtime_error(fmt::format("{}: cannot write ({}); any existing file is left as it was", path, why));
}

std::string errno_text(const char* what) { return fmt::format("{}: {}", what, std::strerror(errno)); }

// The temporaries being written now, for remove_temporaries_in_flight.
std::mutex in_flight_mutex;
std::set<std::string> in_flight;

// Registers a temporary while it is written; removes it from the list (not the disk) at the end.
struct InFlight {
    explicit InFlight(const std::string& tmp) : tmp_(tmp) {
        const std::lock_guard<std::mutex> lock(in_flight_mutex);
        in_flight.insert(tmp_);
    }
    ~InFlight() {
        const std::lock_guard<std::mutex> lock(in_flight_mutex);
        in_flight.erase(tmp_);
    }
    std::string tmp_;
};

}  // namespace

void remove_temporaries_in_flight() {
    const std::lock_guard<std::mutex> lock(in_flight_mutex);
    for (const std::string& tmp : in_flight) ::unlink(tmp.c_str());
}

std::string temporary_sibling(const std::string& path) {
    static std::atomic<unsigned> counter{0};
    const std::filesystem::path p(path);
    const std::string suffix = fmt::format(".tmp{}-{}{}", static_cast<long>(getpid()), counter++, p.extension().string());
    // A legal long name keeps a legal temporary: the stem is shortened to fit NAME_MAX.
    const std::size_t room = suffix.size() + 1 < NAME_MAX ? NAME_MAX - suffix.size() - 1 : 0;
    const std::string name = "." + p.stem().string().substr(0, room) + suffix;
    return (p.parent_path() / name).string();
}

void check_writable_output(const std::string& path) {
    struct stat st{};
    if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
        throw InputError(fmt::format("{}: expected an output file name, not {}", path,
                                     S_ISDIR(st.st_mode) ? "a directory" : "a special file"));
    const std::string folder = std::filesystem::path(path).parent_path().string();
    const std::string dir = folder.empty() ? "." : folder;
    if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
        throw InputError(fmt::format("{}: expected an output in an existing folder ({} is not one)", path, dir));
    if (::access(dir.c_str(), W_OK) != 0)
        throw InputError(fmt::format("{}: expected an output in a writable folder ({}: {})", path, dir, std::strerror(errno)));
}

namespace {

bool same_file(const std::string& a, const std::string& b) {
    std::error_code ea, eb;
    if (std::filesystem::exists(a, ea) && std::filesystem::exists(b, eb)) return std::filesystem::equivalent(a, b, ea);
    return std::filesystem::weakly_canonical(a, ea) == std::filesystem::weakly_canonical(b, eb);
}

}  // namespace

void check_outputs_apart(const std::vector<NamedPath>& outputs, const std::vector<NamedPath>& inputs) {
    for (std::size_t i = 0; i < outputs.size(); ++i) {
        if (outputs[i].path.empty()) continue;
        for (const NamedPath& in : inputs)
            if (!in.path.empty() && same_file(outputs[i].path, in.path))
                throw InputError(fmt::format("{}: the {} is the {} {}: writing it would destroy an input", outputs[i].path,
                                             outputs[i].what, in.what, in.path));
        for (std::size_t k = 0; k < i; ++k)
            if (!outputs[k].path.empty() && same_file(outputs[i].path, outputs[k].path))
                throw InputError(fmt::format("{}: the {} and the {} are one file: one would overwrite the other",
                                             outputs[i].path, outputs[k].what, outputs[i].what));
    }
}

void write_file_atomically(const std::string& path, std::string_view bytes) {
    write_file_atomically(path, std::vector<std::string_view>{bytes});
}

void write_file_atomically(const std::string& path, const std::vector<std::string_view>& pieces) {
    struct stat target{};
    if (::stat(path.c_str(), &target) == 0 && !S_ISREG(target.st_mode)) fail(path, "", "it exists and is not a regular file");
    const std::string tmp = temporary_sibling(path);
    const InFlight registered(tmp);
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0) fail(path, "", errno_text("create"));
    for (const std::string_view bytes : pieces) {
        std::size_t done = 0;
        while (done < bytes.size()) {
            const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) {
                const std::string why = errno_text("write");
                ::close(fd);
                fail(path, tmp, why);
            }
            done += static_cast<std::size_t>(n);
        }
    }
    // Delayed allocation can report a full disk only here.
    if (::fsync(fd) != 0) {
        const std::string why = errno_text("fsync");
        ::close(fd);
        fail(path, tmp, why);
    }
    if (::close(fd) != 0) fail(path, tmp, errno_text("close"));
    if (::rename(tmp.c_str(), path.c_str()) != 0) fail(path, tmp, errno_text("rename"));
    // The rename itself reaches the disk with the folder's entry.
    const std::string folder = std::filesystem::path(path).parent_path().string();
    const int dir = ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir >= 0) {
        ::fsync(dir);
        ::close(dir);
    }
}

}  // namespace spectrace
