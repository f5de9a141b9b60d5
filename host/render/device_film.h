// The accumulators of a render on the device: two half-images of per-lane sums (even samples go
// to half A, odd ones to half B), the XYZ sums of ST_BATCHES independent batches of the samples
// per pixel (sample s in batch s % ST_BATCHES: what the error estimate compares), light
// tracing's splats in 64-bit fixed point (moved into the pass's half and batch after each pass),
// and per-work-item counters. It resolves the final image.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "device/device_session.h"
#include "render/film_sums.h"
#include "render/wavelength_lanes.h"

namespace spectrace {

// The summed per-work-item counters (kernels/shared/layout.h, StCounters).
struct CounterTotals {
    std::uint64_t rays = 0, nonfinite = 0, dropped = 0, splits = 0, split_rays = 0, visible_points = 0;
};

class DeviceFilm {
public:
    // `work_items`: the render kernels' global size (one counter each); `light_program`: the
    // light part's, or null without light tracing; `light_paths`: particles per pass;
    // `wavelength_sets`: the sets of colour weights the camera kernels choose from (StFrame);
    // `stokes_planes`: 1, or 4 for polarised output (S0 then S1, S2, S3, each pixels x lanes).
    DeviceFilm(DeviceSession& device, const WavelengthLanes& bins, std::size_t pixels, std::size_t work_items,
         const cl::Program* light_program, std::uint32_t light_paths, int wavelength_sets, int stokes_planes = 1);

    // Sets the film arguments of a render kernel for sample `sample`: its half, the batches, the
    // splats, the counters.
    void bind(cl::Kernel& kernel, int sample) const;
    // After the light part's pass of sample `sample`: its splats into that sample's half and batch.
    void move_splats(int sample);
    // Zeroes every accumulator and counter.
    void clear();
    // Launches the splat moves once over no pixels (PoCL compiles work-group functions on first launch).
    void warm_up();
    // The batches' XYZ sums: ST_BATCHES blocks of 3 floats per pixel.
    void read_batches(std::vector<float>& out);
    // The lanes' colour weights of each wavelength set for the passes that follow
    // (WavelengthLanes::sampled_xyz_weights); set 0's also convert the light tracer's splats.
    void set_xyz_weights(const std::vector<std::vector<std::array<float, 3>>>& per_set);
    // Which pixels the camera kernels sample (adaptive sampling): 1 byte per pixel, all 1 at first.
    void set_sampling(const std::vector<std::uint8_t>& sampling);
    // Moves the device's float sums (halves and batches) into double sums on the host and zeroes
    // them: a float running
    // sum stops taking small contributions once it holds about 2^19 of them (a contribution below
    // 2^-24 of the sum rounds away), so long renders fold every few thousand samples.
    void fold();
    CounterTotals counters();
    // The mean spectral radiance per bin (`bins.count()` per pixel; bins left out are zero), each
    // line's integrated radiance (`bins.lines().size()` per pixel) and XYZ (3 per pixel: the
    // batches' sums, each sample weighted by its own wavelengths' CMFs) after `samples` samples,
    // or after each pixel's own count where adaptive sampling stopped some (`counts`).
    // Only before any fold (a render that folded resolves from take_sums() by resolve_sums).
    // With polarised output also S1, S2, S3 into `stokes` (resolve_images's layout each).
    void resolve(int samples, const std::vector<int>& counts, std::vector<float>& spectral, std::vector<float>& lines,
                 std::vector<float>& xyz, std::vector<StokesImage>* stokes = nullptr);
    bool folded() const { return !folded_.empty(); }
    // Folds what is left and hands over the double sums (lane_sums, batch_sums and lanes of
    // FilmSums; the caller sets the size and the counts). The film is empty afterwards.
    FilmSums take_sums();

private:
    void launch_splat_moves(std::size_t pixels, int sample);
    int stokes_planes() const { return static_cast<int>(accum_floats_ / plane_floats_); }

    cl::CommandQueue& queue_;
    const WavelengthLanes& bins_;
    std::size_t pixels_, plane_floats_, accum_floats_, work_items_;  // a plane: pixels x lanes
    bool splats_on_;
    cl::Buffer half_a_, half_b_, splats_, counters_, batches_, xyz_rows_, sampling_;
    cl::Kernel move_splats_, splats_to_batch_;
    std::vector<double> folded_;          // both halves' sums per lane, empty until the first fold
    std::vector<double> folded_batches_;  // the batches' XYZ sums, likewise
};

}  // namespace spectrace
