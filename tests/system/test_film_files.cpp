// Film files from outside are not trusted (#28): every header field is checked against the others
// and against the file's size before anything is allocated; sample ranges are 64-bit, inside the
// planned samples, apart, and account for every pixel's counts; a merge into an image says which
// planned samples are missing; the digest covers the OBJ files a scene names. Each hostile film
// is a real shard with one header field edited, and must end in exit 2 naming the file and field.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include <sys/stat.h>

#include <nlohmann/json.hpp>

#include "shared/layout.h"
#include "test_support.h"

namespace fs = std::filesystem;

namespace {

const std::string kScene = SPECTRACE_SOURCE_DIR "/scenes/lambert-d65.json";

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Shard k of n of an 8-spp, 2x2 render of lambert-d65, as `name` in `dir`.
std::string shard(const std::string& dir, const std::string& name, int k = 0, int n = 4, const std::string& scene = kScene) {
    const std::string out = dir + "/" + name;
    const auto r = spectrace::support::run_spectrace("render '" + scene + "' --width 2 --height 2 --spp 8 -q --shard " +
                                                     std::to_string(k) + "/" + std::to_string(n) + " -o '" + out + "'");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return out;
}

// A copy of `film` whose header JSON `edit` has changed; the data stays as it was.
std::string edited(const std::string& film, const std::string& name, const std::function<void(nlohmann::json&)>& edit) {
    const std::string bytes = slurp(film);
    const std::size_t first = bytes.find('\n'), second = bytes.find('\n', first + 1);
    nlohmann::json j = nlohmann::json::parse(bytes.substr(first + 1, second - first - 1));
    edit(j);
    const std::string out = fs::path(film).parent_path() / name;
    std::ofstream(out, std::ios::binary) << bytes.substr(0, first + 1) << j.dump() << bytes.substr(second);
    return out;
}

// `spectrace merge FILMS -o image.exr` must refuse with exit 2, naming the first film and `phrase`.
void expect_refused(const std::string& films, const std::string& first, const std::string& phrase, const std::string& dir) {
    const auto r = spectrace::support::run_spectrace("merge " + films + " -o '" + dir + "/out.exr'", "timeout 20");
    EXPECT_EQ(r.exit_code, 2) << phrase << ": " << r.output;
    EXPECT_NE(r.output.find(first), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(phrase), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir + "/out.exr")) << phrase;
}

}  // namespace

TEST(FilmFiles, EditedHeadersAreRefusedNamingTheField) {
    const std::string dir = spectrace::support::temp_folder("film_headers");
    const std::string base = shard(dir, "base.film");
    struct Case {
        const char* name;
        std::function<void(nlohmann::json&)> edit;
        const char* phrase;
    };
    const std::vector<Case> cases = {
        {"bins1", [](nlohmann::json& j) { j["bins"] = 1; }, "active holds"},  // crashed the resolve (heap corruption)
        {"active_huge", [](nlohmann::json& j) { j["active"][3] = 1000000000; }, "active holds 1000000000"},  // SIGSEGV
        {"active_negative", [](nlohmann::json& j) { j["active"][0] = -1; }, "active holds -1"},  // wrote out of bounds
        {"active_17", [](nlohmann::json& j) { j["active"].push_back(16); j["bins"] = 17; }, "lanes is 16, but 17 traced bins"},
        {"lane_width", [](nlohmann::json& j) { j["lane_width"] = 3; }, "lane_width is 3"},
        {"no_ranges", [](nlohmann::json& j) { j["ranges"] = nlohmann::json::array(); }, "ranges is empty"},
        {"range_wraps", [](nlohmann::json& j) { j["ranges"] = {{4294967295u, 2}}; }, "outside the 8 planned"},
        {"range_beyond", [](nlohmann::json& j) { j["ranges"] = {{7, 2}}; }, "outside the 8 planned"},
        {"range_claims_more", [](nlohmann::json& j) { j["ranges"] = {{0, 4}}; }, "took 2 samples, but the ranges hold 4"},
        {"width_fraction", [](nlohmann::json& j) { j["width"] = 2.7; }, "width is 2.7, expected an integer"},
        {"claims_4096", [](nlohmann::json& j) {
             j["width"] = 4096;
             j["height"] = 4096;
             j["data_bytes"] = 4096ull * 4096 * (16 * 8 + ST_BATCHES * 3 * 8 + ST_BATCHES * 4);
         }, "truncated or damaged"},  // allocated gigabytes first
        {"range_nm", [](nlohmann::json& j) { j["min_nm"] = 900; }, "not a wavelength range"},
    };
    for (const Case& c : cases) {
        const std::string film = edited(base, std::string(c.name) + ".film", c.edit);
        expect_refused("'" + film + "'", film, c.phrase, dir);
    }
}

TEST(FilmFiles, SpecialFilesAreRefusedAtOnce) {
    const std::string dir = spectrace::support::temp_folder("film_special");
    const std::string fifo = dir + "/pipe.film";
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    expect_refused("'" + fifo + "'", fifo, "not a regular file", dir);  // hung before
    expect_refused("/dev/zero", "/dev/zero", "not a regular file", dir);  // read gigabytes before
    expect_refused("'" + dir + "'", dir, "is a directory", dir);
}

TEST(FilmFiles, AMergeIntoAnImageSaysWhichSamplesAreMissing) {
    const std::string dir = spectrace::support::temp_folder("film_partial");
    const std::string a = shard(dir, "a.film", 0), b = shard(dir, "b.film", 1), c = shard(dir, "c.film", 2), d = shard(dir, "d.film", 3);
    // Two of four shards: refused (it merged with exit 0 before), or written with --partial and a warning.
    expect_refused("'" + a + "' '" + c + "'", a, "leave samples 2..4, 6..8 of the 8 planned out", dir);
    const auto partial = spectrace::support::run_spectrace("merge '" + a + "' '" + c + "' --partial -o '" + dir + "/p.exr'");
    EXPECT_EQ(partial.exit_code, 0) << partial.output;
    EXPECT_NE(partial.output.find("warning"), std::string::npos) << partial.output;
    // A partial merge into a film is a step of a larger merge, and fine; all four make the image.
    const auto ab = spectrace::support::run_spectrace("merge '" + a + "' '" + b + "' -o '" + dir + "/ab.film'");
    EXPECT_EQ(ab.exit_code, 0) << ab.output;
    const auto all = spectrace::support::run_spectrace("merge '" + dir + "/ab.film' '" + c + "' '" + d + "' -o '" + dir + "/all.exr'");
    EXPECT_EQ(all.exit_code, 0) << all.output;
    // The same shard twice overlaps; --spectral with a film output is refused rather than ignored.
    expect_refused("'" + a + "' '" + a + "'", a, "overlap", dir);
    const auto spectral = spectrace::support::run_spectrace("merge '" + a + "' '" + b + "' --spectral -o '" + dir + "/s.film'");
    EXPECT_EQ(spectral.exit_code, 2) << spectral.output;
    EXPECT_FALSE(fs::exists(dir + "/s.film"));
}

TEST(FilmFiles, TheDigestCoversTheObjFilesASceneNames) {
    // Shards of one scene rendered while its OBJ file changed between them do not belong together.
    const std::string dir = spectrace::support::temp_folder("film_obj");
    std::ofstream(dir + "/tri.obj") << "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nf 1 2 3\n";
    std::ofstream(dir + "/scene.json") << R"({"camera": {"position": [0, 0, 3], "look_at": [0, 0, 0]},
      "materials": {"m": {"type": "lambert"}}, "shapes": [{"type": "mesh", "file": "tri.obj", "material": "m"}],
      "lights": [{"type": "point", "position": [0, 0, 2], "spectrum": {"illuminant": "D65"}}]})";
    const std::string a = shard(dir, "a.film", 0, 2, dir + "/scene.json");
    std::ofstream(dir + "/tri.obj") << "v -1 -1 0\nv 1 -1 0\nv 0 0.5 0\nf 1 2 3\n";
    const std::string b = shard(dir, "b.film", 1, 2, dir + "/scene.json");
    expect_refused("'" + a + "' '" + b + "'", b, "digest", dir);
}
