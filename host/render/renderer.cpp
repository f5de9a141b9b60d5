#include "render/renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "render/packed_scene.h"
#include "render/subpixel_schedule.h"
#include "util/errors.h"

namespace spectrace {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// A read-only buffer from a vector; OpenCL forbids zero-sized buffers, so an empty one gets one
// zeroed element that the kernel never reads.
template <typename T>
cl::Buffer input_buffer(const cl::Context& ctx, const std::vector<T>& v) {
    std::vector<T> data = v.empty() ? std::vector<T>(1, T{}) : v;
    return cl::Buffer(ctx, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, data.size() * sizeof(T), data.data());
}

// Lights chosen in proportion to their power over the traced bins (point lights 4 pi I, beams
// pi r^2 E, area lights 2 pi A Le), in the order kernels/light.cl expects: point lights, beams,
// then (not in hybrid, where they are the path tracer's) area lights.
std::vector<float> light_selection_cdf(const Scene& scene, const PackedScene& packed, const SpectralBins& bins,
                                       bool area_lights) {
    std::vector<double> power;
    auto band = [&](const Spectrum& s) {
        double sum = 0;
        for (int b : bins.active())
            for (int k = 0; k < 8; ++k) sum += s.at(bins.lower(b) + (k + 0.5) * bins.width() / 8) * bins.width() / 8;
        return sum;
    };
    for (const auto& l : scene.point_lights)
        power.push_back((l.cos_outer < -1 ? 4 * M_PI : 2 * M_PI * (1 - l.cos_outer)) * band(l.intensity));
    for (const auto& l : scene.beam_lights) power.push_back(M_PI * l.radius * l.radius * band(l.irradiance));
    if (area_lights)  // both sides of every emitting rectangle and sphere: 2 pi A Le
        for (const auto& e : packed.emitters) power.push_back(2 * M_PI * e.area * band(packed.spectra[e.radiance]));
    double total = 0;
    for (double p : power) total += p;
    std::vector<float> cdf;
    double acc = 0;
    for (double p : power) {
        acc += total > 0 ? p / total : 1.0 / static_cast<double>(power.size());
        cdf.push_back(static_cast<float>(acc));
    }
    if (!cdf.empty()) cdf.back() = 1.0f;
    return cdf;
}

// Whether a camera path can find any light: a point light (by next-event estimation), an emitting
// surface or the background. Beams are the light tracer's alone.
bool camera_paths_find_light(const Scene& scene) {
    if (!scene.point_lights.empty() || (scene.background && !scene.background->is_zero())) return true;
    for (const auto& shape : scene.shapes) {
        const Material& m = scene.materials[static_cast<std::size_t>(shape.material)];
        if (m.kind == MaterialKind::Emissive || m.emission) return true;
    }
    return false;
}

// Whether the hybrid integrator's light tracer owns any light (kernels/light.cl): a beam's, or a
// point light's whose first bend is a mirror or a dielectric.
bool light_tracer_owns_light(const Scene& scene) {
    if (!scene.beam_lights.empty()) return true;
    if (scene.point_lights.empty()) return false;
    for (const auto& shape : scene.shapes) {
        const MaterialKind k = scene.materials[static_cast<std::size_t>(shape.material)].kind;
        if (k == MaterialKind::Mirror || k == MaterialKind::Dielectric) return true;
    }
    return false;
}

bool is_checkpoint(int samples) { return samples >= 2 && (samples & (samples - 1)) == 0; }

}  // namespace

double relative_error_from_halves(const std::vector<float>& a_sum, const std::vector<float>& b_sum, int n_a, int n_b) {
    if (n_a < 1 || n_b < 1 || a_sum.empty()) return -1;
    // For independent halves with per-sample variance s^2: E[(a - b)^2] = s^2 (1/n_a + 1/n_b), and the
    // full mean has variance s^2 / (n_a + n_b). eps keeps near-black pixels from dominating: a pixel
    // counts relative to at least a tenth of the image's mean in that channel.
    const std::size_t n = a_sum.size();
    double mean[3] = {0, 0, 0};
    for (std::size_t i = 0; i < n; ++i) mean[i % 3] += (a_sum[i] + b_sum[i]) / (n_a + n_b);
    for (double& m : mean) m /= static_cast<double>(n / 3);
    double sum = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double a = a_sum[i] / n_a, b = b_sum[i] / n_b;
        const double full = (a_sum[i] + b_sum[i]) / (n_a + n_b);
        const double s2 = (a - b) * (a - b) / (1.0 / n_a + 1.0 / n_b);
        const double var = s2 / (n_a + n_b);
        const double floor = 0.1 * std::abs(mean[i % 3]);
        const double denom = full * full + floor * floor;
        sum += denom > 0 ? var / denom : 0.0;
    }
    return std::sqrt(sum / static_cast<double>(n));
}

RenderResult render(DeviceSession& device, const Scene& scene, const RenderControls& controls) {
    const int spp = controls.spp > 0 ? controls.spp : scene.render.spp;
    const double budget = controls.time_budget_s >= 0 ? controls.time_budget_s : scene.render.time_budget_s;
    const double target = controls.target_error >= 0 ? controls.target_error : scene.render.target_error;

    RenderResult result;
    result.width = scene.film.width;
    result.height = scene.film.height;
    result.bins = active_bins(scene, controls.generic, controls.lane_width);
    const SpectralBins& bins = result.bins;
    RenderStats& stats = result.stats;

    const int groups = bins.lane_groups(), lanes = bins.lanes();
    Features features = controls.generic ? Features::generic(groups, controls.fp64) : analyse_features(scene, controls.fp64);
    features.lane_width = controls.lane_width;
    features.integrator = scene.render.integrator;  // generic means every feature, not another integrator
    features.lane_groups = groups;
    if (controls.fp64 && !device.entry().fp64)
        throw std::runtime_error(fmt::format("device {} has no cl_khr_fp64: cannot build the fp64 kernel", device.entry().name));
    stats.device = device.entry().platform_name + ": " + device.entry().name;
    stats.build_options = features.build_options();
    stats.features = features.names();

    // The integrator's parts: hybrid runs the path tracer and the light tracer in every pass, each
    // on its own share of path space (see kernels/light.cl), each only where it owns some light;
    // the others run one kernel.
    struct Part {
        Features features;
        BuiltProgram built;
        cl::Kernel kernel;
        bool splats = false;  // light tracing: splats into fixed point, moved into the half-image
    };
    std::vector<Part> parts;
    std::vector<Integrator> kinds{features.integrator};
    if (features.integrator == Integrator::Hybrid) {
        // Each part only where it owns some light; a scene lit by nothing keeps the path part.
        const bool light_part = light_tracer_owns_light(scene);
        kinds.clear();
        if (camera_paths_find_light(scene) || !light_part) kinds.push_back(Integrator::Path);
        if (light_part) kinds.push_back(Integrator::Light);
    }
    stats.build_options.clear();
    for (Integrator kind : kinds) {
        Part part;
        part.features = features;
        part.features.integrator = kind;
        part.features.hybrid = features.integrator == Integrator::Hybrid;
        const std::string options = part.features.build_options();
        part.built = device.build(part.features.entry_file(), options);
        part.kernel = cl::Kernel(part.built.program, part.features.kernel_name().c_str());
        part.splats = kind == Integrator::Light;
        stats.build_options += (stats.build_options.empty() ? "" : " ; ") + options;
        stats.build_seconds += part.built.build_seconds;
        stats.kernel_from_cache = parts.empty() ? part.built.from_cache : (stats.kernel_from_cache && part.built.from_cache);
        parts.push_back(std::move(part));
    }
    const bool light_tracing = std::any_of(parts.begin(), parts.end(), [](const Part& p) { return p.splats; });

    PackedScene packed = pack_scene(scene, spp, groups);
    // Light tracing: one particle per pixel per pass (the same work as a camera sample).
    packed.frame.light_paths = static_cast<st_u32>(static_cast<std::size_t>(scene.film.width) * scene.film.height);
    const cl::Context& ctx = device.context();
    cl::CommandQueue& queue = device.queue();
    const std::size_t pixels = static_cast<std::size_t>(result.width) * static_cast<std::size_t>(result.height);
    const std::size_t accum_floats = pixels * static_cast<std::size_t>(lanes);
    const std::size_t global = padded_global_size(pixels * static_cast<std::size_t>(groups));

    cl::Buffer frame(ctx, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, sizeof(StFrame), const_cast<StFrame*>(&packed.frame));
    cl::Buffer shapes = input_buffer(ctx, packed.shapes);
    cl::Buffer materials = input_buffer(ctx, packed.materials);
    cl::Buffer lights = input_buffer(ctx, packed.point_lights);
    cl::Buffer planes = input_buffer(ctx, packed.planes);
    cl::Buffer triangles = input_buffer(ctx, packed.triangles);
    cl::Buffer normals = input_buffer(ctx, packed.normals);
    cl::Buffer nodes = input_buffer(ctx, packed.bvh_nodes);
    cl::Buffer beams = input_buffer(ctx, packed.beam_lights);
    cl::Buffer emitters = input_buffer(ctx, packed.emitters);
    cl::Buffer shape_emitter = input_buffer(ctx, packed.shape_emitter);
    const std::size_t spectrum_rows = std::max<std::size_t>(1, packed.spectra.size());
    cl::Buffer spectra(ctx, CL_MEM_READ_ONLY, spectrum_rows * static_cast<std::size_t>(lanes) * sizeof(float));
    cl::Buffer half_a(ctx, CL_MEM_READ_WRITE, accum_floats * sizeof(float));
    cl::Buffer half_b(ctx, CL_MEM_READ_WRITE, accum_floats * sizeof(float));
    cl::Buffer counters(ctx, CL_MEM_READ_WRITE, global * sizeof(StCounters));
    std::vector<float> weights(static_cast<std::size_t>(lanes) * 3);
    const auto lane_weights = bins.lane_xyz_weights();
    for (int l = 0; l < lanes; ++l)
        for (int k = 0; k < 3; ++k) weights[static_cast<std::size_t>(l) * 3 + k] = lane_weights[static_cast<std::size_t>(l)][k];
    cl::Buffer xyz_weights = input_buffer(ctx, weights);
    cl::Buffer xyz_halves(ctx, CL_MEM_WRITE_ONLY, pixels * 6 * sizeof(float));
    // Light tracing splats into 64-bit fixed point (deterministic), moved into the half-image of the
    // pass after each pass; the other integrators write their half-image directly.
    cl::Buffer splats(ctx, CL_MEM_READ_WRITE, light_tracing ? accum_floats * sizeof(cl_long) : sizeof(cl_long));
    cl::Buffer light_cdf =
        input_buffer(ctx, light_selection_cdf(scene, packed, bins, features.integrator == Integrator::Light));

    cl::Kernel move_splats;
    for (Part& part : parts) {
        cl::Kernel& k = part.kernel;
        k.setArg(0, frame);
        k.setArg(1, shapes);
        k.setArg(2, materials);
        k.setArg(3, lights);
        k.setArg(4, spectra);
        k.setArg(6, counters);
        k.setArg(9, planes);
        k.setArg(10, triangles);
        k.setArg(11, normals);
        k.setArg(12, nodes);
        if (part.features.integrator == Integrator::Path) {
            k.setArg(13, emitters);
            k.setArg(14, shape_emitter);
        }
        if (part.splats) {
            k.setArg(5, splats);
            k.setArg(13, beams);
            k.setArg(14, light_cdf);
            k.setArg(15, emitters);
            move_splats = cl::Kernel(part.built.program, "splats_to_accumulator");
            move_splats.setArg(0, splats);
            move_splats.setArg(2, static_cast<cl_uint>(accum_floats));
            move_splats.setArg(3, static_cast<float>(1.0 / (ST_SPLAT_SCALE * static_cast<double>(packed.frame.light_paths))));
        }
    }
    if (light_tracing) queue.enqueueFillBuffer(splats, static_cast<cl_long>(0), 0, accum_floats * sizeof(cl_long));
    // Binds the pass: its half-image (even samples A, odd B), sample index and sub-pixel position.
    auto bind_pass = [&](Part& part, const cl::Buffer& half, int sample, cl_float2 sub) {
        if (!part.splats) part.kernel.setArg(5, half);
        part.kernel.setArg(7, static_cast<cl_uint>(sample));
        part.kernel.setArg(8, sub);
    };
    cl::Kernel reduce(parts.front().built.program, "halves_to_xyz");
    reduce.setArg(0, half_a);
    reduce.setArg(1, half_b);
    reduce.setArg(2, xyz_weights);
    reduce.setArg(3, static_cast<cl_uint>(pixels));
    reduce.setArg(4, static_cast<cl_uint>(lanes));
    reduce.setArg(5, xyz_halves);

    // One launch of each kernel at its real global size before the clock starts: PoCL compiles
    // work-group functions on first launch (specialised by grid size), which is build time, not
    // render time. The kernels get a frame of zero pixels and particles: every work-item returns.
    {
        const auto warm = Clock::now();
        StFrame empty = packed.frame;
        empty.width = 0;
        empty.light_paths = 0;
        cl::Buffer empty_frame(ctx, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, sizeof(StFrame), &empty);
        for (Part& part : parts) {
            part.kernel.setArg(0, empty_frame);
            bind_pass(part, half_a, 0, cl_float2{{0.5f, 0.5f}});
            queue.enqueueNDRangeKernel(part.kernel, cl::NullRange, cl::NDRange(global), cl::NDRange(kLocalSize));
        }
        reduce.setArg(3, static_cast<cl_uint>(0));
        queue.enqueueNDRangeKernel(reduce, cl::NullRange, cl::NDRange(padded_global_size(pixels)), cl::NDRange(kLocalSize));
        queue.finish();
        for (Part& part : parts) part.kernel.setArg(0, frame);
        reduce.setArg(3, static_cast<cl_uint>(pixels));
        stats.build_seconds += seconds_since(warm);
    }
    queue.enqueueFillBuffer(half_a, 0.f, 0, accum_floats * sizeof(float));
    queue.enqueueFillBuffer(half_b, 0.f, 0, accum_floats * sizeof(float));
    queue.enqueueFillBuffer(counters, static_cast<st_u32>(0), 0, global * sizeof(StCounters));

    const std::vector<float> schedule = bins.wavelength_schedule(static_cast<std::uint32_t>(spp), scene.render.seed,
                                                                 scene.spectral.jitter);
    const std::vector<float> subpixel = subpixel_schedule(static_cast<std::uint32_t>(spp), scene.render.seed);
    std::vector<float> table;
    std::vector<float> halves(pixels * 6), xyz_a(pixels * 3), xyz_b(pixels * 3);
    auto estimate_error = [&](int samples) {
        const int n_a = (samples + 1) / 2, n_b = samples / 2;
        if (n_b < 1) return -1.0;
        queue.enqueueNDRangeKernel(reduce, cl::NullRange, cl::NDRange(padded_global_size(pixels)), cl::NDRange(kLocalSize));
        queue.enqueueReadBuffer(xyz_halves, CL_TRUE, 0, halves.size() * sizeof(float), halves.data());
        for (std::size_t p = 0; p < pixels; ++p)
            for (int k = 0; k < 3; ++k) {
                xyz_a[p * 3 + k] = halves[p * 6 + k];
                xyz_b[p * 3 + k] = halves[p * 6 + 3 + k];
            }
        return relative_error_from_halves(xyz_a, xyz_b, n_a, n_b);
    };

    const auto start = Clock::now();
    auto last_checkpoint = start;
    int samples = 0;
    stats.stop_reason = "samples";
    while (samples < spp) {
        packed.tabulate_spectra(bins, schedule.data() + static_cast<std::size_t>(samples) * static_cast<std::size_t>(lanes),
                                table);
        queue.enqueueWriteBuffer(spectra, CL_TRUE, 0, table.size() * sizeof(float), table.data());
        const cl::Buffer& half = samples % 2 == 0 ? half_a : half_b;
        const cl_float2 sub{{subpixel[2 * static_cast<std::size_t>(samples)], subpixel[2 * static_cast<std::size_t>(samples) + 1]}};
        for (Part& part : parts) {
            bind_pass(part, half, samples, sub);
            queue.enqueueNDRangeKernel(part.kernel, cl::NullRange, cl::NDRange(global), cl::NDRange(kLocalSize));
            if (part.splats) {
                move_splats.setArg(1, half);
                queue.enqueueNDRangeKernel(move_splats, cl::NullRange, cl::NDRange(padded_global_size(accum_floats)),
                                           cl::NDRange(kLocalSize));
            }
        }
        queue.finish();
        ++samples;
        const double elapsed = seconds_since(start);
        const bool timed_out = budget > 0 && elapsed >= budget;
        if (is_checkpoint(samples) || seconds_since(last_checkpoint) >= 1.0 || timed_out || samples == spp) {
            last_checkpoint = Clock::now();
            const double err = estimate_error(samples);
            stats.error_curve.push_back({seconds_since(start), samples, err});
            if (controls.progress) controls.progress(seconds_since(start), samples, err);
            if (target > 0 && err >= 0 && err <= target && samples < spp) {
                stats.stop_reason = "error";
                break;
            }
        }
        if (timed_out && samples < spp) {
            stats.stop_reason = "time";
            break;
        }
    }
    stats.render_seconds = seconds_since(start);
    stats.samples = samples;
    stats.relative_error = stats.error_curve.empty() ? -1 : stats.error_curve.back().relative_error;

    std::vector<StCounters> counts(global);
    queue.enqueueReadBuffer(counters, CL_TRUE, 0, global * sizeof(StCounters), counts.data());
    for (const auto& c : counts) {
        stats.rays += c.rays;
        stats.nonfinite += c.nonfinite;
        stats.dropped_branches += c.dropped;
        stats.lane_splits += c.splits;
    }
    stats.skipped_triangles = packed.skipped_triangles;

    // Map rather than copy the halves: on a CPU device that is free, and a 1080p, 64-bin render
    // would otherwise hold two more 0.5 GB copies.
    const std::size_t nb = static_cast<std::size_t>(bins.count());
    const std::size_t bytes = accum_floats * sizeof(float);
    const auto* a = static_cast<const float*>(queue.enqueueMapBuffer(half_a, CL_TRUE, CL_MAP_READ, 0, bytes));
    const auto* b = static_cast<const float*>(queue.enqueueMapBuffer(half_b, CL_TRUE, CL_MAP_READ, 0, bytes));
    result.spectral.assign(pixels * nb, 0.f);  // bins left out stay zero
    result.xyz.assign(pixels * 3, 0.f);
    const float inv = 1.0f / static_cast<float>(samples);
    const auto lane_xyz = bins.lane_xyz_weights();
    for (std::size_t p = 0; p < pixels; ++p) {
        double xyz[3] = {0, 0, 0};
        for (int l = 0; l < bins.used_lanes(); ++l) {
            const std::size_t i = p * static_cast<std::size_t>(lanes) + static_cast<std::size_t>(l);
            const float v = (a[i] + b[i]) * inv;
            // A line's integrated radiance spread over its bin: the bin's mean radiance.
            const float bin_value = bins.is_line_lane(l) ? v / static_cast<float>(bins.width()) : v;
            result.spectral[p * nb + static_cast<std::size_t>(bins.lane_bin(l))] += bin_value;
            for (int k = 0; k < 3; ++k) xyz[k] += double(v) * lane_xyz[static_cast<std::size_t>(l)][k];
        }
        for (int k = 0; k < 3; ++k) result.xyz[p * 3 + k] = static_cast<float>(xyz[k]);
    }
    queue.enqueueUnmapMemObject(half_a, const_cast<float*>(a));
    queue.enqueueUnmapMemObject(half_b, const_cast<float*>(b));
    queue.finish();
    return result;
}

}  // namespace spectrace
