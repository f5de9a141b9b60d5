#include "render/film_sums.h"

#include <algorithm>
#include <stdexcept>

#include "shared/layout.h"

namespace spectrace {

int FilmSums::samples(std::size_t pixel) const {
    int n = 0;
    for (int b = 0; b < ST_BATCHES; ++b) n += counts[pixel * ST_BATCHES + static_cast<std::size_t>(b)];
    return n;
}

void add_sums(FilmSums& into, const FilmSums& part) {
    if (into.lane_sums.size() != part.lane_sums.size() || into.batch_sums.size() != part.batch_sums.size() ||
        into.counts.size() != part.counts.size())
        throw std::logic_error("add_sums: films of different shapes");
    for (std::size_t i = 0; i < into.lane_sums.size(); ++i) into.lane_sums[i] += part.lane_sums[i];
    for (std::size_t i = 0; i < into.batch_sums.size(); ++i) into.batch_sums[i] += part.batch_sums[i];
    for (std::size_t i = 0; i < into.counts.size(); ++i) into.counts[i] += part.counts[i];
}

void resolve_sums(const WavelengthLanes& bins, const FilmSums& sums, std::vector<float>& spectral,
                  std::vector<float>& lines, std::vector<float>& xyz, std::vector<StokesImage>* stokes) {
    const std::size_t pixels = sums.pixels(), lanes = static_cast<std::size_t>(sums.lanes);
    const std::size_t plane = pixels * lanes;  // stokes_planes() of them
    std::vector<int> n(pixels);
    for (std::size_t p = 0; p < pixels; ++p) n[p] = std::max(1, sums.samples(p));
    // Plane k's (S0, or S1..S3 with polarised output) mean of lane l at pixel p.
    auto mean = [&](int k, std::size_t p, std::size_t l) {
        return static_cast<float>(sums.lane_sums[static_cast<std::size_t>(k) * plane + p * lanes + l] / n[p]);
    };
    resolve_images(
        bins, pixels, [&](std::size_t p, std::size_t l) { return mean(0, p, l); },
        [&](std::size_t p, int c) {
            double sum = 0;
            for (int b = 0; b < ST_BATCHES; ++b) sum += sums.batch_sums[(static_cast<std::size_t>(b) * pixels + p) * 3 + static_cast<std::size_t>(c)];
            return static_cast<float>(sum / n[p]);
        },
        spectral, lines, xyz);
    resolve_stokes(bins, pixels, sums.stokes_planes(), mean, stokes);
}

ErrorEstimate estimate_error(const FilmSums& sums) {
    const std::vector<float> batches(sums.batch_sums.begin(), sums.batch_sums.end());
    return estimate_error(batches, sums.width, sums.height, [&](std::size_t p, int* count) {
        for (int b = 0; b < ST_BATCHES; ++b) count[b] = sums.counts[p * ST_BATCHES + static_cast<std::size_t>(b)];
    });
}

}  // namespace spectrace
