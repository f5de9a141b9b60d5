#include "app/commands.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <unistd.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/film_file.h"
#include "app/image_export.h"
#include "device/devices.h"
#include "render/interrupt.h"
#include "render/kernel_plan.h"
#include "render/memory_estimate.h"
#include "render/renderer.h"
#include "scene/scene_loader.h"
#include "shared/layout.h"
#include "util/errors.h"
#include "util/input_file.h"
#include "util/temporary_file.h"

namespace spectrace {

namespace fs = std::filesystem;

namespace {

std::string human_rate(double per_second) {
    if (per_second >= 1e9) return fmt::format("{:.2f} G", per_second / 1e9);
    if (per_second >= 1e6) return fmt::format("{:.2f} M", per_second / 1e6);
    if (per_second >= 1e3) return fmt::format("{:.2f} k", per_second / 1e3);
    return fmt::format("{:.0f} ", per_second);
}

std::string format_error(double e) { return e < 0 ? "unknown (needs 2 samples)" : fmt::format("{:.3g} %", 100 * e); }

// Seconds until the first stop rule fires, from the rate so far; the target by 1/sqrt(samples).
double seconds_left(const StopRules& stop, double t, int spp, double err) {
    const double per_sample = t / std::max(spp, 1);
    double left = (stop.spp - spp) * per_sample;
    if (stop.time_budget_s > 0) left = std::min(left, std::max(0.0, stop.time_budget_s - t));
    if (stop.target_error > 0 && err > 0) {
        const double needed = std::max<double>(StopRules::kMinSamplesForTarget, spp * (err / stop.target_error) * (err / stop.target_error));
        left = std::min(left, std::max(0.0, needed - spp) * per_sample);
    }
    return left;
}

// One line of progress: a bar, samples, seconds, the estimated error, the time left.
std::string progress_line(const StopRules& stop, double t, int spp, double err) {
    const double left = seconds_left(stop, t, spp, err);
    const double done = t + left > 0 ? t / (t + left) : 1.0;
    const int filled = static_cast<int>(std::lround(20 * std::clamp(done, 0.0, 1.0)));
    const std::string remaining = left < 1e7 ? fmt::format("~{:.1f} s left", left) : "time left unknown";
    return fmt::format("[{}{}] {} spp  {:.1f} s  error {}  {}", std::string(filled, '#'), std::string(20 - filled, '.'),
                       spp, t, format_error(err), remaining);
}

void write_stats(const std::string& path, const RenderResult& r, const std::string& scene, const std::string& output) {
    const RenderStats& s = r.stats;
    nlohmann::json j;
    j["scene"] = scene;
    j["output"] = output;
    j["device"] = s.device;
    j["build_options"] = s.build_options;
    j["features"] = s.features;
    j["kernel_build_seconds"] = s.build_seconds;
    j["kernel_from_cache"] = s.kernel_from_cache;
    j["render_seconds"] = s.render_seconds;
    j["width"] = r.width;
    j["height"] = r.height;
    j["bins"] = r.bins.count();
    j["bins_traced"] = r.bins.active().size();
    j["line_lanes"] = r.bins.lines().size();
    j["samples_per_pixel"] = s.samples;
    j["mean_samples_per_pixel"] = s.mean_samples;
    j["rays"] = s.rays;
    j["nonfinite"] = s.nonfinite;
    j["lane_splits"] = s.lane_splits;
    j["split_rays"] = s.split_rays;
    j["dropped_branches"] = s.dropped_branches;
    j["skipped_triangles"] = s.skipped_triangles;
    j["relative_error"] = s.relative_error;
    j["error_p95"] = s.error_p95;
    j["error_lit_fraction"] = s.lit_fraction;
    j["error_definition"] = "sqrt(mean over lit pixels of mean over X, Y, Z of Var / (f^2 + floor^2)), "
                            "Var from 8 independent batches, f the mean of the 8 neighbours (scene-linear XYZ)";
    j["stop_reason"] = s.stop_reason;
    j["interrupted"] = s.stop_reason == "interrupted";
    for (const auto& p : s.error_curve)
        j["error_curve"].push_back(
            {{"seconds", p.seconds}, {"samples", p.samples}, {"relative_error", p.relative_error}, {"p95", p.p95}});
    write_file_atomically(path, j.dump(2) + "\n");
}

void print_warnings(const Scene& scene) {
    for (const std::string& w : scene.warnings) fmt::print(stderr, "spectrace: warning: {}\n", w);
    if (const std::string w = unseen_light_warning(scene); !w.empty())
        fmt::print(stderr, "spectrace: warning: {}: {}\n", scene.source, w);
    if (!emits_in_range(scene))
        fmt::print(stderr, "spectrace: warning: {}: no light source emits between {} and {} nm: the image will be black\n",
                   scene.source, scene.spectral.min_nm, scene.spectral.max_nm);
}

// "K/N" -> {K, N} with 0 <= K < N; nullopt for "".
std::optional<std::array<int, 2>> parse_shard(const std::string& text) {
    if (text.empty()) return std::nullopt;
    int k = -1, n = 0;
    char slash = 0, extra = 0;
    if (std::sscanf(text.c_str(), "%d %c %d %c", &k, &slash, &n, &extra) != 3 || slash != '/' || n < 1 || k < 0 || k >= n)
        throw InputError(fmt::format("--shard {}: expected K/N with 0 <= K < N, e.g. 0/4", text));
    return std::array<int, 2>{k, n};
}

// The options beside the scene file that change a render's image: what a film's digest covers.
std::string image_options(const RenderCommand& cmd, const Scene& scene) {
    return fmt::format("spectrace {}; bins {}; size {}x{}; integrator {}; dispersion {}; seed {}; generic {}; fp64 {}",
                       SPECTRACE_VERSION, scene.spectral.bins, scene.film.width, scene.film.height,
                       static_cast<int>(scene.render.integrator), static_cast<int>(scene.render.dispersion),
                       scene.render.seed, cmd.generic, cmd.fp64);
}

}  // namespace

int run_render(const RenderCommand& cmd) {
    // Everything that can be wrong with the input is checked before the render starts, so a bad
    // input never costs a render and never touches an existing output.
    LoadOptions load;
    load.sandbox = cmd.sandbox;
    if (!cmd.integrator.empty()) load.integrator = integrator_named(cmd.integrator);
    Scene scene = load_scene(cmd.scene, load);
    if (cmd.bins > 0) scene.spectral.bins = cmd.bins;
    if (cmd.width > 0) scene.film.width = cmd.width;
    if (cmd.height > 0) scene.film.height = cmd.height;
    if (!cmd.dispersion.empty()) scene.render.dispersion = *dispersion_mode_named(cmd.dispersion);
    if (cmd.seed >= 0) scene.render.seed = static_cast<std::uint32_t>(cmd.seed);
    const std::string output = cmd.output.empty() ? fs::path(cmd.scene).stem().string() + ".png" : cmd.output;
    const std::optional<std::array<int, 2>> shard = parse_shard(cmd.shard);
    if (shard && fs::path(output).extension() != ".film")
        throw InputError(fmt::format("{}: --shard writes a film file: expected a name ending in .film", output));

    const ColorPipeline color(cmd.ocio_config);
    ExportSettings exp;
    exp.working_space = cmd.working_space;
    exp.display = cmd.display;
    exp.exposure_ev = scene.film.exposure_ev + (cmd.exposure_set ? cmd.exposure : 0.0);
    exp.spectral = cmd.spectral;
    exp.scene_file = cmd.scene;
    exp.aov = cmd.aov;
    if (shard) {
        check_writable_output(output);
        if (cmd.spectral || cmd.aov) throw InputError("--spectral and --aov belong to the merge (spectrace merge), not to a shard");
    } else {
        validate_export(output, color, exp);
    }
    if (!cmd.stats_file.empty()) check_writable_output(cmd.stats_file);
    print_warnings(scene);

    DeviceSession device(cmd.device, cmd.kernel_cache);
    const cl::Device& dev = device.entry().device;
    const DeviceMemory offered{static_cast<double>(dev.getInfo<CL_DEVICE_GLOBAL_MEM_SIZE>()),
                               static_cast<double>(dev.getInfo<CL_DEVICE_MAX_MEM_ALLOC_SIZE>()),
                               (dev.getInfo<CL_DEVICE_TYPE>() & CL_DEVICE_TYPE_CPU) != 0};
    RenderControls controls;
    controls.spp = cmd.spp;
    controls.time_budget_s = cmd.time_budget;
    controls.target_error = cmd.target_error;
    controls.generic = cmd.generic;
    controls.fp64 = cmd.fp64;
    controls.adaptive = !cmd.no_adaptive;
    controls.aov = cmd.aov;
    std::array<std::uint32_t, 2> range{0, 0};
    int planned = 0;
    if (shard) {
        planned = stop_rules(scene, controls).spp;
        if (planned == StopRules::kNoSampleCap)
            throw InputError("--shard splits a sample count: give --spp (or a scene spp) as well as --time or --target-error");
        range = shard_range((*shard)[0], (*shard)[1], static_cast<std::uint32_t>(planned));
        if (range[1] == 0) throw InputError(fmt::format("--shard {}: {} samples leave this shard none", cmd.shard, planned));
        controls.spp = static_cast<int>(range[1]);
        controls.first_sample = range[0];
        controls.keep_sums = true;
        controls.target_error = 0;  // a shard's estimate is of its part only: the merge judges the whole
    }
    const KernelPlan plan = plan_kernels(scene, controls.plan_flags());
    check_memory(scene, estimate_memory(scene, plan, stop_rules(scene, controls).spp), offered);
    const StopRules stop = stop_rules(scene, controls);
    const bool terminal = isatty(STDOUT_FILENO) != 0;
    if (cmd.verbose) {
        fmt::print("kernel options: {}\n", plan.options());
        fmt::print("colour: {}\n", color.origin());
        controls.progress = [](double t, int spp, double err) {
            fmt::print("  {:8.3f} s  {:6d} spp  error {}\n", t, spp, format_error(err));
        };
    } else if (!cmd.quiet) {
        controls.progress = [stop, terminal](double t, int spp, double err) {
            const std::string line = progress_line(stop, t, spp, err);
            if (terminal) fmt::print("\r{:<78}", line);
            else fmt::print("progress      {}\n", line);
            std::fflush(stdout);
        };
    }
    const RenderResult result = render(device, scene, plan, controls);
    if (terminal && !cmd.verbose && !cmd.quiet) fmt::print("\r{:<78}\r", "");
    const RenderStats& s = result.stats;
    exp.interrupted = s.stop_reason == "interrupted";
    std::size_t overflowed = 0;
    if (shard) {
        FilmFile film;
        FilmHeader& h = film.header;
        h.version = SPECTRACE_VERSION;
        h.digest = render_digest(read_input_file(cmd.scene, "scene file", kMaxSceneBytes, cmd.scene), image_options(cmd, scene));
        h.scene = cmd.scene;
        h.seed = scene.render.seed;
        h.set_lanes(result.bins);
        h.planned_samples = static_cast<std::uint32_t>(planned);
        h.ranges = {{range[0], static_cast<std::uint32_t>(s.samples)}};
        h.seconds = s.render_seconds;
        film.sums = *result.sums;
        write_film(output, film);
    } else {
        overflowed = export_image(output, result, color, exp);
    }
    if (overflowed > 0)
        fmt::print(stderr, "spectrace: warning: {} pixel values overflowed float after the exposure of {} EV and the colour "
                   "conversion and were written as 0: lower the exposure or the lights\n", overflowed, exp.exposure_ev);
    if (!cmd.stats_file.empty()) write_stats(cmd.stats_file, result, cmd.scene, output);

    const double pixels = static_cast<double>(result.width) * result.height;
    const double t = std::max(s.render_seconds, 1e-9);
    fmt::print("device        {}\n", s.device);
    fmt::print("kernel build  {:.3f} s ({})\n", s.build_seconds, s.kernel_from_cache ? "cached binary" : "compiled");
    const double traced = static_cast<double>(result.bins.used_lanes());
    const std::string adaptive =
        s.mean_samples < s.samples ? fmt::format(" (adaptive: {:.1f} on average)", s.mean_samples) : "";
    fmt::print("render        {:.3f} s: {}x{}, {} spp{}, {} bins ({} traced{}) (stopped on {})\n", s.render_seconds,
               result.width, result.height, s.samples, adaptive, result.bins.count(), result.bins.active().size(),
               result.bins.lines().empty() ? "" : fmt::format(", {} line lanes", result.bins.lines().size()), s.stop_reason);
    fmt::print("speed         {}samples/s, {}rays/s, {}wavelength-samples/s\n", human_rate(pixels * s.samples / t),
               human_rate(static_cast<double>(s.rays) / t), human_rate(pixels * s.samples * traced / t));
    fmt::print("error         {} relative over the lit pixels ({:.0f} % of them), 95th percentile {} "
               "(estimated from {} batches) after {:.3f} s\n",
               format_error(s.relative_error), 100 * s.lit_fraction, format_error(s.error_p95), ST_BATCHES,
               s.render_seconds);
    if (s.lane_splits > 0 || s.dropped_branches > 0)
        fmt::print("dispersion    {} lane splits at dispersive interfaces ({:.2f} rays after each), {} branches dropped "
                   "(full stack)\n",
                   s.lane_splits, s.lane_splits ? double(s.split_rays) / double(s.lane_splits) : 0.0, s.dropped_branches);
    if (s.skipped_triangles > 0) fmt::print("meshes        {} zero-area triangles skipped\n", s.skipped_triangles);
    if (s.nonfinite > 0)
        fmt::print(stderr, "spectrace: warning: {} NaN/Inf lane values were produced and dropped: this is a bug\n",
                   s.nonfinite);
    fmt::print("wrote         {}\n", output);
    if (exp.interrupted) {
        fmt::print(stderr, "spectrace: interrupted after {} samples per pixel; the image and statistics hold what had "
                   "accumulated\n", s.samples);
        return 128 + interrupt_signal();  // 130 for Ctrl-C, 143 for SIGTERM
    }
    return kExitOk;
}

int run_merge(const MergeCommand& cmd) {
    const ColorPipeline color(cmd.ocio_config);
    ExportSettings exp;
    exp.working_space = cmd.working_space;
    exp.display = cmd.display;
    exp.exposure_ev = cmd.exposure;
    exp.spectral = cmd.spectral;
    const bool to_film = fs::path(cmd.output).extension() == ".film";
    if (to_film) check_writable_output(cmd.output);
    else validate_export(cmd.output, color, exp);
    if (!cmd.stats_file.empty()) check_writable_output(cmd.stats_file);
    // One film in memory besides the sum: each part is read, checked and added in turn.
    FilmFile total = read_film(cmd.parts.front());
    for (std::size_t i = 1; i < cmd.parts.size(); ++i) merge_film(total, read_film(cmd.parts[i]), cmd.parts[i]);
    if (to_film) {
        write_film(cmd.output, total);
        fmt::print("wrote         {} ({} films, {} sample ranges)\n", cmd.output, cmd.parts.size(), total.header.ranges.size());
        return kExitOk;
    }
    RenderResult result;
    result.width = total.sums.width;
    result.height = total.sums.height;
    result.bins = total.lanes();
    resolve_sums(result.bins, total.sums, result.spectral, result.lines, result.xyz);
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
    s.stop_reason = "merged";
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

int run_check(const std::string& path, bool generic, bool sandbox) {
    const Scene scene = load_scene(path, LoadOptions{sandbox, std::nullopt});
    PlanFlags flags;
    flags.generic = generic;
    const KernelPlan plan = plan_kernels(scene, flags);
    print_warnings(scene);
    const WavelengthLanes& bins = plan.bins;
    fmt::print("scene         {} (valid)\n", path);
    fmt::print("contents      {} shapes, {} materials, {} point lights\n", scene.shapes.size(), scene.materials.size(),
               scene.point_lights.size());
    fmt::print("image         {}x{}, {} spp, {} bins over {}-{} nm\n", scene.film.width, scene.film.height,
               scene.render.spp, scene.spectral.bins, scene.spectral.min_nm, scene.spectral.max_nm);
    fmt::print("bins traced   {} of {} and {} line lanes ({} lane groups; left out: bins where no emitter has power "
               "or the CMFs vanish)\n",
               bins.active().size(), bins.count(), bins.lines().size(), bins.lane_groups());
    std::string names;
    for (const auto& n : plan.features.names()) names += (names.empty() ? "" : ", ") + n;
    fmt::print("features      {}\n", names);
    for (const KernelPart& part : plan.parts) {
        fmt::print("kernel        kernels/{} ({})\n", part.entry_file(), part.kernel_name());
        fmt::print("options       {}\n", part.options);
    }
    const MemoryEstimate need = estimate_memory(scene, plan, scene.render.spp);
    fmt::print("memory        {} on the device (largest buffer {}), {} on the host (estimated)\n",
               format_bytes(need.device_bytes), format_bytes(need.largest_buffer), format_bytes(need.host_bytes));
    try {
        check_memory(scene, need, DeviceMemory{});
    } catch (const InputError& e) {
        fmt::print(stderr, "spectrace: warning: {}\n", e.what());
    }
    return kExitOk;
}

}  // namespace spectrace
