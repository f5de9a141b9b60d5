#include "util/input_file.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <sys/stat.h>

#include "util/errors.h"

namespace spectrace {

std::uintmax_t check_input_file(const std::string& path, const std::string& what, std::uintmax_t max_bytes,
                                const std::string& context) {
    auto fail = [&](const std::string& why) { return InputError(fmt::format("{}expected a readable {}: {}", context, what, why)); };
    if (path.find('\0') != std::string::npos) throw fail("its name holds a NUL character");
    struct stat st{};
    if (::stat(path.c_str(), &st) != 0) throw fail(fmt::format("\"{}\": {}", path, std::strerror(errno)));
    if (S_ISDIR(st.st_mode)) throw fail(fmt::format("\"{}\" is a directory", path));
    if (!S_ISREG(st.st_mode)) throw fail(fmt::format("\"{}\" is not a regular file (a FIFO, socket or device)", path));
    if (static_cast<std::uintmax_t>(st.st_size) > max_bytes)
        throw fail(fmt::format("\"{}\" has {} bytes, more than the limit of {} MiB", path, st.st_size, max_bytes >> 20));
    return static_cast<std::uintmax_t>(st.st_size);
}

std::string read_input_file(const std::string& path, const std::string& what, std::uintmax_t max_bytes,
                            const std::string& context) {
    check_input_file(path, what, max_bytes, context);
    auto fail = [&](const std::string& why) { return InputError(fmt::format("{}expected a readable {}: {}", context, what, why)); };
    std::ifstream in(path, std::ios::binary);
    if (!in) throw fail(fmt::format("\"{}\": {}", path, std::strerror(errno)));
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw fail(fmt::format("\"{}\": read error", path));
    return text.str();
}

}  // namespace spectrace
