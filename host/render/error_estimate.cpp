#include "render/error_estimate.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "render/progressive_sequence.h"
#include "shared/layout.h"

namespace spectrace {

namespace {

// The mean over each pixel's 3x3 window (fewer pixels at the edges), per channel of `channels`;
// without `self` the pixel itself is left out (but for a one-pixel image).
std::vector<double> window_mean(const std::vector<double>& v, int width, int height, int channels, bool self) {
    std::vector<double> out(v.size(), 0.0);
    const auto k = static_cast<std::size_t>(channels);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            double sum[3] = {0, 0, 0};
            int n = 0;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int u = x + dx, w = y + dy;
                    if ((dx == 0 && dy == 0 && !self && width * height > 1) || u < 0 || w < 0 || u >= width || w >= height)
                        continue;
                    for (std::size_t c = 0; c < k; ++c) sum[c] += v[(static_cast<std::size_t>(w) * width + u) * k + c];
                    ++n;
                }
            for (std::size_t c = 0; c < k; ++c) out[(static_cast<std::size_t>(y) * width + x) * k + c] = sum[c] / n;
        }
    return out;
}

// The mean of each pixel's 8 neighbours, per XYZ channel: the pixel itself is left out, so that
// its own noise (a firefly) is not in its denominator.
std::vector<double> neighbourhood_mean(const std::vector<double>& v, int width, int height) {
    return window_mean(v, width, height, 3, false);
}

double percentile(std::vector<double> v, double q) {
    if (v.empty()) return 0;
    const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
    return v[k];
}

// The figure from per-pixel variances of the mean and the image the denominators come from.
ErrorEstimate summarise(const std::vector<double>& variance, const std::vector<double>& image, int width, int height,
                        std::vector<double>* per_pixel = nullptr) {
    ErrorEstimate e;
    const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    const std::vector<double> f = neighbourhood_mean(image, width, height);
    std::vector<double> luminance(pixels);
    for (std::size_t p = 0; p < pixels; ++p) luminance[p] = f[p * 3 + 1];
    double image_mean = 0;
    for (double y : luminance) image_mean += y / static_cast<double>(pixels);
    const double threshold = 0.01 * image_mean;
    std::vector<bool> lit(pixels);
    double mean[3] = {0, 0, 0};
    std::size_t count = 0;
    for (std::size_t p = 0; p < pixels; ++p) {
        lit[p] = threshold > 0 && luminance[p] > threshold;
        if (!lit[p]) continue;
        ++count;
        for (int c = 0; c < 3; ++c) mean[c] += std::abs(f[p * 3 + c]);
    }
    e.lit_fraction = pixels ? static_cast<double>(count) / static_cast<double>(pixels) : 0.0;
    if (count == 0) {  // a black image: nothing to be wrong about
        e.relative = e.p95 = 0;
        if (per_pixel) per_pixel->assign(pixels, 0.0);
        return e;
    }
    std::vector<double> r, own(per_pixel ? pixels : 0);
    r.reserve(count);
    for (std::size_t p = 0; p < pixels; ++p) {
        if (!lit[p] && !per_pixel) continue;
        double sum = 0;
        for (int c = 0; c < 3; ++c) {
            const double floor = 0.1 * mean[c] / static_cast<double>(count);
            const double denom = f[p * 3 + c] * f[p * 3 + c] + floor * floor;
            sum += denom > 0 ? variance[p * 3 + c] / denom : 0.0;
        }
        if (per_pixel) own[p] = sum / 3;
        if (lit[p]) r.push_back(sum / 3);
    }
    // Per pixel (adaptive sampling): pooled over the pixel and its 8 neighbours, since two
    // batches give each pixel's own variance one degree of freedom.
    if (per_pixel) {
        *per_pixel = window_mean(own, width, height, 1, true);
        for (double& v : *per_pixel) v = std::sqrt(v);
    }
    double total = 0;
    for (double x : r) total += x;
    e.relative = std::sqrt(total / static_cast<double>(r.size()));
    e.p95 = std::sqrt(percentile(r, 0.95));
    return e;
}

}  // namespace

ErrorEstimate estimate_error(const std::vector<float>& batches, int samples, int width, int height,
                             const std::vector<int>& counts, std::vector<double>* per_pixel, std::uint32_t first_sample) {
    if (std::min(samples, ST_BATCHES) < 2 || batches.empty()) return {};
    return estimate_error(batches, width, height, [&](std::size_t p, int* count) {
        const int n = counts.empty() ? samples : counts[p];
        for (int b = 0; b < ST_BATCHES; ++b) count[b] = samples_in_batch(first_sample, n, b);
    }, per_pixel);
}

ErrorEstimate estimate_error(const std::vector<float>& batches, int width, int height,
                             const std::function<void(std::size_t, int*)>& batch_counts, std::vector<double>* per_pixel) {
    if (batches.empty()) return {};
    const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    std::vector<double> mean(pixels * 3), variance(pixels * 3);
    int most_batches = 0;
    for (std::size_t p = 0; p < pixels; ++p) {
        int count[ST_BATCHES];
        batch_counts(p, count);
        int n = 0, used = 0;
        for (int b = 0; b < ST_BATCHES; ++b) {
            n += count[b];
            used += count[b] > 0;
        }
        most_batches = std::max(most_batches, used);
        for (std::size_t c = 0; c < 3; ++c) {
            const std::size_t i = p * 3 + c;
            double total = 0;
            for (int b = 0; b < ST_BATCHES; ++b)
                if (count[b] > 0) total += batches[static_cast<std::size_t>(b) * pixels * 3 + i];
            const double m = n > 0 ? total / n : 0.0;
            // The per-sample variance from the batch means, each weighted by its count, over the
            // batches' degrees of freedom; the variance of the mean of all n samples is that over n.
            double ss = 0;
            for (int b = 0; b < ST_BATCHES; ++b) {
                if (count[b] == 0) continue;
                const double d = batches[static_cast<std::size_t>(b) * pixels * 3 + i] / count[b] - m;
                ss += count[b] * d * d;
            }
            mean[i] = m;
            variance[i] = used > 1 ? ss / (used - 1) / n : 0.0;
        }
    }
    if (most_batches < 2) return {};
    return summarise(variance, mean, width, height, per_pixel);
}

ErrorEstimate error_against(const std::vector<float>& xyz, const std::vector<float>& reference, int width, int height) {
    std::vector<double> variance(xyz.size()), image(reference.begin(), reference.end());
    for (std::size_t i = 0; i < xyz.size(); ++i) {
        const double d = static_cast<double>(xyz[i]) - reference[i];
        variance[i] = d * d;
    }
    return summarise(variance, image, width, height);
}

}  // namespace spectrace
