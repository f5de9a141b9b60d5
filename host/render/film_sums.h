// A render's accumulators in double on the host: every lane's sum over the samples, every
// batch's XYZ sum, and how many samples each pixel took in each batch. What a single render
// resolves from (once its device sums are folded), what a shard writes into its film file
// (app/film_file.h) and what a merge adds up, so that every path resolves by one definition.
#pragma once

#include <cstdint>
#include <vector>

#include "render/error_estimate.h"
#include "render/wavelength_lanes.h"

namespace spectrace {

struct FilmSums {
    int width = 0, height = 0, lanes = 0;  // lanes: WavelengthLanes::lanes()
    std::vector<double> lane_sums;         // pixels * lanes, pixel-major
    std::vector<double> batch_sums;        // ST_BATCHES blocks of pixels * 3 (XYZ), pixel-major
    std::vector<std::int32_t> counts;      // pixels * ST_BATCHES: samples per pixel and batch

    std::size_t pixels() const { return static_cast<std::size_t>(width) * static_cast<std::size_t>(height); }
    int samples(std::size_t pixel) const;  // over its batches
};

// Adds `part` to `into` element by element (the shapes must agree: the caller checks).
void add_sums(FilmSums& into, const FilmSums& part);

// The result's images, pixel by pixel: each bin's mean (bins left out zero) and each line's
// radiance from lane_mean(p, l), XYZ from xyz(p, c). The one layout both resolves below write.
template <typename LaneMean, typename Xyz>
void resolve_images(const WavelengthLanes& bins, std::size_t pixels, LaneMean lane_mean, Xyz xyz_of,
                    std::vector<float>& spectral, std::vector<float>& lines, std::vector<float>& xyz) {
    const std::size_t nb = static_cast<std::size_t>(bins.count()), nl = bins.lines().size(), first_line = bins.active().size();
    spectral.assign(pixels * nb, 0.f);
    lines.assign(pixels * nl, 0.f);
    xyz.assign(pixels * 3, 0.f);
    for (std::size_t p = 0; p < pixels; ++p) {
        for (int l = 0; l < bins.used_lanes(); ++l) {
            const float v = lane_mean(p, static_cast<std::size_t>(l));
            if (bins.is_line_lane(l)) lines[p * nl + static_cast<std::size_t>(l) - first_line] = v;
            else spectral[p * nb + static_cast<std::size_t>(bins.lane_bin(l))] = v;
        }
        for (int c = 0; c < 3; ++c) xyz[p * 3 + static_cast<std::size_t>(c)] = xyz_of(p, c);
    }
}

// The result's images from the sums, every pixel divided by its own sample count.
void resolve_sums(const WavelengthLanes& bins, const FilmSums& sums, std::vector<float>& spectral,
                  std::vector<float>& lines, std::vector<float>& xyz);

// The render's error estimate from the sums (render/error_estimate.h).
ErrorEstimate estimate_error(const FilmSums& sums);

}  // namespace spectrace
