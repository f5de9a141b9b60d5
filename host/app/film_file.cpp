#include "app/film_file.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>


#include <OpenImageIO/hash.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "shared/layout.h"
#include "util/checksum.h"
#include "util/errors.h"
#include "util/input_file.h"
#include "util/temporary_file.h"

namespace spectrace {

// The header's JSON: FilmHeader's fields by name (nlohmann's macro; in spectrace's namespace, where the lookup finds it), and the film's size.
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(FilmHeader, version, digest, scene, seed, min_nm, max_nm, bins, lane_width, active, lines,
                                   planned_samples, ranges, seconds)

namespace {

constexpr const char* kMagic = "spectrace film 3\n";
constexpr const char* kOldMagic = "spectrace film 1\n";     // before the data checksum
constexpr const char* kEightBatches = "spectrace film 2\n";  // before two batches
constexpr const char* kTrailer = "end of film\n";

template <typename T>
std::string_view raw_bytes(const std::vector<T>& v) {
    static_assert(std::endian::native == std::endian::little, "film files are little-endian");
    return {reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T)};
}

// The checksum of a film: its header (every field but the checksum, in nlohmann's canonical dump)
// and its data. Any edit to either is damage: a header edited to other lanes would resolve the
// same sums into another image.
std::string film_checksum(nlohmann::json header, const FilmSums& s) {
    header.erase("data_checksum");
    const std::string text = header.dump();
    return checksum64_hex({text, raw_bytes(s.lane_sums), raw_bytes(s.batch_sums), raw_bytes(s.counts)});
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

std::string render_digest(const std::string& input_digest, const std::string& options) {
    OIIO::SHA1 sha(input_digest.data(), input_digest.size());
    sha.append(std::string("\n") + options);
    return sha.digest();
}

void write_film(const std::string& path, const FilmFile& film) {
    const FilmSums& s = film.sums;
    nlohmann::json j = film.header;
    j["width"] = s.width;
    j["height"] = s.height;
    j["lanes"] = s.lanes;
    j["stokes_planes"] = s.stokes_planes();
    j["batches"] = ST_BATCHES;
    j["data_bytes"] = (s.lane_sums.size() + s.batch_sums.size()) * sizeof(double) + s.counts.size() * sizeof(std::int32_t);
    j["data_checksum"] = film_checksum(j, s);
    const std::string head = kMagic + j.dump() + "\n";
    // Straight from the sums: a 1080p, 64-bin film is 1.5 GB, not to be copied once more.
    write_file_atomically(path, {head, raw_bytes(s.lane_sums), raw_bytes(s.batch_sums), raw_bytes(s.counts), kTrailer});
}

namespace {

constexpr std::uintmax_t kMaxFilmBytes = 64ull << 30;  // 64 GiB: a 16k x 16k, 64-lane film is 40

// The header's integer fields must be integers in the JSON (nlohmann would read 32.7 as 32).
void require_integers(const nlohmann::json& j, const std::function<InputError(const std::string&)>& fail) {
    for (const char* key : {"width", "height", "lanes", "batches", "data_bytes", "bins", "lane_width", "planned_samples", "seed"})
        if (!j.at(key).is_number_integer()) throw fail(fmt::format("header: {} is {}, expected an integer", key, j.at(key).dump()));
    if (!j.at("data_checksum").is_string()) throw fail("header: data_checksum is not a checksum");
    for (const auto& a : j.at("active"))
        if (!a.is_number_integer()) throw fail(fmt::format("header: active holds {}, expected bin numbers", a.dump()));
    for (const auto& r : j.at("ranges"))
        if (!r.is_array() || r.size() != 2 || !r[0].is_number_unsigned() || !r[1].is_number_unsigned())
            throw fail(fmt::format("header: ranges holds {}, expected [first sample, count] pairs", r.dump()));
}

// Every field against the others, before anything is allocated from them: the lanes that the
// range, bins, traced bins, lines and lane width make; sample ranges that lie inside the planned
// samples and do not overlap.
void check_header(const FilmFile& f, const std::function<InputError(const std::string&)>& fail) {
    const FilmHeader& h = f.header;
    const FilmSums& s = f.sums;
    if (s.width <= 0 || s.height <= 0 || s.width > 65536 || s.height > 65536)
        throw fail(fmt::format("header: the size {}x{} is outside 1..65536", s.width, s.height));
    if (!(std::isfinite(h.min_nm) && std::isfinite(h.max_nm) && 0 < h.min_nm && h.min_nm < h.max_nm && h.max_nm <= 1e5))
        throw fail(fmt::format("header: the range {}-{} nm is not a wavelength range", h.min_nm, h.max_nm));
    if (h.bins < 1 || h.bins > 1024) throw fail(fmt::format("header: bins is {}, expected 1..1024", h.bins));
    if (h.lane_width != 1 && h.lane_width != 16) throw fail(fmt::format("header: lane_width is {}, expected 1 or 16", h.lane_width));
    for (std::size_t i = 0; i < h.active.size(); ++i)
        if (h.active[i] < 0 || h.active[i] >= h.bins || (i > 0 && h.active[i] <= h.active[i - 1]))
            throw fail(fmt::format("header: active holds {} at {}: expected increasing bins in 0..{}", h.active[i], i, h.bins - 1));
    if (h.lines.size() > 1024) throw fail(fmt::format("header: {} lines, expected at most 1024", h.lines.size()));
    for (double nm : h.lines)
        if (!(nm >= h.min_nm && nm <= h.max_nm)) throw fail(fmt::format("header: the line at {} nm is outside the range", nm));
    const int lanes = f.lanes().lanes();
    if (s.lanes != lanes)
        throw fail(fmt::format("header: lanes is {}, but {} traced bins and {} lines in groups of {} make {}", s.lanes,
                               h.active.size(), h.lines.size(), h.lane_width, lanes));
    if (h.planned_samples < 1) throw fail("header: planned_samples is 0");
    if (h.ranges.empty()) throw fail("header: ranges is empty: the film says it holds no samples");
    for (std::size_t i = 0; i < h.ranges.size(); ++i) {
        const auto& [first, count] = h.ranges[i];
        if (count < 1 || first + count > h.planned_samples)
            throw fail(fmt::format("header: the range of {} samples from {} lies outside the {} planned", count, first,
                                   h.planned_samples));
        for (std::size_t k = 0; k < i; ++k)
            if (first < h.ranges[k][0] + h.ranges[k][1] && h.ranges[k][0] < first + count)
                throw fail(fmt::format("header: the ranges from {} and from {} overlap", first, h.ranges[k][0]));
    }
    if (!(std::isfinite(h.seconds) && h.seconds >= 0)) throw fail("header: seconds is not a duration");
}

// The data against the header: finite sums, and per-pixel counts that the ranges account for (each
// range's samples in every pixel, and at most one more per range, where a time budget cut a pass).
void check_data(const FilmFile& f, const std::function<InputError(const std::string&)>& fail) {
    const FilmSums& s = f.sums;
    for (const double v : s.lane_sums)
        if (!std::isfinite(v)) throw fail("data: a lane sum is not finite");
    for (const double v : s.batch_sums)
        if (!std::isfinite(v)) throw fail("data: a batch sum is not finite");
    std::uint64_t in_ranges = 0;
    for (const auto& r : f.header.ranges) in_ranges += r[1];
    for (std::size_t p = 0; p < s.pixels(); ++p) {
        std::int64_t n = 0;
        for (int b = 0; b < ST_BATCHES; ++b) {
            const std::int32_t c = s.counts[p * ST_BATCHES + static_cast<std::size_t>(b)];
            if (c < 0) throw fail(fmt::format("data: pixel {} has a negative sample count", p));
            n += c;
        }
        if (n < static_cast<std::int64_t>(in_ranges) || n > static_cast<std::int64_t>(in_ranges + f.header.ranges.size()))
            throw fail(fmt::format("data: pixel {} took {} samples, but the ranges hold {}", p, n, in_ranges));
    }
}

}  // namespace

FilmFile read_film(const std::string& path) {
    auto fail = [&](const std::string& what) { return InputError(fmt::format("{}: {}", path, what)); };
    // A regular file of known size only: a FIFO would hang the read, /dev/zero never end.
    const std::uintmax_t file_bytes = check_input_file(path, "film file", kMaxFilmBytes, path + ": ");
    // Read straight into the film's vectors: a merge holds its sum and one part, nothing more.
    std::ifstream in(path, std::ios::binary);
    if (!in) throw fail("cannot open the film file");
    std::string magic, header;
    if (!std::getline(in, magic) || magic + "\n" != kMagic) {
        if (magic + "\n" == kOldMagic)
            throw fail("a film of an older spectrace (format 1, without a data checksum): render its shard again");
        if (magic + "\n" == kEightBatches)
            throw fail("a film of an older spectrace (format 2, with 8 batches where there are now 2): render its shard again");
        throw fail("not a spectrace film file (it does not start with \"spectrace film 3\")");
    }
    if (!std::getline(in, header) || in.eof()) throw fail("truncated: the header line does not end");
    FilmFile f;
    nlohmann::json j;
    int planes = 1;
    try {
        j = nlohmann::json::parse(header);
        require_integers(j, fail);
        f.header = j.get<FilmHeader>();
        f.sums.width = j.at("width");
        f.sums.height = j.at("height");
        f.sums.lanes = j.at("lanes");
        // 1: S0; 4: S0..S3 of polarised output. Absent in films from before it: 1.
        const nlohmann::json given = j.value("stokes_planes", nlohmann::json(1));
        if (!given.is_number_integer() || (given != 1 && given != 4))
            throw fail(fmt::format("header: stokes_planes is {}, expected 1 or 4", given.dump()));
        planes = given.get<int>();
        if (j.at("batches").get<int>() != ST_BATCHES)
            throw fail(fmt::format("header: batches is {}, expected {}", j.at("batches").get<int>(), ST_BATCHES));
    } catch (const nlohmann::json::exception& e) {
        throw fail(fmt::format("header: {}", e.what()));
    }
    check_header(f, fail);
    FilmSums& s = f.sums;
    const std::uintmax_t pixels = s.pixels(), lanes = static_cast<std::uintmax_t>(s.lanes);
    const std::uintmax_t expect = static_cast<std::uintmax_t>(planes) * pixels * lanes * sizeof(double) +
                                  ST_BATCHES * pixels * 3 * sizeof(double) +
                                  pixels * ST_BATCHES * sizeof(std::int32_t);
    if (j.at("data_bytes").get<std::uintmax_t>() != expect)
        throw fail(fmt::format("header: data_bytes is {}, expected {} for {}x{} pixels, {} lanes and {} Stokes planes",
                               j.at("data_bytes").get<std::uintmax_t>(), expect, s.width, s.height, s.lanes, planes));
    // The file must hold what the header claims before anything is allocated for it.
    const std::uintmax_t at = static_cast<std::uintmax_t>(in.tellg());
    if (file_bytes != at + expect + std::strlen(kTrailer))
        throw fail(fmt::format("truncated or damaged: {} bytes, but the header claims {} bytes of data after its {}", file_bytes,
                               expect, at));
    read_raw(in, s.lane_sums, static_cast<std::uintmax_t>(planes) * pixels * lanes);
    read_raw(in, s.batch_sums, ST_BATCHES * pixels * 3);
    read_raw(in, s.counts, pixels * ST_BATCHES);
    std::string trailer(std::strlen(kTrailer), '\0');
    in.read(trailer.data(), static_cast<std::streamsize>(trailer.size()));
    if (!in || trailer != kTrailer || in.peek() != std::char_traits<char>::eof())
        throw fail(fmt::format("truncated or damaged: expected {} bytes of data and the \"end of film\" line", expect));
    check_data(f, fail);
    if (j.at("data_checksum") != film_checksum(j, s))
        throw fail("damaged: the header and data do not match their checksum (data_checksum)");
    return f;
}

std::string missing_samples(const FilmHeader& header) {
    std::vector<std::array<std::uint64_t, 2>> ranges = header.ranges;
    std::sort(ranges.begin(), ranges.end());
    std::string out;
    std::uint64_t next = 0;
    auto gap = [&](std::uint64_t end) {
        if (end > next) out += fmt::format("{}{}..{}", out.empty() ? "" : ", ", next, end);
    };
    for (const auto& r : ranges) {
        gap(r[0]);
        next = std::max(next, r[0] + r[1]);
    }
    gap(header.planned_samples);
    return out;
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
    if (part.sums.stokes_planes() != into.sums.stokes_planes())
        throw refuse("the Stokes planes (polarised output)", std::to_string(part.sums.stokes_planes()),
                     std::to_string(into.sums.stokes_planes()));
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
