// `spectrace render`: plan the job (app/render_job.h), render it, write what it made, report.
#include <unistd.h>

#include <fmt/format.h>

#include "app/commands.h"
#include "app/film_file.h"
#include "app/render_job.h"
#include "app/render_report.h"
#include "render/interrupt.h"
#include "util/errors.h"

namespace spectrace {

namespace {

DeviceMemory device_memory(DeviceSession& device) {
    const cl::Device& dev = device.entry().device;
    return {static_cast<double>(dev.getInfo<CL_DEVICE_GLOBAL_MEM_SIZE>()),
            static_cast<double>(dev.getInfo<CL_DEVICE_MAX_MEM_ALLOC_SIZE>()),
            (dev.getInfo<CL_DEVICE_TYPE>() & CL_DEVICE_TYPE_CPU) != 0};
}

// The options beside the scene file that change a render's image: what a film's digest covers.
std::string image_options(const RenderCommand& cmd, const Scene& scene) {
    return fmt::format("spectrace {}; bins {}; size {}x{}; integrator {}; dispersion {}; polarisation {}; seed {}; "
                       "generic {}; fp64 {}{}",
                       SPECTRACE_VERSION, scene.spectral.bins, scene.film.width, scene.film.height,
                       static_cast<int>(scene.render.integrator), static_cast<int>(scene.render.dispersion),
                       static_cast<int>(scene.render.polarisation), scene.render.seed, cmd.generic, cmd.fp64,
                       scene.render.polarised_output ? "; polarised output" : "");
}

// A shard's film: its double sums under a header that says what they belong to.
void write_shard_film(const RenderCommand& cmd, const RenderJob& job, const RenderResult& result) {
    const ShardPlan& shard = *job.shard;
    FilmFile film;
    FilmHeader& h = film.header;
    h.version = SPECTRACE_VERSION;
    h.digest = render_digest(job.scene.input_digest, image_options(cmd, job.scene));
    h.scene = cmd.scene;
    h.seed = job.scene.render.seed;
    h.set_lanes(result.bins);
    h.planned_samples = shard.planned;
    h.ranges = {{shard.range[0], static_cast<std::uint64_t>(result.stats.samples)}};
    h.seconds = result.stats.render_seconds;
    film.sums = *result.sums;
    write_film(job.output.path, film);
}

// The image (or a shard's film) and the statistics.
void write_outputs(const RenderCommand& cmd, const RenderJob& job, const RenderResult& result, const ColorPipeline& color) {
    ExportSettings exp = job.output.settings;
    exp.interrupted = result.stats.stop_reason == StopReason::Interrupted;
    if (job.shard) {
        write_shard_film(cmd, job, result);
    } else if (const std::size_t overflowed = export_image(job.output.path, result, color, exp); overflowed > 0) {
        fmt::print(stderr, "spectrace: warning: {} pixel values overflowed float after the exposure of {} EV and the colour "
                   "conversion and were written as 0: lower the exposure or the lights\n", overflowed, exp.exposure_ev);
    }
    if (!job.output.stats_file.empty()) write_stats(job.output.stats_file, result, cmd.scene, job.output.path);
}

}  // namespace

// Everything that can be wrong with the input is checked before the render starts, so a bad
// input never costs a render and never touches an existing output.
int run_render(const RenderCommand& cmd) {
    RenderJob job = plan_render_command(cmd);
    const ColorPipeline color(cmd.ocio_config);
    job.output = plan_outputs(cmd, job, color);
    print_warnings(job.scene);
    DeviceSession device(cmd.device, cmd.kernel_cache);
    check_memory(job.scene, job.memory, device_memory(device));
    if (cmd.verbose) {
        fmt::print("kernel options: {}\n", job.plan.kernels.options());
        fmt::print("colour: {}\n", color.origin());
    }
    job.controls.progress = progress_display(cmd, job.plan.stop);
    const RenderResult result = render(device, job.scene, job.plan, job.controls);
    if (job.controls.progress && !cmd.verbose && isatty(STDOUT_FILENO)) fmt::print("\r{:<78}\r", "");
    write_outputs(cmd, job, result, color);
    print_summary(result);
    fmt::print("wrote         {}\n", job.output.path);
    if (result.stats.stop_reason == StopReason::Interrupted) {
        fmt::print(stderr, "spectrace: interrupted after {} samples per pixel; the image and statistics hold what had "
                   "accumulated\n", result.stats.samples);
        return 128 + interrupt_signal();  // 130 for Ctrl-C, 143 for SIGTERM
    }
    return kExitOk;
}

}  // namespace spectrace
