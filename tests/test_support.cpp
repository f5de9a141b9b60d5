#include "test_support.h"

#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sys/wait.h>

#include "scene/scene_loader.h"

namespace spectrace::support {

DeviceSession& device() {
    static DeviceSession session("", SPECTRACE_TEST_CACHE_DIR);
    return session;
}

Scene scene_from_json(const std::string& json) { return parse_scene(json, "<test>"); }

CommandResult run_spectrace(const std::string& args, const std::string& env) {
    const std::string cmd = env + (env.empty() ? "" : " ") + "'" SPECTRACE_BINARY "' " + args + " 2>&1";
    CommandResult r;
    std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
    if (!pipe) return r;
    std::array<char, 4096> buf;
    while (std::fgets(buf.data(), buf.size(), pipe.get())) r.output += buf.data();
    const int status = pclose(pipe.release());
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

std::string temp_folder(const std::string& name) {
    const auto dir = std::filesystem::path(SPECTRACE_TEST_TMP_DIR) / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir.string();
}

}  // namespace spectrace::support
