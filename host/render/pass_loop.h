// The render's passes: one sample per pixel each (every kernel of the plan, then light tracing's
// splats into the pass's half), the error estimate at checkpoints, and the stop rules
// (render/stop_rule.h). How passes are launched is the schedule's (render/pass_schedule.h),
// which pixels still sample the adaptive mask's (render/adaptive_mask.h).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "render/device_scene.h"
#include "render/device_film.h"
#include "render/packed_scene.h"
#include "render/photon_map.h"
#include "render/stop_rule.h"

namespace spectrace {

struct ErrorPoint {
    double seconds = 0;
    int samples = 0;
    double relative_error = -1;  // over the lit pixels (render/error_estimate.h); -1 before 2 samples
    double p95 = -1;             // the 95th percentile of the per-pixel error
    double lit_fraction = 0;
};

// Called at each checkpoint with (seconds, samples, estimated relative error or -1).
using ProgressFn = std::function<void(double, int, double)>;

struct PassOutcome {
    double seconds = 0;
    int samples = 0;
    std::vector<int> counts;  // per pixel, where adaptive sampling stopped some (else empty)
    double mean_samples = 0;  // per pixel, over the image
    StopReason stop_reason = StopReason::Samples;
    std::vector<ErrorPoint> error_curve;
};

// One kernel of the plan, built and bound to the scene and film.
struct PassKernel {
    cl::Kernel kernel;
    bool splats = false;  // light tracing: its splats move into the half after the pass
};

// Samples per half between folds of the float sums into double (DeviceFilm::fold): the float sums
// then hold at most 4096 contributions, so none below 2^-12 of a pixel's mean is lost.
constexpr int kFoldSamplesPerHalf = 4096;

struct PassInputs {
    DeviceSession& device;
    std::vector<PassKernel>& kernels;
    std::size_t global_size = 0;  // work-items of every render kernel
    const DeviceScene& scene;
    const PackedScene& packed;
    const WavelengthLanes& bins;
    DeviceFilm& film;
    std::uint32_t seed = 1;
    bool jitter = true;  // wavelengths jittered in their bins (else bin centres)
    int fold_samples_per_half = kFoldSamplesPerHalf;  // DeviceFilm::fold after this many samples per half
    // With a target error and camera kernels only: a pixel whose own error and its neighbours'
    // are at most the target stops taking samples (from kMinSamplesForAdaptive samples on, at
    // multiples of ST_BATCHES so that its batches keep equal counts).
    bool adaptive = false;
    // The render's samples are first_sample, first_sample + 1, ...: a shard of a split render
    // (app/film_file.h) starts where the shards before it end.
    std::uint32_t first_sample = 0;
    // Photon merging: the pass's grid, built after the light part's kernel (which comes first),
    // and whether a first run of the first pass's particles sizes its buffer.
    PhotonMap* photons = nullptr;
    bool size_photons = true;
};

constexpr int kMinSamplesForAdaptive = 16;

// Whether the passes go in slices at offsets (camera kernels under a time budget): the warm-up
// then launches at an offset too, since PoCL compiles a variant for it.
bool launches_in_slices(const std::vector<PassKernel>& kernels, const StopRules& stop);

PassOutcome run_passes(PassInputs& in, const StopRules& stop, const ProgressFn& progress);

}  // namespace spectrace
