// What `spectrace render` will do, decided once before anything runs: the scene with the command
// line's overrides, the controls, the render plan (kernels, lanes, stop rules), the memory it
// needs, a shard's sample range and the outputs. `spectrace render` executes it, `spectrace check`
// prints it, `-v` prints its kernel options and a shard's film header is written from it.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "app/commands.h"
#include "app/image_export.h"
#include "render/memory_estimate.h"
#include "render/renderer.h"

namespace spectrace {

// Shard `index` of `count` of a split render of `planned` samples: samples [range[0], range[0] + range[1]).
struct ShardPlan {
    int index = 0, count = 1;
    std::uint32_t planned = 0;
    std::array<std::uint32_t, 2> range{0, 0};
};

struct OutputPlan {
    std::string path;        // the image, or a shard's film
    ExportSettings settings; // for an image
    std::string stats_file;  // "" for none
};

struct RenderJob {
    Scene scene;
    RenderControls controls;
    RenderPlan plan;
    MemoryEstimate memory;
    std::optional<ShardPlan> shard;
    OutputPlan output;
};

// "K/N" -> {K, N} with 0 <= K < N; nullopt for "". Throws InputError.
std::optional<std::array<int, 2>> parse_shard(const std::string& text);

// The scene, the controls and a shard's range planned: the kernels, the stop rules (computed
// once here) and the memory. No outputs (`spectrace check` plans this far).
RenderJob plan_job(Scene scene, RenderControls controls, std::optional<std::array<int, 2>> shard = std::nullopt);

// The job of a render command: the scene loaded with the command line's overrides, planned.
RenderJob plan_render_command(const RenderCommand& cmd);
// Its outputs, checked (format, colour names, writable folders) before any rendering.
OutputPlan plan_outputs(const RenderCommand& cmd, const RenderJob& job, const ColorPipeline& color);

}  // namespace spectrace
