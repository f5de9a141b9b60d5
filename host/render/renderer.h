// Rendering a scene on an OpenCL device: the kernel plan (render/kernel_plan.h) is built, the
// scene goes to the device (render/device_scene.h), and passes of one sample per pixel run into
// the film's two half-images (render/device_film.h, render/pass_loop.h) until a stop rule fires; the
// halves then resolve into the spectral and XYZ images.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "device/device_session.h"
#include "render/kernel_plan.h"
#include "render/pass_loop.h"
#include "scene/scene.h"
#include "render/film_sums.h"
#include "render/wavelength_lanes.h"

namespace spectrace {

struct RenderControls {
    int spp = 0;                 // 0: the scene's
    double time_budget_s = -1;   // < 0: the scene's; 0: none
    double target_error = -1;    // < 0: the scene's; 0: none
    bool generic = false;        // build the kernel with every feature
    bool fp64 = false;           // build the kernel in double precision
    int lane_width = 16;         // 16 (float16 lanes) or 1 (scalar: what the benchmarks compare with)
    ProgressFn progress;         // called at each checkpoint
    int fold_samples_per_half = kFoldSamplesPerHalf;  // tests fold more often
    bool adaptive = true;        // with a target error, converged pixels stop (camera kernels only)
    bool aov = false;            // also the auxiliary images (render/aov_pass.h)
    // A shard of a split render: its samples start here (render/pass_loop.h), adaptive sampling is
    // off (a merge needs every pixel's samples to be the same set in every shard), and the
    // result keeps its double sums (RenderResult::sums) for a film file.
    std::uint32_t first_sample = 0;
    bool keep_sums = false;
    // Photon merging: a first buffer of this many photons, not sized by a first run (tests make
    // passes overflow it); 0: sized by the first pass's particles.
    std::size_t photon_capacity = 0;
    // Packets' last rays go on alone at this many (Features::rays_alone); tests set 0 to compare.
    int rays_alone = Features::kRaysAlone;

    PlanFlags plan_flags() const { return {generic, fp64, lane_width, rays_alone}; }
};

struct RenderStats {
    std::string device;
    std::string build_options;
    std::vector<std::string> features;
    double build_seconds = 0;
    bool kernel_from_cache = false;
    double render_seconds = 0;
    int samples = 0;                 // per pixel (the most any pixel took)
    double mean_samples = 0;         // per pixel over the image (fewer where adaptive sampling stopped pixels)
    std::uint64_t rays = 0;          // camera, shadow and reflection rays
    std::uint64_t nonfinite = 0;     // NaN or Inf lane values dropped (a bug when non-zero)
    std::uint64_t dropped_branches = 0;  // branches lost to a full branch stack
    std::uint64_t photons = 0;          // photon merging: photons the passes stored
    std::uint64_t dropped_photons = 0;  // ... and dropped for want of room (a bias, reported)
    std::uint64_t visible_points = 0;   // ... camera rays that gathered them
    std::uint64_t lane_splits = 0;   // dispersive interfaces where lanes went their own ways
    std::uint64_t split_rays = 0;    // the single-wavelength rays they went on as (packet lanes, or hero lanes)
    int skipped_triangles = 0;       // zero-area triangles removed on load
    double relative_error = -1;      // estimated over the lit pixels (render/error_estimate.h), -1 if unknown
    double error_p95 = -1;           // the 95th percentile of the per-pixel error
    double lit_fraction = 0;         // of the pixels, that the error is measured over
    std::optional<StopReason> stop_reason;  // none for a result that was not rendered
    std::vector<ErrorPoint> error_curve;
};

// The result, pixel-major: the mean spectral radiance of the continuum per bin (W m^-2 sr^-1
// nm^-1, `bins.count()` per pixel), each emission line's integrated radiance (W m^-2 sr^-1,
// `bins.lines().size()` per pixel), and CIE XYZ (Y = 1 for an equal-energy radiance of 1, 3 per
// pixel), each sample weighted by the CMFs at its own wavelengths (exact for lines, unbiased for
// the continuum at any bin count).
struct RenderResult {
    int width = 0, height = 0;
    WavelengthLanes bins{380, 780, 16};
    std::vector<float> spectral;
    std::vector<float> lines;
    std::vector<float> xyz;
    std::vector<StokesImage> stokes;  // polarised output (RenderSettings::polarised_output): S1, S2, S3
    std::vector<float> aov;  // with RenderControls::aov: ST_AOV_FLOATS per pixel (render/aov_pass.h)
    std::shared_ptr<FilmSums> sums;  // with RenderControls::keep_sums
    RenderStats stats;
};

// The stop rules of a render: the controls where set, else the scene's.
StopRules stop_rules(const Scene& scene, const RenderControls& controls);

// What a render runs, decided once before it starts: the kernels (with the traced lanes) and the
// stop rules.
struct RenderPlan {
    KernelPlan kernels;
    StopRules stop;
};
RenderPlan plan_render(const Scene& scene, const RenderControls& controls);

RenderResult render(DeviceSession& device, const Scene& scene, const RenderControls& controls = {});
// The same with the plan already made (plan_render(scene, controls)).
RenderResult render(DeviceSession& device, const Scene& scene, const RenderPlan& plan, const RenderControls& controls);

}  // namespace spectrace
