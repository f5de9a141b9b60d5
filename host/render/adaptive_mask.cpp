#include "render/adaptive_mask.h"

#include <algorithm>

namespace spectrace {

std::vector<int> AdaptiveMask::counts(int samples, std::size_t partial_pixels) const {
    if (sampling_.empty() && partial_pixels == 0) return {};
    const std::size_t pixels = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
    std::vector<int> out(pixels);
    for (std::size_t p = 0; p < pixels; ++p) {
        const bool samples_here = sampling_.empty() || sampling_[p];
        out[p] = samples_here ? samples + (p < partial_pixels ? 1 : 0) : frozen_[p];
    }
    return out;
}

double AdaptiveMask::worst_around(const std::vector<double>& per_pixel, int x, int y) const {
    double worst = 0;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            const int u = x + dx, v = y + dy;
            if (u >= 0 && v >= 0 && u < width_ && v < height_)
                worst = std::max(worst, per_pixel[static_cast<std::size_t>(v) * width_ + u]);
        }
    return worst;
}

bool AdaptiveMask::stop_converged(const std::vector<double>& per_pixel, double target, int samples) {
    if (sampling_.empty()) {
        const std::size_t pixels = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
        sampling_.assign(pixels, 1);
        frozen_.assign(pixels, 0);
    }
    bool changed = false;
    any_left_ = false;
    for (int y = 0; y < height_; ++y)
        for (int x = 0; x < width_; ++x) {
            const std::size_t p = static_cast<std::size_t>(y) * width_ + x;
            if (!sampling_[p]) continue;
            if (worst_around(per_pixel, x, y) <= target) {
                sampling_[p] = 0;
                frozen_[p] = samples;
                changed = true;
            } else {
                any_left_ = true;
            }
        }
    return changed;
}

}  // namespace spectrace
