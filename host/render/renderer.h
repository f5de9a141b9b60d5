// Rendering a scene on an OpenCL device: building the specialised kernel, running passes of one
// sample per pixel into two half-image accumulators (even and odd samples), estimating the error
// from the halves as the render goes, and stopping on the first of: the sample count, the time
// budget, the target error.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "device/device_session.h"
#include "render/features.h"
#include "scene/scene.h"
#include "spectral/bins.h"

namespace spectrace {

struct RenderControls {
    int spp = 0;                 // 0: the scene's
    double time_budget_s = -1;   // < 0: the scene's; 0: none
    double target_error = -1;    // < 0: the scene's; 0: none
    bool generic = false;        // build the kernel with every feature
    bool fp64 = false;           // build the kernel in double precision
    int lane_width = 16;         // 16 (float16 lanes) or 1 (scalar: what the benchmarks compare with)
    // Called at each checkpoint with (seconds, samples, estimated relative error or -1).
    std::function<void(double, int, double)> progress;
};

struct ErrorPoint {
    double seconds = 0;
    int samples = 0;
    double relative_error = -1;  // -1 while one half is still empty
};

struct RenderStats {
    std::string device;
    std::string build_options;
    std::vector<std::string> features;
    double build_seconds = 0;
    bool kernel_from_cache = false;
    double render_seconds = 0;
    int samples = 0;                 // per pixel
    std::uint64_t rays = 0;          // camera, shadow and reflection rays
    std::uint64_t nonfinite = 0;     // NaN or Inf lane values dropped (a bug when non-zero)
    std::uint64_t dropped_branches = 0;  // whitted branches lost to a full branch stack
    std::uint64_t lane_splits = 0;   // dispersive interfaces where lanes went their own ways
    int skipped_triangles = 0;       // zero-area triangles removed on load
    double relative_error = -1;      // estimated from the two halves, -1 if unknown
    std::string stop_reason;         // "samples", "time", "error"
    std::vector<ErrorPoint> error_curve;
};

// The result: mean spectral radiance per bin (W m^-2 sr^-1 nm^-1; a line's light spread over its
// bin), pixel-major, `bins` per pixel, and CIE XYZ (Y = 1 for an equal-energy radiance of 1), 3 per
// pixel, computed from the lanes (exact for lines).
struct RenderResult {
    int width = 0, height = 0;
    SpectralBins bins{380, 780, 16};
    std::vector<float> spectral;
    std::vector<float> xyz;
    RenderStats stats;
};

RenderResult render(DeviceSession& device, const Scene& scene, const RenderControls& controls = {});

// The relative error of the mean of two independent half estimates a (n_a samples) and b (n_b),
// XYZ per pixel, as sqrt(mean over pixels and channels of Var / (value^2 + eps)).
double relative_error_from_halves(const std::vector<float>& a_sum, const std::vector<float>& b_sum, int n_a, int n_b);

}  // namespace spectrace
