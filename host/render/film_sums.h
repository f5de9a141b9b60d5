// A render's accumulators in double on the host: every lane's sum over the samples, every
// batch's XYZ sum, and how many samples each pixel took in each batch. What a single render
// resolves from (once its device sums are folded), what a shard writes into its film file
// (app/film_file.h) and what a merge adds up, so that every path resolves by one definition.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "render/error_estimate.h"
#include "render/wavelength_lanes.h"

namespace spectrace {

struct FilmSums {
    int width = 0, height = 0, lanes = 0;  // lanes: WavelengthLanes::lanes()
    std::vector<double> lane_sums;         // pixels * lanes, pixel-major (polarised output: then S1, S2, S3 alike)
    std::vector<double> batch_sums;        // ST_BATCHES blocks of pixels * 3 (XYZ), pixel-major
    std::vector<std::int32_t> counts;      // pixels * ST_BATCHES: samples per pixel and batch

    std::size_t pixels() const { return static_cast<std::size_t>(width) * static_cast<std::size_t>(height); }
    // 1, or 4 where lane_sums holds S0..S3 (polarised output).
    int stokes_planes() const {
        const std::size_t plane = pixels() * static_cast<std::size_t>(lanes);
        return plane > 0 ? static_cast<int>(lane_sums.size() / plane) : 1;
    }
    int samples(std::size_t pixel) const;  // over its batches
};

// One Stokes component S1, S2 or S3 of polarised output, as the result's S0 images: each bin's
// and each line's value per pixel (W m^-2 sr^-1 nm^-1 and W m^-2 sr^-1), in the camera's frame.
struct StokesImage {
    std::vector<float> spectral, lines;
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

// S1, S2, S3 of polarised output (planes 1 to planes - 1) into *stokes, each from
// lane_mean(plane, p, l) as resolve_images does S0's; nothing for one plane or a null *stokes.
template <typename LaneMean>
void resolve_stokes(const WavelengthLanes& bins, std::size_t pixels, int planes, LaneMean lane_mean,
                    std::vector<StokesImage>* stokes) {
    if (!stokes) return;
    stokes->assign(static_cast<std::size_t>(std::max(0, planes - 1)), {});
    std::vector<float> unused_xyz;
    for (int k = 1; k < planes; ++k) {
        StokesImage& s = (*stokes)[static_cast<std::size_t>(k - 1)];
        resolve_images(
            bins, pixels, [&](std::size_t p, std::size_t l) { return lane_mean(k, p, l); }, [](std::size_t, int) { return 0.f; },
            s.spectral, s.lines, unused_xyz);
    }
}

// The result's images from the sums, every pixel divided by its own sample count; with polarised
// output (lane_sums of four planes) S1, S2, S3 into `stokes`.
void resolve_sums(const WavelengthLanes& bins, const FilmSums& sums, std::vector<float>& spectral,
                  std::vector<float>& lines, std::vector<float>& xyz, std::vector<StokesImage>* stokes = nullptr);

// The render's error estimate from the sums (render/error_estimate.h).
ErrorEstimate estimate_error(const FilmSums& sums);

}  // namespace spectrace
