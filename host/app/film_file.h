// Film files: a shard's accumulators (render/film_sums.h) at full precision, with what they
// belong to, so that shards rendered anywhere merge exactly (`spectrace render --shard K/N -o
// part.film`, `spectrace merge part-*.film -o image.exr`). A merged film merges again.
//
// Layout: the line "spectrace film 3", a line of JSON (the header below, the size, lanes and
// stokes_planes of the sums, the byte count of the data and its 64-bit checksum), the data (lane
// sums, S0 and with polarised output S1..S3 after it, and batch sums as little-endian doubles,
// then the per-pixel batch counts as int32) and the line "end of film". Anything else is refused
// (formats 1 and 2, older, with a word that they are).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "render/film_sums.h"
#include "render/wavelength_lanes.h"

namespace spectrace {

struct FilmHeader {
    std::string version;  // spectrace's
    std::string digest;   // SHA-1 of the scene file and every option that changes the image
    std::string scene;    // the scene file, for messages
    std::uint32_t seed = 0;
    // The lanes: WavelengthLanes' range, bins, traced bins, lines and lane width.
    double min_nm = 0, max_nm = 0;
    int bins = 0, lane_width = 16;
    std::vector<int> active;
    std::vector<double> lines;
    std::uint64_t planned_samples = 0;                    // of the whole split render
    std::vector<std::array<std::uint64_t, 2>> ranges;     // [first sample, samples taken] of each shard in it
    double seconds = 0;                                   // render time, summed over the shards

    void set_lanes(const WavelengthLanes& lanes);  // the lane fields above
};

struct FilmFile {
    FilmHeader header;
    FilmSums sums;
    WavelengthLanes lanes() const;
};

// The sample range of shard k of n of a render of `samples` samples: [first, first + count).
// Contiguous, so each shard's samples in each batch are a contiguous run of that batch's
// Owen-scrambled Sobol sequence: stratified whenever samples / n is a multiple of 8 times a power
// of two (the run is then an aligned block, itself a net); unbiased for any split.
std::array<std::uint32_t, 2> shard_range(int k, int n, std::uint32_t samples);

// The digest of a render's inputs: the scene's input digest (Scene::input_digest: its file's and its
// OBJ files' bytes as loaded) and the options that change the image.
std::string render_digest(const std::string& input_digest, const std::string& options);

void write_film(const std::string& path, const FilmFile& film);  // atomically (util/temporary_file.h)
// Throws InputError naming the file and what is wrong: not a regular file, not a film, a header
// field out of range or inconsistent with the others (lanes, bins, traced bins, lines, sample
// ranges inside the planned samples and apart), a size the file does not have (checked before
// anything is allocated), non-finite sums, or per-pixel counts that the ranges do not account for.
FilmFile read_film(const std::string& path);
// The planned samples that the film's ranges leave out, as "first..end" runs ("" when none).
std::string missing_samples(const FilmHeader& header);
// Adds `part` (read from part_path) to `into`. Throws InputError naming part_path and the field
// when they do not belong together: another version, scene or options (digest), film size or
// lanes, or a sample range that overlaps one already in `into`.
void merge_film(FilmFile& into, const FilmFile& part, const std::string& part_path);

}  // namespace spectrace
