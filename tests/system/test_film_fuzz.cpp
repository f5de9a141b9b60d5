// Mutation fuzzing of film files (#28): a real shard's header fields set to values of every kind,
// its bytes flipped, cut or extended, a few thousand times with a fixed seed. Each case must be
// read into a film whose image is the shard's own, bit for bit (a mutation that changed nothing),
// or be refused with an InputError that names the file; never a crash, a hang, another exception
// or a wrong image.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <random>

#include <nlohmann/json.hpp>

#include "app/film_file.h"
#include "test_support.h"
#include "util/errors.h"

using namespace spectrace;

namespace {

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A value of a random kind for a header field.
nlohmann::json random_value(std::mt19937& rng, const nlohmann::json& was) {
    std::uniform_int_distribution<int> kind(0, 11);
    switch (kind(rng)) {
    case 0: return -1;
    case 1: return 0;
    case 2: return 4294967295u;
    case 3: return 1e300;
    case 4: return 2.5;
    case 5: return "x";
    case 6: return nullptr;
    case 7: return nlohmann::json::array();
    case 8: return nlohmann::json::array({nlohmann::json::array({0, 1}), nlohmann::json::array({0, 1})});
    case 9: return was.is_number_integer() ? nlohmann::json(was.get<std::int64_t>() + 1) : was;
    case 10: return was.is_array() && !was.empty() ? nlohmann::json(was[0]) : nlohmann::json(16);
    default: return std::uniform_int_distribution<int>(-100, 100000)(rng);
    }
}

// One mutation of the film's bytes.
std::string mutate(const std::string& film, std::mt19937& rng) {
    const std::size_t first = film.find('\n'), second = film.find('\n', first + 1);
    std::uniform_int_distribution<int> what(0, 5);
    switch (what(rng)) {
    case 0:
    case 1: {  // a header field set to another value, or removed
        nlohmann::json j = nlohmann::json::parse(film.substr(first + 1, second - first - 1));
        std::vector<std::string> keys;
        for (const auto& item : j.items()) keys.push_back(item.key());
        const std::string key = keys[std::uniform_int_distribution<std::size_t>(0, keys.size() - 1)(rng)];
        if (std::uniform_int_distribution<int>(0, 9)(rng) == 0) j.erase(key);
        else if (j[key].is_array() && !j[key].empty() && std::uniform_int_distribution<int>(0, 1)(rng))
            j[key][std::uniform_int_distribution<std::size_t>(0, j[key].size() - 1)(rng)] = random_value(rng, j[key][0]);
        else j[key] = random_value(rng, j[key]);
        return film.substr(0, first + 1) + j.dump() + film.substr(second);
    }
    case 2: {  // bytes flipped anywhere
        std::string s = film;
        for (int k = std::uniform_int_distribution<int>(1, 8)(rng); k > 0; --k)
            s[std::uniform_int_distribution<std::size_t>(0, s.size() - 1)(rng)] ^= static_cast<char>(1 << (rng() % 8));
        return s;
    }
    case 3:  // cut short
        return film.substr(0, std::uniform_int_distribution<std::size_t>(0, film.size() - 1)(rng));
    case 4:  // extended
        return film + std::string(std::uniform_int_distribution<std::size_t>(1, 64)(rng), '\0');
    default: {  // the data's bytes flipped (sums and counts)
        std::string s = film;
        const std::size_t at = std::uniform_int_distribution<std::size_t>(second + 1, s.size() - 13)(rng);
        s[at] = static_cast<char>(rng());
        return s;
    }
    }
}

}  // namespace

TEST(FilmFuzz, MutatedShardsAreReadWholeOrRefusedNamingTheFile) {
    const std::string dir = support::temp_folder("film_fuzz");
    const auto r = support::run_spectrace(std::string("render '") + SPECTRACE_SOURCE_DIR +
                                          "/scenes/laser-prism.json' --width 3 --height 2 --spp 8 -q --shard 1/2 -o '" + dir +
                                          "/base.film'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string base = slurp(dir + "/base.film"), path = dir + "/case.film";
    const FilmFile original = read_film(dir + "/base.film");
    std::vector<float> want_spectral, want_lines, want_xyz;
    resolve_sums(original.lanes(), original.sums, want_spectral, want_lines, want_xyz);
    std::mt19937 rng(28);
    int loaded = 0, refused = 0;
    for (int i = 0; i < 3000; ++i) {
        std::ofstream(path, std::ios::binary | std::ios::trunc) << mutate(base, rng);
        try {
            const FilmFile f = read_film(path);
            std::vector<float> spectral, lines, xyz;
            resolve_sums(f.lanes(), f.sums, spectral, lines, xyz);
            ASSERT_EQ(xyz, want_xyz) << "case " << i << ": loaded with another image";
            ASSERT_EQ(spectral, want_spectral) << "case " << i;
            ASSERT_EQ(lines, want_lines) << "case " << i;
            ++loaded;
        } catch (const InputError& e) {
            ASSERT_EQ(std::string(e.what()).rfind(path, 0), 0u) << "case " << i << ": " << e.what();
            ++refused;
        }
    }
    RecordProperty("loaded", loaded);
    RecordProperty("refused", refused);
    EXPECT_GT(refused, 2900);
}
