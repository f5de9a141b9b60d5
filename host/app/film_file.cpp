#include "app/film_file.h"

#include <bit>
#include <cstring>
#include <fstream>

#include <OpenImageIO/hash.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "shared/layout.h"
#include "util/errors.h"
#include "util/temporary_file.h"

namespace spectrace {

// The header's JSON: FilmHeader's fields by name (nlohmann's macro; in spectrace's namespace, where the lookup finds it), and the film's size.
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(FilmHeader, version, digest, scene, seed, min_nm, max_nm, bins, lane_width, active, lines,
                                   planned_samples, ranges, seconds)

namespace {

constexpr const char* kMagic = "spectrace film 1\n";
constexpr const char* kTrailer = "end of film\n";

template <typename T>
std::string_view raw_bytes(const std::vector<T>& v) {
    static_assert(std::endian::native == std::endian::little, "film files are little-endian");
    return {reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T)};
}

template <typename T>
void read_raw(std::istream& in, std::vector<T>& v, std::size_t count) {
    v.resize(count);
    in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(count * sizeof(T)));
}

}  // namespace

WavelengthLanes FilmFile::lanes() const {
    return WavelengthLanes(header.min_nm, header.max_nm, header.bins, header.active, header.lane_width, header.lines);
}

void FilmHeader::set_lanes(const WavelengthLanes& l) {
    min_nm = l.min_nm();
    max_nm = l.max_nm();
    bins = l.count();
    lane_width = l.lane_width();
    active = l.active();
    lines = l.lines();
}

std::array<std::uint32_t, 2> shard_range(int k, int n, std::uint32_t samples) {
    const auto at = [&](int i) { return static_cast<std::uint32_t>(static_cast<std::uint64_t>(samples) * static_cast<std::uint64_t>(i) / static_cast<std::uint64_t>(n)); };
    return {at(k), at(k + 1) - at(k)};
}

std::string render_digest(const std::string& scene_bytes, const std::string& options) {
    OIIO::SHA1 sha(scene_bytes.data(), scene_bytes.size());
    sha.append(std::string("\n") + options);
    return sha.digest();
}

void write_film(const std::string& path, const FilmFile& film) {
    const FilmSums& s = film.sums;
    nlohmann::json j = film.header;
    j["width"] = s.width;
    j["height"] = s.height;
    j["lanes"] = s.lanes;
    j["batches"] = ST_BATCHES;
    j["data_bytes"] = (s.lane_sums.size() + s.batch_sums.size()) * sizeof(double) + s.counts.size() * sizeof(std::int32_t);
    const std::string head = kMagic + j.dump() + "\n";
    // Straight from the sums: a 1080p, 64-bin film is 1.5 GB, not to be copied once more.
    write_file_atomically(path, {head, raw_bytes(s.lane_sums), raw_bytes(s.batch_sums), raw_bytes(s.counts), kTrailer});
}

FilmFile read_film(const std::string& path) {
    // Read straight into the film's vectors: a merge holds its sum and one part, nothing more.
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(fmt::format("{}: cannot open the film file", path));
    auto fail = [&](const std::string& what) { return InputError(fmt::format("{}: {}", path, what)); };
    std::string magic, header;
    if (!std::getline(in, magic) || magic + "\n" != kMagic)
        throw fail("not a spectrace film file (it does not start with \"spectrace film 1\")");
    if (!std::getline(in, header) || in.eof()) throw fail("truncated: the header line does not end");
    FilmFile f;
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(header);
        f.header = j.get<FilmHeader>();
        f.sums.width = j.at("width");
        f.sums.height = j.at("height");
        f.sums.lanes = j.at("lanes");
        if (j.at("batches").get<int>() != ST_BATCHES)
            throw fail(fmt::format("header: batches is {}, expected {}", j.at("batches").get<int>(), ST_BATCHES));
    } catch (const nlohmann::json::exception& e) {
        throw fail(fmt::format("header: {}", e.what()));
    }
    FilmSums& s = f.sums;
    if (s.width <= 0 || s.height <= 0 || s.lanes <= 0 || f.header.bins <= 0 || s.width > 65536 || s.height > 65536 || s.lanes > 4096)
        throw fail("header: width, height, lanes or bins out of range");
    const std::size_t pixels = s.pixels(), lanes = static_cast<std::size_t>(s.lanes);
    const std::size_t expect = pixels * lanes * sizeof(double) + ST_BATCHES * pixels * 3 * sizeof(double) +
                               pixels * ST_BATCHES * sizeof(std::int32_t);
    if (j.value("data_bytes", std::size_t{0}) != expect)
        throw fail(fmt::format("header: data_bytes is {}, expected {} for {}x{} pixels and {} lanes",
                               j.value("data_bytes", std::size_t{0}), expect, s.width, s.height, s.lanes));
    read_raw(in, s.lane_sums, pixels * lanes);
    read_raw(in, s.batch_sums, ST_BATCHES * pixels * 3);
    read_raw(in, s.counts, pixels * ST_BATCHES);
    std::string trailer(std::strlen(kTrailer), '\0');
    in.read(trailer.data(), static_cast<std::streamsize>(trailer.size()));
    if (!in || trailer != kTrailer || in.peek() != std::char_traits<char>::eof())
        throw fail(fmt::format("truncated or damaged: expected {} bytes of data and the \"end of film\" line", expect));
    return f;
}

void merge_film(FilmFile& into, const FilmFile& part, const std::string& part_path) {
    const FilmHeader &a = into.header, &b = part.header;
    auto refuse = [&](const std::string& field, const std::string& got, const std::string& expected) {
        return InputError(fmt::format("{}: {} is {}, but the films before it have {}: it does not belong to this render",
                                      part_path, field, got, expected));
    };
    if (b.version != a.version) throw refuse("the spectrace version", b.version, a.version);
    if (b.seed != a.seed) throw refuse("the seed", std::to_string(b.seed), std::to_string(a.seed));
    if (b.digest != a.digest)
        throw refuse("the digest of the scene and options", b.digest + " (" + b.scene + ")", a.digest + " (" + a.scene + ")");
    if (part.sums.width != into.sums.width || part.sums.height != into.sums.height)
        throw refuse("the size", fmt::format("{}x{}", part.sums.width, part.sums.height),
                     fmt::format("{}x{}", into.sums.width, into.sums.height));
    if (part.sums.lanes != into.sums.lanes || b.bins != a.bins || b.active != a.active || b.lines != a.lines)
        throw refuse("the lanes", fmt::format("{} lanes over {} bins", part.sums.lanes, b.bins),
                     fmt::format("{} lanes over {} bins", into.sums.lanes, a.bins));
    if (b.planned_samples != a.planned_samples)
        throw refuse("planned_samples", std::to_string(b.planned_samples), std::to_string(a.planned_samples));
    for (const auto& r : b.ranges)
        for (const auto& q : a.ranges)
            if (r[0] < q[0] + q[1] && q[0] < r[0] + r[1])
                throw InputError(fmt::format("{}: its samples {}..{} overlap samples {}..{} of a film before it", part_path,
                                             r[0], r[0] + r[1], q[0], q[0] + q[1]));
    add_sums(into.sums, part.sums);
    into.header.ranges.insert(into.header.ranges.end(), b.ranges.begin(), b.ranges.end());
    into.header.seconds += b.seconds;
}

}  // namespace spectrace
