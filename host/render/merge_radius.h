// Photon merging's radius schedule, in pixels' footprints (Knaus & Zwicker 2011, "Progressive
// photon mapping: a probabilistic approach"): pass i (1, 2, ...) gathers within r_i, where
// r_{i+1}^2 = r_i^2 (i + alpha) / (i + 1). Each pass's estimate stands alone, so the passes are
// independent (the error estimate's batches stay valid) and their mean is consistent: its variance
// and its bias both go to zero, the bias as r_i^2 ~ i^(alpha - 1).
#pragma once

#include <cstdint>

namespace spectrace {

constexpr double kMergeAlpha = 2.0 / 3.0;

// r_i for the pass of global sample index `sample` (i = sample + 1), from r_1 = `initial`.
double merge_radius(double initial, std::uint64_t sample);

// The passes after which the radius is at most `target` (1 where `initial` already is): a target
// error cannot stop a render before, so that it never stops on a blurred answer.
int passes_until_merge_radius(double initial, double target);

}  // namespace spectrace
