// Mutation fuzzing in CI, with the compiler the project builds with (tests/fuzz/ has the libFuzzer
// target for clang): every shipped scene, and a mesh file, mutated a few thousand ways with fixed
// seeds. Each mutant either loads (and then renders, small, with no NaN or Inf) or is refused
// with an InputError that names the file and a JSON pointer; nothing else may happen.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "render/renderer.h"
#include "scene/scene_loader.h"
#include "test_support.h"
#include "util/errors.h"

using namespace spectrace;
namespace fs = std::filesystem;

namespace {

// Values that break naive code: overflow, underflow, NaN spelled as JSON cannot, huge counts.
const char* const kHostileTokens[] = {"0", "-1", "1e400", "-1e400", "1e-400", "NaN", "nan", "1e30", "-0", "4294967299",
                                      "3.5e38", "1e-45", "\"x\"", "null", "[]", "{}", "true", "2147483648", "1e20",
                                      "0.0000001"};

std::string read(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// One random edit of `text`: a number or token replaced by a hostile one, a span deleted, a line
// duplicated (duplicate keys), two bytes swapped, or a byte inserted.
std::string mutate(std::string text, std::mt19937& rng) {
    auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
    if (text.empty()) return "{";
    switch (pick(5)) {
    case 0: {  // replace the number or literal at a random place
        std::size_t at = pick(text.size());
        while (at < text.size() && !(std::isdigit(static_cast<unsigned char>(text[at])) || text[at] == '-')) ++at;
        std::size_t end = at;
        while (end < text.size() && std::string("0123456789.eE+-").find(text[end]) != std::string::npos) ++end;
        return text.replace(at, end - at, kHostileTokens[pick(std::size(kHostileTokens))]);
    }
    case 1: return text.erase(pick(text.size()), 1 + pick(12));
    case 2: {
        const std::size_t at = text.find('\n', pick(text.size()));
        if (at == std::string::npos) return text;
        const std::size_t end = text.find('\n', at + 1);
        return text.insert(at, text.substr(at, (end == std::string::npos ? text.size() : end) - at));
    }
    case 3: std::swap(text[pick(text.size())], text[pick(text.size())]); return text;
    default: return text.insert(pick(text.size()), 1, static_cast<char>(pick(256)));
    }
}

// Loads a mutant; returns the scene, or nothing when it was refused properly. A refusal that does
// not name the file and a pointer, or any other exception, fails the test with the input kept.
std::optional<Scene> try_load(const std::string& text, const std::string& name, const std::string& keep) {
    try {
        return parse_scene(text, name);
    } catch (const InputError& e) {
        if (std::string(e.what()).rfind(name + ": /", 0) == 0) return std::nullopt;
        std::ofstream(keep, std::ios::binary) << text;
        ADD_FAILURE() << "refusal without its file and pointer: " << e.what() << " (input kept in " << keep << ")";
    } catch (const std::exception& e) {
        std::ofstream(keep, std::ios::binary) << text;
        ADD_FAILURE() << "not an InputError: " << e.what() << " (input kept in " << keep << ")";
    }
    return std::nullopt;
}

using Clock = std::chrono::steady_clock;

}  // namespace

TEST(Fuzz, MutatedShippedScenesLoadOrAreRefusedWithFileAndPointer) {
    const std::string dir = support::temp_folder("fuzz");
    std::mt19937 rng(20261216);
    int loaded = 0, refused = 0, rendered = 0;
    double render_seconds = 0;
    const auto start = Clock::now();
    for (const auto& entry : fs::directory_iterator(SPECTRACE_SOURCE_DIR "/scenes")) {
        if (entry.path().extension() != ".json") continue;
        const std::string original = read(entry.path().string());
        for (int i = 0; i < 1500; ++i) {
            std::string text = original;
            for (int k = 0, edits = 1 + static_cast<int>(rng() % 3); k < edits; ++k) text = mutate(text, rng);
            auto scene = try_load(text, "fuzz.json", dir + "/failing.json");
            if (!scene) {
                ++refused;
                continue;
            }
            ++loaded;
            // Some of those that load are rendered, small and short, within 15 s in all.
            if (loaded % 4 != 0 || render_seconds > 15) continue;
            scene->film.width = 8;
            scene->film.height = 6;
            scene->render.spp = 1;
            scene->render.max_depth = std::min(scene->render.max_depth, 16);
            scene->render.max_diffuse_depth = std::min(scene->render.max_diffuse_depth, 16);
            scene->spectral.bins = std::min(scene->spectral.bins, 32);
            const auto t = Clock::now();
            try {
                const RenderResult r = render(support::device(), *scene);
                if (r.stats.nonfinite != 0) std::ofstream(dir + "/nonfinite.json", std::ios::binary) << text;
                EXPECT_EQ(r.stats.nonfinite, 0u) << entry.path() << " (input kept in " << dir << "/nonfinite.json)";
                for (float v : r.xyz) ASSERT_TRUE(std::isfinite(v)) << entry.path();
                ++rendered;
            } catch (const InputError&) {
                // a limit of the renderer (a memory estimate) refused it: fine
            }
            render_seconds += std::chrono::duration<double>(Clock::now() - t).count();
        }
    }
    EXPECT_GT(loaded, 500);
    EXPECT_GT(refused, 5000);
    EXPECT_GT(rendered, 50);
    std::printf("fuzz: %d mutants loaded (%d rendered), %d refused, %.1f s\n", loaded, rendered, refused,
                std::chrono::duration<double>(Clock::now() - start).count());
}

TEST(Fuzz, MutatedObjFilesLoadOrAreRefusedWithFileAndPointer) {
    const std::string dir = support::temp_folder("fuzz_obj");
    std::string obj = "# a cube\n";
    for (int i = 0; i < 8; ++i) obj += "v " + std::to_string(i & 1) + " " + std::to_string((i >> 1) & 1) + " " + std::to_string(i >> 2) + "\n";
    for (const char* n : {"vn 1 0 0", "vn 0 1 0", "vn 0 0 1"}) obj += std::string(n) + "\n";
    obj += "f 1//1 2//1 4//1 3//1\nf 5//2 6//2 8//2 7//2\nf 1//3 2//3 6//3 5//3\nf 3 4 8 7\nf -1 -2 -3\nmtllib nothing.mtl\n";
    const std::string scene = R"({"camera": {"position": [3, 3, 3], "look_at": [0, 0, 0]},
        "materials": {"m": {"type": "lambert"}}, "shapes": [{"type": "mesh", "file": "m.obj", "material": "m"}]})";
    std::mt19937 rng(7);
    int loaded = 0, refused = 0;
    for (int i = 0; i < 2000; ++i) {
        std::string text = obj;
        for (int k = 0, edits = 1 + static_cast<int>(rng() % 3); k < edits; ++k) text = mutate(text, rng);
        std::ofstream(dir + "/m.obj", std::ios::binary) << text;
        if (try_load(scene, dir + "/s.json", dir + "/failing.obj")) ++loaded;
        else ++refused;
    }
    EXPECT_GT(loaded, 100);
    EXPECT_GT(refused, 100);
}
