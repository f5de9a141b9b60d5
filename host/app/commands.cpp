#include "app/commands.h"

#include <algorithm>
#include <filesystem>

#include <fmt/format.h>

#include "app/film_file.h"
#include "app/image_export.h"
#include "app/render_job.h"
#include "app/render_report.h"
#include "device/devices.h"
#include "render/interrupt.h"
#include "render/renderer.h"
#include "scene/scene_loader.h"
#include "util/errors.h"
#include "util/temporary_file.h"

namespace spectrace {

namespace fs = std::filesystem;

int run_merge(const MergeCommand& cmd) {
    const ColorPipeline color(cmd.ocio_config);
    ExportSettings exp;
    exp.working_space = cmd.working_space;
    exp.display = cmd.display;
    exp.exposure_ev = cmd.exposure;
    exp.spectral = cmd.spectral;
    const bool to_film = fs::path(cmd.output).extension() == ".film";
    if (to_film && cmd.spectral) throw InputError(fmt::format("{}: --spectral needs an .exr output, not a film", cmd.output));
    if (to_film) check_writable_output(cmd.output);
    else validate_export(cmd.output, color, exp);
    if (!cmd.stats_file.empty()) check_writable_output(cmd.stats_file);
    std::vector<NamedPath> parts;
    for (const std::string& p : cmd.parts) parts.push_back({"film", p});
    check_outputs_apart({{"output", cmd.output}, {"--stats output", cmd.stats_file}}, parts);
    // One film in memory besides the sum: each part is read, checked and added in turn.
    // A signal stops the merge between films, with nothing written (a second one at once,
    // removing any temporary being written: render/interrupt.h).
    auto stop_if_asked = [&] {
        if (interrupt_signal() != 0) throw Interrupted(fmt::format("interrupted: the merge into {} was stopped, nothing written", cmd.output));
    };
    FilmFile total = read_film(cmd.parts.front());
    for (std::size_t i = 1; i < cmd.parts.size(); ++i) {
        stop_if_asked();
        merge_film(total, read_film(cmd.parts[i]), cmd.parts[i]);
    }
    stop_if_asked();
    if (to_film) {
        write_film(cmd.output, total);
        fmt::print("wrote         {} ({} films, {} sample ranges)\n", cmd.output, cmd.parts.size(), total.header.ranges.size());
        return kExitOk;
    }
    // An image of part of the samples is another image than the one planned: said, not guessed.
    if (const std::string missing = missing_samples(total.header); !missing.empty()) {
        const std::string what = fmt::format("the {} films leave samples {} of the {} planned out", cmd.parts.size(), missing,
                                             total.header.planned_samples);
        if (!cmd.partial) throw InputError(fmt::format("{}: {} (give every shard, or --partial for an image of what there is)",
                                                       cmd.parts.front(), what));
        fmt::print(stderr, "spectrace: warning: {}: the image holds only the samples there are\n", what);
    }
    RenderResult result;
    result.width = total.sums.width;
    result.height = total.sums.height;
    result.bins = total.lanes();
    resolve_sums(result.bins, total.sums, result.spectral, result.lines, result.xyz, &result.stokes);
    RenderStats& s = result.stats;
    s.render_seconds = total.header.seconds;
    double sum = 0;
    for (std::size_t p = 0; p < total.sums.pixels(); ++p) {
        s.samples = std::max(s.samples, total.sums.samples(p));
        sum += total.sums.samples(p);
    }
    s.mean_samples = sum / static_cast<double>(std::max<std::size_t>(1, total.sums.pixels()));
    const ErrorEstimate e = estimate_error(total.sums);
    s.relative_error = e.relative;
    s.error_p95 = e.p95;
    s.lit_fraction = e.lit_fraction;
    s.stop_reason = StopReason::Merged;
    exp.scene_file = total.header.scene;
    const std::size_t overflowed = export_image(cmd.output, result, color, exp);
    if (overflowed > 0) fmt::print(stderr, "spectrace: warning: {} pixel values overflowed float and were written as 0\n", overflowed);
    if (!cmd.stats_file.empty()) write_stats(cmd.stats_file, result, total.header.scene, cmd.output);
    fmt::print("merged        {} films: {}x{}, {} samples per pixel, {:.3f} s of rendering\n", cmd.parts.size(), result.width,
               result.height, s.samples, s.render_seconds);
    fmt::print("error         {} relative over the lit pixels ({:.0f} % of them), 95th percentile {}\n",
               format_error(s.relative_error), 100 * s.lit_fraction, format_error(s.error_p95));
    fmt::print("wrote         {}\n", cmd.output);
    return kExitOk;
}

int run_devices() {
    const auto devices = list_devices();
    fmt::print("OpenCL devices (* = usable):\n{}", describe_devices(devices));
    for (const auto& d : devices)
        if (d.usable) return kExitOk;
    return kExitNoDevice;
}

int run_check(const std::string& path, bool generic, bool sandbox, const std::string& ocio_config) {
    RenderControls controls;
    controls.generic = generic;
    LoadOptions load;
    load.sandbox = sandbox;
    load.ocio_config = ocio_config;
    const RenderJob job = plan_job(load_scene(path, load), controls);
    print_warnings(job.scene);
    print_plan(path, job);
    return kExitOk;
}

}  // namespace spectrace
