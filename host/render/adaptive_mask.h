// Adaptive sampling's state: which pixels still take samples, and how many each had when it
// stopped. With a target error, a pixel whose own estimated error and its 8 neighbours' are at
// most the target stops taking samples (render/pass_loop.cpp decides when to ask).
#pragma once

#include <cstdint>
#include <vector>

namespace spectrace {

class AdaptiveMask {
public:
    AdaptiveMask(int width, int height) : width_(width), height_(height) {}

    // Every pixel's sample count after `samples` whole passes, the pixels below `partial_pixels`
    // with one more (a pass cut short by the time budget); empty when every pixel has `samples`.
    std::vector<int> counts(int samples, std::size_t partial_pixels) const;
    // Stops every sampling pixel whose error and its neighbours' (`per_pixel`) are at most
    // `target`, after `samples` samples. Returns whether any pixel stopped now.
    bool stop_converged(const std::vector<double>& per_pixel, double target, int samples);
    // Whether some pixel still takes samples.
    bool any_sampling() const { return any_left_; }
    // 1 byte per pixel, 1 while it samples (DeviceFilm::set_sampling); empty until a pixel stops.
    const std::vector<std::uint8_t>& sampling() const { return sampling_; }

private:
    double worst_around(const std::vector<double>& per_pixel, int x, int y) const;

    int width_, height_;
    std::vector<std::uint8_t> sampling_;  // empty until the first stop_converged
    std::vector<int> frozen_;             // the counts of the pixels it stopped
    bool any_left_ = true;
};

}  // namespace spectrace
