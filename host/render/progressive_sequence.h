// Progressive sample positions: every prefix of a render's samples is stratified, whatever count
// it stops at, and nothing is computed ahead for a planned count. Samples are dealt round-robin
// to kBatches independent batches (sample s to batch s % kBatches, as its (s / kBatches)-th
// sample): the error estimate compares the batches (render/error_estimate.h), so each batch is
// a stratified set of its own, independent of the others. Within a batch the positions are an
// Owen-scrambled Sobol sequence (dimensions 0 and 1; Burley 2020, "Practical hash-based Owen
// scrambling", with the index shuffled the same way): its first 2^k points are a (0, k, 2)-net,
// one point in every elementary interval of area 2^-k, and every point is uniform on its own, so
// the estimate is unbiased at any count. Each bin's wavelength takes a 1-D sequence of its own
// (the same construction in one dimension), so leaving a bin out changes no other bin.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "render/wavelength_lanes.h"
#include "shared/layout.h"

namespace spectrace {

constexpr int kBatches = ST_BATCHES;

// Point `index` of the 1-D and 2-D Owen-scrambled Sobol sequences with scramble `seed`, in [0, 1).
double scrambled_sobol_1d(std::uint32_t index, std::uint32_t seed);
std::array<double, 2> scrambled_sobol_2d(std::uint32_t index, std::uint32_t seed);

// How many of the samples first, first + 1, ..., first + n - 1 fall in batch b (s % kBatches).
int samples_in_batch(std::uint32_t first, int n, int b);

// The sub-pixel position (x, y) in [0, 1)^2 of sample `sample`, shared by every pixel (each
// pixel adds its own random toroidal shift per batch in the kernel, kernels/camera.cl).
std::array<float, 2> subpixel_position(std::uint32_t sample, std::uint32_t seed);

// The wavelength of every lane of `lanes` for sample `sample` (lanes.lanes() values): a bin's
// lane at its stratified position in the bin (warped through the sampling density, if any), or
// the bin centre without jitter; line lanes on their lines; padding lanes at the last bin's centre.
std::vector<float> sample_wavelengths(const WavelengthLanes& lanes, std::uint32_t sample, std::uint32_t seed, bool jitter);

// The scramble seed of wavelength set `set` (StFrame.wavelength_sets): set 0 keeps the render's.
std::uint32_t wavelength_set_seed(std::uint32_t seed, int set);

}  // namespace spectrace
