#include "render/renderer.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include <fmt/format.h>

#include "render/aov_pass.h"
#include "render/device_scene.h"
#include "render/device_film.h"
#include "render/merge_radius.h"
#include "render/photon_map.h"
#include "render/packed_scene.h"
#include "render/progressive_sequence.h"
#include "util/clock.h"

namespace spectrace {

namespace {

// The plan's programs, built (or read from the cache), with the build time and options in stats.
std::vector<BuiltProgram> build_parts(DeviceSession& device, const KernelPlan& plan, RenderStats& stats) {
    std::vector<BuiltProgram> built;
    stats.kernel_from_cache = true;
    for (const KernelPart& part : plan.parts) {
        built.push_back(device.build(part.entry_file(), part.options));
        stats.build_seconds += built.back().build_seconds;
        stats.kernel_from_cache = stats.kernel_from_cache && built.back().from_cache;
    }
    stats.build_options = plan.options();
    stats.features = plan.features.names();
    return built;
}

// One launch of each kernel at its real global size before the clock starts: PoCL compiles
// work-group functions on first launch (specialised by grid size), which is build time, not
// render time (and for launches at an offset, where the passes use them). The kernels get a frame of zero pixels and
// particles: every work-item returns.
void warm_up(DeviceSession& device, std::vector<PassKernel>& kernels, std::size_t global, const DeviceScene& scene,
             const PackedScene& packed, DeviceFilm& film, PhotonMap* photons, bool at_offset) {
    StFrame empty = packed.frame;
    empty.width = 0;
    empty.light_paths = 0;
    cl::Buffer empty_frame(device.context(), CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, sizeof(StFrame), &empty);
    for (PassKernel& k : kernels) {
        scene.bind_frame(k.kernel, empty_frame);
        film.bind(k.kernel, 0);
        k.kernel.setArg(ST_ARG_sample_index, static_cast<cl_uint>(0));
        k.kernel.setArg(ST_ARG_subpixel, cl_float2{{0.5f, 0.5f}});
        device.queue().enqueueNDRangeKernel(k.kernel, cl::NullRange, cl::NDRange(global), cl::NDRange(kLocalSize));
        // And once at a non-zero offset where the passes will go in slices (pass_loop.cpp):
        // PoCL compiles a variant for offset launches.
        if (at_offset && global > kLocalSize)
            device.queue().enqueueNDRangeKernel(k.kernel, cl::NDRange(kLocalSize), cl::NDRange(kLocalSize), cl::NDRange(kLocalSize));
    }
    film.warm_up();
    if (photons) photons->warm_up();
    device.queue().finish();
    for (PassKernel& k : kernels) {
        scene.bind(k.kernel);
        if (photons) photons->bind(k.kernel);
    }
}

}  // namespace

StopRules stop_rules(const Scene& scene, const RenderControls& controls) {
    StopRules r;
    r.spp = controls.spp > 0 ? controls.spp : scene.render.spp;
    r.time_budget_s = controls.time_budget_s >= 0 ? controls.time_budget_s : scene.render.time_budget_s;
    r.target_error = controls.target_error >= 0 ? controls.target_error : scene.render.target_error;
    // A time budget or a target error asked for without a sample count: the render runs until
    // one of them stops it (sample positions are made per pass, so nothing grows with the count).
    if (controls.spp <= 0 && (controls.time_budget_s > 0 || controls.target_error > 0)) r.spp = StopRules::kNoSampleCap;
    return r;
}

RenderPlan plan_render(const Scene& scene, const RenderControls& controls) {
    RenderPlan plan{plan_kernels(scene, controls.plan_flags()), stop_rules(scene, controls)};
    // A target error must not stop on a blurred answer: not before the merging radius is a pixel's footprint.
    if (plan.kernels.features.photon_merging)
        plan.stop.min_samples_for_target = passes_until_merge_radius(scene.render.merge_radius_pixels, 1.0);
    return plan;
}

RenderResult render(DeviceSession& device, const Scene& scene, const RenderControls& controls) {
    return render(device, scene, plan_render(scene, controls), controls);
}

namespace {

// The scene packed for the device, with light tracing's particles per pass (light_paths_per_pass).
PackedScene pack_for_render(const Scene& scene, const RenderPlan& plan) {
    const WavelengthLanes& bins = plan.kernels.bins;
    PackedScene packed = pack_scene(scene, bins.lane_groups(), bins.used_lanes());
    packed.frame.wavelength_sets = static_cast<st_u32>(wavelength_sets(scene));
    packed.frame.light_paths = light_paths_per_pass(scene);
    return packed;
}

// The plan's kernels, bound to the scene; `light_program` is the light part's program, if any.
std::vector<PassKernel> make_kernels(const KernelPlan& plan, const std::vector<BuiltProgram>& built,
                                     const DeviceScene& scene, const cl::Program** light_program) {
    std::vector<PassKernel> kernels;
    *light_program = nullptr;
    for (std::size_t i = 0; i < plan.parts.size(); ++i) {
        kernels.push_back({cl::Kernel(built[i].program, plan.parts[i].kernel_name().c_str()), plan.parts[i].splats()});
        scene.bind(kernels.back().kernel);
        if (plan.parts[i].splats()) *light_program = &built[i].program;
    }
    return kernels;
}

// What the passes did and counted, into the statistics.
void record_passes(const PassOutcome& passes, const CounterTotals& counts, const PackedScene& packed, RenderStats& stats) {
    stats.render_seconds = passes.seconds;
    stats.samples = passes.samples;
    stats.mean_samples = passes.mean_samples;
    stats.stop_reason = passes.stop_reason;
    stats.error_curve = passes.error_curve;
    if (!stats.error_curve.empty()) {
        stats.relative_error = stats.error_curve.back().relative_error;
        stats.error_p95 = stats.error_curve.back().p95;
        stats.lit_fraction = stats.error_curve.back().lit_fraction;
    }
    stats.rays = counts.rays;
    stats.nonfinite = counts.nonfinite;
    stats.dropped_branches = counts.dropped;
    stats.lane_splits = counts.splits;
    stats.split_rays = counts.split_rays;
    stats.visible_points = counts.visible_points;
    stats.skipped_triangles = packed.skipped_triangles;
}

// The film's sums resolved into the result's images. Long renders (their float sums folded into
// double) and shards resolve from the double sums, by the same arithmetic as a merge of shards.
void resolve_film(DeviceFilm& film, const PassOutcome& passes, const RenderControls& controls, RenderResult& result) {
    if (!film.folded() && !controls.keep_sums) {
        film.resolve(passes.samples, passes.counts, result.spectral, result.lines, result.xyz, &result.stokes);
        return;
    }
    FilmSums sums = film.take_sums();
    sums.width = result.width;
    sums.height = result.height;
    const std::size_t pixels = sums.pixels();
    sums.counts.resize(pixels * ST_BATCHES);
    for (std::size_t p = 0; p < pixels; ++p)
        for (int b = 0; b < ST_BATCHES; ++b)
            sums.counts[p * ST_BATCHES + static_cast<std::size_t>(b)] =
                samples_in_batch(controls.first_sample, passes.counts.empty() ? passes.samples : passes.counts[p], b);
    resolve_sums(result.bins, sums, result.spectral, result.lines, result.xyz, &result.stokes);
    if (controls.keep_sums) result.sums = std::make_shared<FilmSums>(std::move(sums));
}

}  // namespace

RenderResult render(DeviceSession& device, const Scene& scene, const RenderPlan& plan, const RenderControls& controls) {
    if (controls.fp64 && !device.entry().fp64)
        throw std::runtime_error(fmt::format("device {} has no cl_khr_fp64: cannot build the fp64 kernel", device.entry().name));
    RenderResult result;
    result.width = scene.film.width;
    result.height = scene.film.height;
    result.bins = plan.kernels.bins;
    const WavelengthLanes& bins = result.bins;
    result.stats.device = device.entry().platform_name + ": " + device.entry().name;
    const std::vector<BuiltProgram> built = build_parts(device, plan.kernels, result.stats);

    const std::size_t pixels = static_cast<std::size_t>(result.width) * static_cast<std::size_t>(result.height);
    const PackedScene packed = pack_for_render(scene, plan);
    const std::size_t global = padded_global_size(pixels * static_cast<std::size_t>(bins.lane_groups()));
    const DeviceScene dscene(device.context(), packed, bins.lanes(),
                             light_selection_cdf(scene, packed, bins, splits_path_space(plan.kernels.features.integrator)));
    const cl::Program* light_program = nullptr;
    std::vector<PassKernel> kernels = make_kernels(plan.kernels, built, dscene, &light_program);
    DeviceFilm film(device, bins, pixels, global, light_program, packed.frame.light_paths,
                    static_cast<int>(packed.frame.wavelength_sets), plan.kernels.features.polarised_output ? 4 : 1);

    // Photon merging's buffer: sized by a first run of the first pass's particles (PassLoop),
    // which only counts them, so it starts with room for one; or a size the test asks for.
    std::unique_ptr<PhotonMap> photons;
    if (plan.kernels.features.photon_merging)
        photons = std::make_unique<PhotonMap>(device, *light_program, packed,
                                              photon_map_of_capacity(std::max<std::size_t>(1, controls.photon_capacity)),
                                              scene.render.merge_radius_pixels, photon_reference_distance(scene));

    const auto warm = Clock::now();
    warm_up(device, kernels, global, dscene, packed, film, photons.get(), launches_in_slices(kernels, plan.stop));
    result.stats.build_seconds += seconds_since(warm);
    film.clear();

    PassInputs in{device, kernels, global, dscene, packed, bins, film, scene.render.seed, scene.spectral.jitter,
                  controls.fold_samples_per_half};
    // Adaptive sampling needs per-pixel sample counts: only where no kernel splats (a light
    // tracer's particles land in any pixel).
    in.adaptive = controls.adaptive && light_program == nullptr && !controls.keep_sums;
    in.first_sample = controls.first_sample;
    in.photons = photons.get();
    in.size_photons = controls.photon_capacity == 0;
    const PassOutcome passes = run_passes(in, plan.stop, controls.progress);
    record_passes(passes, film.counters(), packed, result.stats);
    if (photons) {
        result.stats.photons = photons->totals().stored;
        result.stats.dropped_photons = photons->totals().dropped;
    }
    resolve_film(film, passes, controls, result);
    if (controls.aov)
        result.aov = render_aovs(device, built.front().program, dscene, film, packed, bins, scene.render.seed,
                                 scene.spectral.jitter, pixels);
    return result;
}

}  // namespace spectrace
