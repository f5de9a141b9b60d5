#include "device/kernel_sources.h"

#include <set>
#include <sstream>
#include <stdexcept>

namespace spectrace {

namespace {

const EmbeddedFile* find_file(const std::string& path) {
    for (const auto& f : embedded_kernel_files())
        if (path == f.path) return &f;
    return nullptr;
}

std::string directory_of(const std::string& path) {
    const auto slash = path.rfind('/');
    return slash == std::string::npos ? "" : path.substr(0, slash + 1);
}

// Resolves `name` as included from `from`: first beside the including file, then from kernels/.
std::string resolve(const std::string& from, const std::string& name) {
    const std::string local = directory_of(from) + name;
    if (find_file(local)) return local;
    return name;
}

// Files under width/ are written once over the ray width and included once per width
// (kernels/ray_width.cl); every other file is inlined at its first include only.
bool included_per_width(const std::string& path) { return path.rfind("width/", 0) == 0; }

void append(const std::string& path, std::set<std::string>& done, std::ostringstream& out) {
    if (!done.insert(path).second && !included_per_width(path)) return;
    const EmbeddedFile* file = find_file(path);
    if (!file) throw std::runtime_error("kernel source not embedded: kernels/" + path);
    std::istringstream in(file->text);
    std::string line;
    int number = 0;
    out << "#line 1 \"" << path << "\"\n";
    while (std::getline(in, line)) {
        ++number;
        const auto first = line.find_first_not_of(" \t");
        if (first != std::string::npos && line.compare(first, 8, "#include") == 0) {
            const auto open = line.find('"', first);
            const auto close = open == std::string::npos ? open : line.find('"', open + 1);
            if (close != std::string::npos) {
                append(resolve(path, line.substr(open + 1, close - open - 1)), done, out);
                out << "#line " << number + 1 << " \"" << path << "\"\n";
                continue;
            }
        }
        out << line << '\n';
    }
}

}  // namespace

std::string assemble_kernel_source(const std::string& entry) {
    std::set<std::string> done;
    std::ostringstream out;
    append(entry, done, out);
    return out.str();
}

}  // namespace spectrace
