#include "app/render_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include <unistd.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "render/features.h"
#include "render/interrupt.h"
#include "render/kernel_plan.h"
#include "shared/layout.h"
#include "util/errors.h"
#include "util/temporary_file.h"

namespace spectrace {

namespace {

std::string human_rate(double per_second) {
    if (per_second >= 1e9) return fmt::format("{:.2f} G", per_second / 1e9);
    if (per_second >= 1e6) return fmt::format("{:.2f} M", per_second / 1e6);
    if (per_second >= 1e3) return fmt::format("{:.2f} k", per_second / 1e3);
    return fmt::format("{:.0f} ", per_second);
}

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

}  // namespace

std::string format_error(double e) { return e < 0 ? "unknown (needs 2 samples)" : fmt::format("{:.3g} %", 100 * e); }

namespace {

// A progress line, flushed; a reader that went away (`| head -1`) asks the render to stop and save
// (render/interrupt.h) rather than losing it.
void show_progress(const std::string& text) {
    try {
        fmt::print("{}", text);
        if (std::fflush(stdout) == 0) return;
    } catch (const std::exception&) {
    }
    report_stdout_closed();
}

}  // namespace

ProgressFn progress_display(const RenderCommand& cmd, const StopRules& stop) {
    if (cmd.verbose)
        return [](double t, int spp, double err) {
            show_progress(fmt::format("  {:8.3f} s  {:6d} spp  error {}\n", t, spp, format_error(err)));
        };
    if (cmd.quiet) return nullptr;
    const bool terminal = isatty(STDOUT_FILENO) != 0;
    return [stop, terminal](double t, int spp, double err) {
        const std::string line = progress_line(stop, t, spp, err);
        show_progress(terminal ? fmt::format("\r{:<78}", line) : fmt::format("progress      {}\n", line));
    };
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
    j["photons"] = s.photons;
    j["dropped_photons"] = s.dropped_photons;
    j["visible_points"] = s.visible_points;
    j["skipped_triangles"] = s.skipped_triangles;
    j["relative_error"] = s.relative_error;
    j["error_p95"] = s.error_p95;
    j["error_lit_fraction"] = s.lit_fraction;
    j["error_definition"] = "sqrt(mean over lit pixels of mean over X, Y, Z of Var / (f^2 + floor^2)), "
                            "Var from 2 independent batches, f the mean of the 8 neighbours (scene-linear XYZ)";
    j["stop_reason"] = s.stop_reason ? std::string(stop_reason_name(*s.stop_reason)) : std::string();
    j["interrupted"] = s.stop_reason == StopReason::Interrupted;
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

void print_plan(const std::string& path, const RenderJob& job) {
    const Scene& scene = job.scene;
    const RenderPlan& plan = job.plan;
    const WavelengthLanes& bins = plan.kernels.bins;
    fmt::print("scene         {} (valid)\n", path);
    fmt::print("contents      {} shapes, {} materials, {} point lights\n", scene.shapes.size(), scene.materials.size(),
               scene.point_lights.size());
    if (const auto& e = scene.environment)
        fmt::print("environment   {}: {}x{} texels turned {} degrees, {} on the device (texels and sampling CDFs)\n", e->file,
                   e->width, e->height, e->rotation_deg,
                   format_bytes(static_cast<double>(ST_ENVIRONMENT_FLOATS(static_cast<std::uint32_t>(e->width),
                                                                          static_cast<std::uint32_t>(e->height))) *
                                sizeof(float)));
    if (!scene.textures.empty()) {
        std::string images;
        std::set<const TextureImage*> seen;
        for (const Texture& t : scene.textures)
            if (seen.insert(t.image.get()).second)
                images += fmt::format("{}{} ({}x{}, {})", images.empty() ? "" : ", ", t.image->file, t.image->width,
                                      t.image->height, t.image->colour_space);
        fmt::print("textures      {} {} of {} {}, {} on the device: {}\n", scene.textures.size(),
                   scene.textures.size() == 1 ? "use" : "uses", seen.size(), seen.size() == 1 ? "image" : "images",
                   format_bytes(texture_buffer_bytes(scene)), images);
    }
    fmt::print("image         {}x{}, {} spp, {} bins over {}-{} nm\n", scene.film.width, scene.film.height,
               scene.render.spp, scene.spectral.bins, scene.spectral.min_nm, scene.spectral.max_nm);
    fmt::print("bins traced   {} of {} and {} line lanes ({} lane groups; left out: bins where no emitter has power "
               "or the CMFs vanish)\n",
               bins.active().size(), bins.count(), bins.lines().size(), bins.lane_groups());
    std::string names;
    for (const auto& n : plan.kernels.features.names()) names += (names.empty() ? "" : ", ") + n;
    fmt::print("features      {}\n", names);
    const std::string why = polarisation_reason(scene);
    fmt::print("polarisation  {}\n", why.empty() ? fmt::format("off ({})", scene.render.polarisation == PolarisationMode::Off
                                                                             ? "render.polarisation is \"off\""
                                                                             : "no polariser, polarised light or chain of two interfaces")
                                                : "on: " + why);
    if (plan.kernels.features.photon_merging)
        fmt::print("merging       on: {} gather the light part's photons (left at every scattering vertex after a mirror or "
                   "glass) where they first scatter; radius {:g} pixels' footprint at first, shrinking as i^-1/6; a target "
                   "error counts from pass {} (radius 1 pixel)\n",
                   scene.render.integrator == Integrator::Sppm ? "camera paths"
                                                               : "camera paths that bend at a mirror or glass (L S+ ... D S+ E)",
                   scene.render.merge_radius_pixels, plan.stop.min_samples_for_target);
    else if (splits_path_space(scene.render.integrator))
        fmt::print("merging       off: {}\n", photon_merging_off_reason(scene));
    for (const KernelPart& part : plan.kernels.parts) {
        fmt::print("kernel        kernels/{} ({})\n", part.entry_file(), part.kernel_name());
        if (part.features.hybrid) fmt::print("owns          {}\n", hybrid_part_owns(scene, part.features.integrator));
        fmt::print("options       {}\n", part.options);
    }
    const MemoryEstimate& need = job.memory;
    fmt::print("memory        {} on the device (largest buffer {}), {} on the host (estimated)\n",
               format_bytes(need.device_bytes), format_bytes(need.largest_buffer), format_bytes(need.host_bytes));
    if (need.photon_bytes > 0)
        fmt::print("merging       photons and their grid: {} of the device's at first (refused up front where it does not "
                   "fit; then sized to what the first pass's particles leave, and a quarter more)\n",
                   format_bytes(need.photon_bytes));
    try {
        check_memory(scene, need, DeviceMemory{});
    } catch (const InputError& e) {
        fmt::print(stderr, "spectrace: warning: {}\n", e.what());
    }
}

void print_summary(const RenderResult& result) {
    const RenderStats& s = result.stats;
    const double pixels = static_cast<double>(result.width) * result.height;
    const double t = std::max(s.render_seconds, 1e-9);
    fmt::print("device        {}\n", s.device);
    fmt::print("kernel build  {:.3f} s ({})\n", s.build_seconds, s.kernel_from_cache ? "cached binary" : "compiled");
    const double traced = static_cast<double>(result.bins.used_lanes());
    const std::string adaptive =
        s.mean_samples < s.samples ? fmt::format(" (adaptive: {:.1f} on average)", s.mean_samples) : "";
    fmt::print("render        {:.3f} s: {}x{}, {} spp{}, {} bins ({} traced{}) (stopped on {})\n", s.render_seconds,
               result.width, result.height, s.samples, adaptive, result.bins.count(), result.bins.active().size(),
               result.bins.lines().empty() ? "" : fmt::format(", {} line lanes", result.bins.lines().size()), stop_reason_name(*s.stop_reason));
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
    if (s.photons > 0)
        fmt::print("merging       {} photons ({:.3g} per pass, {}photons/s), {} visible points ({}/s), {} photons dropped "
                   "(buffer full)\n",
                   s.photons, double(s.photons) / std::max(1, s.samples), human_rate(double(s.photons) / t), s.visible_points,
                   human_rate(double(s.visible_points) / t), s.dropped_photons);
    if (s.dropped_photons > 0)
        fmt::print(stderr, "spectrace: warning: {} photons found no room in the buffer and were dropped: their light is missing "
                   "(the buffer grew for the passes after)\n",
                   s.dropped_photons);
    if (s.skipped_triangles > 0) fmt::print("meshes        {} zero-area triangles skipped\n", s.skipped_triangles);
    if (s.nonfinite > 0)
        fmt::print(stderr, "spectrace: warning: {} NaN/Inf lane values were produced and dropped: this is a bug\n",
                   s.nonfinite);
}

}  // namespace spectrace
