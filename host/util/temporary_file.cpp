#include "util/temporary_file.h"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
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

}  // namespace

std::string temporary_sibling(const std::string& path) {
    static std::atomic<unsigned> counter{0};
    const std::filesystem::path p(path);
    const std::string name = fmt::format(".{}.tmp{}-{}{}", p.stem().string(), static_cast<long>(getpid()), counter++,
                                         p.extension().string());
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

void write_file_atomically(const std::string& path, std::string_view bytes) {
    write_file_atomically(path, std::vector<std::string_view>{bytes});
}

void write_file_atomically(const std::string& path, const std::vector<std::string_view>& pieces) {
    struct stat target{};
    if (::stat(path.c_str(), &target) == 0 && !S_ISREG(target.st_mode)) fail(path, "", "it exists and is not a regular file");
    const std::string tmp = temporary_sibling(path);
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
