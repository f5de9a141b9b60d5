// The accumulators of a render on the device: two half-images of per-lane sums (even samples go
// to half A, odd ones to half B: two independent estimates for the error), light tracing's
// splats in 64-bit fixed point (moved into the pass's half after each pass), and per-work-item
// counters. It reduces the halves to XYZ for the error estimate and resolves the final image.
#pragma once

#include <cstdint>
#include <vector>

#include "device/device_session.h"
#include "render/wavelength_lanes.h"

namespace spectrace {

// The summed per-work-item counters (kernels/shared/layout.h, StCounters).
struct CounterTotals {
    std::uint64_t rays = 0, nonfinite = 0, dropped = 0, splits = 0, split_rays = 0;
};

class DeviceFilm {
public:
    // `work_items`: the render kernels' global size (one counter each); `program`: any built
    // render program (they all hold the reduction kernel); `light_program`: the light part's, or
    // null without light tracing; `light_paths`: particles per pass.
    DeviceFilm(DeviceSession& device, const WavelengthLanes& bins, std::size_t pixels, std::size_t work_items,
         const cl::Program& program, const cl::Program* light_program, std::uint32_t light_paths);

    // Sets the film arguments of a render kernel for sample `sample`: its half, the splats, the counters.
    void bind(cl::Kernel& kernel, int sample) const;
    // After the light part's pass of sample `sample`: its splats into that sample's half.
    void move_splats(int sample);
    // Zeroes every accumulator and counter.
    void clear();
    // Launches the reduction once over no pixels (PoCL compiles work-group functions on first launch).
    void warm_up();
    // The two halves' XYZ sums per pixel, 3 floats per pixel each (folded sums included).
    void xyz_halves(std::vector<float>& a, std::vector<float>& b);
    // Moves the device's float sums into double sums on the host and zeroes them: a float running
    // sum stops taking small contributions once it holds about 2^19 of them (a contribution below
    // 2^-24 of the sum rounds away), so long renders fold every few thousand samples.
    void fold();
    CounterTotals counters();
    // The mean spectral radiance per bin (`bins.count()` per pixel; bins left out are zero; a
    // line's light spread over its bin) and XYZ (3 per pixel) after `samples` samples.
    void resolve(int samples, std::vector<float>& spectral, std::vector<float>& xyz);

private:
    void run_reduce(std::size_t pixels);

    cl::CommandQueue& queue_;
    const WavelengthLanes& bins_;
    std::size_t pixels_, accum_floats_, work_items_;
    bool splats_on_;
    cl::Buffer half_a_, half_b_, splats_, counters_, xyz_weights_, xyz_halves_;
    cl::Kernel reduce_, move_splats_;
    std::vector<float> halves_;  // read-back of the reduction
    std::vector<double> folded_a_, folded_b_;  // per lane, empty until the first fold
    std::vector<double> folded_xyz_;           // their XYZ sums, 6 per pixel (half A, then B)
};

}  // namespace spectrace
