// What the render, merge and check commands print and write about a render: progress lines, the
// summary after it, the statistics file (--stats), the scene's warnings and the plan.
#pragma once

#include <string>

#include "app/render_job.h"
#include "color/color_pipeline.h"
#include "render/renderer.h"

namespace spectrace {

// "1.23 %", or "unknown (needs 2 samples)" for -1.
std::string format_error(double e);

// The scene's warnings, and what the integrator cannot see of its light, on stderr.
void print_warnings(const Scene& scene);

// What `spectrace check` prints: the scene's contents, lanes, features, kernels and memory.
void print_plan(const std::string& path, const RenderJob& job);

// The progress display of a render: a line that updates on a terminal (-q: none; -v: one line
// per checkpoint), or null for none.
ProgressFn progress_display(const RenderCommand& cmd, const StopRules& stop);

// The statistics as JSON, written atomically.
void write_stats(const std::string& path, const RenderResult& r, const std::string& scene, const std::string& output);

// The lines after a render: device, kernel build, render, speed, error, dispersion, meshes.
void print_summary(const RenderResult& result);

}  // namespace spectrace
