#include "scene/scene_files.h"

#include <filesystem>

#include <fmt/format.h>

namespace spectrace {

std::string scene_file_path(const JsonReader& f, const std::string& folder, bool sandbox) {
    std::filesystem::path p = f.string();
    if (p.is_relative()) p = std::filesystem::path(folder) / p;
    if (sandbox) {
        std::error_code ec;
        const auto inside = std::filesystem::weakly_canonical(folder, ec);
        const auto target = std::filesystem::weakly_canonical(p, ec);
        const auto rel = target.lexically_relative(inside);
        if (ec || rel.empty() || *rel.begin() == "..")
            f.fail(fmt::format("a file inside the scene's folder \"{}\" (--sandbox); \"{}\" is outside it", inside.string(),
                               target.string()));
    }
    return p.string();
}

}  // namespace spectrace
