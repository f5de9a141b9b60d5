// The kernel cache holds native code that PoCL runs as it is (#28): an entry runs only when its
// checksum holds; a damaged entry, or anything else at its name, is rebuilt from source, never run
// and never a hang; a cache folder that others can write to and that is not ours is not used.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <sys/stat.h>
#include <unistd.h>

#include "test_support.h"

namespace fs = std::filesystem;

namespace {

const std::string kScene = SPECTRACE_SOURCE_DIR "/scenes/lambert-d65.json";

spectrace::support::CommandResult render_with(const std::string& cache, const std::string& out) {
    return spectrace::support::run_spectrace("render '" + kScene + "' --width 8 --height 6 --spp 1 -q --kernel-cache '" + cache +
                                                 "' -o '" + out + "'",
                                             "timeout 120");
}

std::vector<fs::path> entries(const std::string& cache) {
    std::vector<fs::path> out;
    for (const auto& e : fs::directory_iterator(cache))
        if (e.path().extension() == ".bin") out.push_back(e.path());
    return out;
}

}  // namespace

TEST(KernelCache, DamagedEntriesAreRebuiltNeverRun) {
    const std::string dir = spectrace::support::temp_folder("kernel_cache"), cache = dir + "/cache";
    ASSERT_EQ(render_with(cache, dir + "/a.png").exit_code, 0);
    const auto cached = render_with(cache, dir + "/b.png");
    ASSERT_NE(cached.output.find("(cached binary)"), std::string::npos) << cached.output;
    ASSERT_FALSE(entries(cache).empty());
    struct Damage {
        const char* name;
        std::function<void(const fs::path&)> apply;
    };
    const std::vector<Damage> damages = {
        {"one byte short", [](const fs::path& p) { fs::resize_file(p, fs::file_size(p) - 1); }},  // PoCL asserted
        {"200 bytes flipped", [](const fs::path& p) {
             std::fstream f(p, std::ios::in | std::ios::out | std::ios::binary);
             f.seekp(static_cast<std::streamoff>(fs::file_size(p) / 2));
             f << std::string(200, '\x5a');
         }},
        {"a FIFO", [](const fs::path& p) { fs::remove(p); ASSERT_EQ(mkfifo(p.c_str(), 0600), 0); }},  // blocked
        {"a directory", [](const fs::path& p) { fs::remove(p); fs::create_directory(p); }},
    };
    for (const Damage& d : damages) {
        for (const fs::path& e : entries(cache)) {
            d.apply(e);
        }
        const auto r = render_with(cache, dir + "/c.png");
        EXPECT_EQ(r.exit_code, 0) << d.name << ": " << r.output;
        EXPECT_NE(r.output.find("(compiled)"), std::string::npos) << d.name << ": " << r.output;
        for (const fs::path& e : entries(cache))  // put back a good entry for the next damage
            if (!fs::is_regular_file(e)) fs::remove_all(e);
        ASSERT_EQ(render_with(cache, dir + "/d.png").exit_code, 0);
    }
}

TEST(KernelCache, AFolderOthersCanWriteIsNotUsed) {
    if (::geteuid() != 0) GTEST_SKIP() << "needs root to make a folder owned by someone else";
    const std::string dir = spectrace::support::temp_folder("kernel_cache_foreign"), cache = dir + "/cache";
    fs::create_directory(cache);
    ASSERT_EQ(::chown(cache.c_str(), 65534, 65534), 0);
    fs::permissions(cache, fs::perms::all);
    const auto r = render_with(cache, dir + "/a.png");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("writable by others and not yours; not used"), std::string::npos) << r.output;
    EXPECT_TRUE(entries(cache).empty());
}
