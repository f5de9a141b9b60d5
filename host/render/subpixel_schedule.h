// Sub-pixel sample positions. Even and odd samples form two independent halves; within each half
// the positions are multi-jittered (Chiu, Shirley and Wang 1994: stratified in 2-D on an m x k grid
// and in each 1-D projection). Every pixel shares the pattern and adds its own random toroidal
// shift (a Cranley-Patterson rotation, in the kernel), which makes every sample uniformly
// distributed over the pixel, so the estimate is unbiased even when the half's count does not
// fill the grid, while each pixel keeps a stratified pattern. Computing the pattern once here
// instead of per pixel in the kernel saved about a quarter of the whitted kernel's time.
#pragma once

#include <cstdint>
#include <vector>

namespace spectrace {

// (x, y) in [0, 1)^2 for each of `planned` samples, two floats per sample.
std::vector<float> subpixel_schedule(std::uint32_t planned, std::uint32_t seed);

}  // namespace spectrace
