// spectrace benchmarks (Google Benchmark). Each benchmark renders or computes on the OpenCL
// device with manual timing; repetitions give medians, and a closing table compares rates
// measured in this same run (the machine is shared and noisy: compare ratios, quote medians).
//
//   spectrace_bench                      all benchmarks, 5 repetitions
//   spectrace_bench --benchmark_filter=Phong
//   spectrace_bench --memory             peak resident memory of a 1920x1080, 64-bin render
//   spectrace_bench --specialisation     every shipped scene: build times and speed, specialised vs generic
//   spectrace_bench --integrators        paths and wavelength-samples per second of path, light and hybrid
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <cstring>
#include <map>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <fmt/format.h>

#include "device/device_session.h"
#include "geometry/bvh.h"
#include "geometry/mesh.h"
#include "render/pass_tables.h"
#include "render/renderer.h"
#include "scene/scene_loader.h"

extern char** environ;

namespace spectrace {
namespace {

DeviceSession& device() {
    static DeviceSession session("", "");
    return session;
}

Scene scene_at(const std::string& name, int width, int height, int spp, int bins) {
    Scene s = with_fixed_sampling(load_scene(std::string(SPECTRACE_SOURCE_DIR "/scenes/") + name + ".json"), width, height, spp);
    s.spectral.bins = bins;
    return s;
}

// Launches kernel k over `global` work-items once to warm up, then once per iteration, timed.
void time_launches(benchmark::State& state, cl::Kernel& k, std::size_t global) {
    auto& dev = device();
    dev.queue().enqueueNDRangeKernel(k, cl::NullRange, cl::NDRange(global), cl::NDRange(kLocalSize));
    dev.queue().finish();
    for (auto _ : state) {
        const auto t0 = std::chrono::steady_clock::now();
        dev.queue().enqueueNDRangeKernel(k, cl::NullRange, cl::NDRange(global), cl::NDRange(kLocalSize));
        dev.queue().finish();
        state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
}

// Times a loop kernel of kernels/bench/ with the arguments (out, iterations): a float per work-item.
void time_loop_kernel(benchmark::State& state, const char* file, const char* kernel_name, std::size_t global,
                      int iterations) {
    auto& dev = device();
    const auto built = dev.build(file, "-cl-std=CL1.2");
    cl::Kernel k(built.program, kernel_name);
    cl::Buffer out(dev.context(), CL_MEM_WRITE_ONLY, global * sizeof(float));
    k.setArg(0, out);
    k.setArg(1, iterations);
    time_launches(state, k, global);
}

void fma_peak(benchmark::State& state) {
    const std::size_t global = 64 * 1024;
    const int iterations = 2000;
    time_loop_kernel(state, "bench/fma_peak.cl", "fma_peak", global, iterations);
    const double flop = double(global) * iterations * 8 * 16 * 2;
    state.counters["GFLOP/s"] = benchmark::Counter(flop / 1e9, benchmark::Counter::kIsIterationInvariantRate);
}

// A texture's bilinear lookups (kernels/bench/texel_fetch.cl): from a buffer as the renderer
// does, from an OpenCL image read four times, or once with the image's linear filter. Reports
// nanoseconds per lookup on the whole device.
void texel_fetch(benchmark::State& state, const char* kernel_name, bool image) {
    auto& dev = device();
    const auto built = dev.build("bench/texel_fetch.cl", "-cl-std=CL1.2");
    cl::Kernel k(built.program, kernel_name);
    constexpr cl_uint w = 1024, h = 1024, lookups = 64;
    constexpr std::size_t global = 256 * 1024;
    std::vector<float> texels(std::size_t{w} * h * 4);
    for (std::size_t i = 0; i < texels.size(); ++i) texels[i] = static_cast<float>((i * 2654435761u) % 1000) * 1e-3f;
    cl::Buffer buffer(dev.context(), CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, texels.size() * sizeof(float), texels.data());
    cl::Image2D picture;
    if (image) {
        picture = cl::Image2D(dev.context(), CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, cl::ImageFormat(CL_RGBA, CL_FLOAT), w, h, 0,
                              texels.data());
        k.setArg(0, picture);
    } else {
        k.setArg(0, buffer);
    }
    cl::Buffer out(dev.context(), CL_MEM_WRITE_ONLY, global * sizeof(float));
    k.setArg(1, w);
    k.setArg(2, h);
    k.setArg(3, lookups);
    k.setArg(4, out);
    time_launches(state, k, global);
    state.counters["ns/lookup"] = benchmark::Counter(double(global) * lookups * 1e-9,
                                                     benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// One form of the built-in maths the sampling code chooses between (kernels/bench/builtin_maths.cl):
// nanoseconds per call on the whole device (the loop's own cost included: subtract loop1/loop16).
void builtin_maths(benchmark::State& state, const char* kernel_name) {
    constexpr std::size_t global = 16 * 1024;
    constexpr int calls = 256;
    time_loop_kernel(state, "bench/builtin_maths.cl", kernel_name, global, calls);
    state.counters["ns/call"] = benchmark::Counter(double(global) * calls * 1e-9,
                                                   benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// Renders a scene and reports rays/s, samples/s and wavelength-samples/s of the render loop
// (kernel build excluded).
void render_scene(benchmark::State& state, const std::string& name, int width, int height, int spp, int bins,
                  bool generic, int lane_width = 16) {
    const Scene s = scene_at(name, width, height, spp, bins);
    RenderControls c;
    c.generic = generic;
    c.lane_width = lane_width;
    render(device(), s, c);  // warm the kernel cache
    double rays = 0, seconds = 0;
    for (auto _ : state) {
        const RenderResult r = render(device(), s, c);
        state.SetIterationTime(r.stats.render_seconds);
        rays += double(r.stats.rays);
        seconds += r.stats.render_seconds;
    }
    const double samples = double(width) * height * spp * double(state.iterations());
    state.counters["Mrays/s"] = rays / seconds / 1e6;
    state.counters["Msamples/s"] = samples / seconds / 1e6;
    state.counters["Mwl-samples/s"] = samples * bins / seconds / 1e6;
}

// A UV sphere of about `triangles` triangles, radius 1 at the origin.
TriangleMesh uv_sphere(int triangles) {
    const int rings = static_cast<int>(std::sqrt(triangles / 2.0)), segments = rings;
    TriangleMesh m;
    for (int i = 0; i <= rings; ++i)
        for (int j = 0; j <= segments; ++j) {
            const double th = M_PI * i / rings, ph = 2 * M_PI * j / segments;
            m.positions.push_back({std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph)});
        }
    for (int i = 0; i < rings; ++i)
        for (int j = 0; j < segments; ++j) {
            const int a = i * (segments + 1) + j, b = a + segments + 1;
            m.triangles.push_back({a, b, a + 1});
            m.triangles.push_back({a + 1, b, b + 1});
        }
    drop_degenerate_triangles(m);  // the poles' slivers
    return m;
}

// phong-spheres with its spheres replaced by one 100 000-triangle mesh of the same extent.
Scene mesh_scene(int width, int height, int spp) {
    Scene s = scene_at("phong-spheres", width, height, spp, 16);
    Shape mesh;
    mesh.kind = ShapeKind::Mesh;
    mesh.material = s.shapes[1].material;
    mesh.mesh = uv_sphere(100000);
    Transform t = then(Transform::scale({2.4, 0.8, 0.8}), Transform::translate({0, 0.8, 0.3}));
    transform_mesh(mesh.mesh, t);
    s.shapes = {s.shapes[0], mesh};
    return s;
}

// A glass sphere over the checkerboard of dispersion-spheres: constant index (lanes share one
// ray) or N-SF11 (lanes split at the first interface).
Scene glass_scene(bool dispersive, int width, int height, int spp) {
    Scene s = scene_at("dispersion-spheres", width, height, spp, 16);
    std::vector<Shape> shapes = {s.shapes[1], s.shapes[3]};  // the SF11 sphere and the board
    if (!dispersive) {
        Material glass = s.materials[static_cast<std::size_t>(shapes[0].material)];
        s.media.push_back(Medium{"constant", IorModel{}, std::nullopt});
        s.media.back().ior.value = 1.7847;
        glass.as<DielectricMaterial>()->inside = static_cast<int>(s.media.size() - 1);
        s.materials.push_back(glass);
        shapes[0].material = static_cast<int>(s.materials.size() - 1);
    }
    s.shapes = shapes;
    return s;
}

void render_built(benchmark::State& state, const Scene& s) {
    render(device(), s);
    double rays = 0, seconds = 0, samples = 0;
    for (auto _ : state) {
        const RenderResult r = render(device(), s);
        state.SetIterationTime(r.stats.render_seconds);
        rays += double(r.stats.rays);
        seconds += r.stats.render_seconds;
        samples += double(r.width) * r.height * r.stats.samples;
    }
    state.counters["Mrays/s"] = rays / seconds / 1e6;
    state.counters["Msamples/s"] = samples / seconds / 1e6;
    state.counters["Mwl-samples/s"] = samples * s.spectral.bins / seconds / 1e6;
}

void bvh_build(benchmark::State& state) {
    const TriangleMesh m = uv_sphere(100000);
    BvhInput in;
    for (const auto& t : m.triangles) in.triangles.push_back({m.positions[t[0]], m.positions[t[1]], m.positions[t[2]]});
    for (auto _ : state) {
        const auto t0 = std::chrono::steady_clock::now();
        const Bvh b = build_bvh(in);
        benchmark::DoNotOptimize(b.nodes.data());
        state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    state.counters["triangles"] = double(in.triangles.size());
}

// The host's part of every pass: the spectra and colour weights of all wavelength sets at the
// pass's wavelengths (render/pass_tables.h), which the device waits for.
void pass_tables(benchmark::State& state, const std::string& name) {
    const Scene s = scene_at(name, 240, 136, 16, 16);
    const RenderPlan plan = plan_render(s, RenderControls{});
    PackedScene packed = pack_scene(s, plan.kernels.bins.lane_groups(), plan.kernels.bins.used_lanes());
    packed.frame.wavelength_sets = static_cast<st_u32>(wavelength_sets(s));
    std::uint32_t sample = 0;
    PassTables t;
    for (auto _ : state) {
        const auto t0 = std::chrono::steady_clock::now();
        tabulate_pass(packed, plan.kernels.bins, s.render.seed, true, sample++, t);
        benchmark::DoNotOptimize(t.spectra.data());
        state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    state.counters["spectra"] = double(packed.spectra.size());
}

// Collects the median of every counter so the closing table can compare them.
class MedianCollector : public benchmark::ConsoleReporter {
public:
    std::map<std::string, std::map<std::string, double>> medians;
    void ReportRuns(const std::vector<Run>& runs) override {
        ConsoleReporter::ReportRuns(runs);
        for (const auto& r : runs)
            if (r.run_type == Run::RT_Aggregate && r.aggregate_name == "median")
                for (const auto& [k, v] : r.counters) medians[r.run_name.function_name][k] = v.value;
    }
};

// Runs `spectrace render` at 1920x1080 with 64 bins in a child process and reports its peak
// resident set size from wait4().
int measure_memory() {
    const std::string out = "/tmp/spectrace-bench-memory.exr";
    std::vector<std::string> args = {SPECTRACE_BINARY, "render", SPECTRACE_SOURCE_DIR "/scenes/phong-spheres.json",
                                     "-o", out, "--width", "1920", "--height", "1080", "--bins", "64", "--spp", "2"};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid;
    if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) {
        fmt::print(stderr, "cannot start {}\n", argv[0]);
        return 1;
    }
    int status = 0;
    rusage usage{};
    wait4(pid, &status, 0, &usage);
    std::remove(out.c_str());
    const double gib = usage.ru_maxrss / (1024.0 * 1024.0);
    fmt::print("\npeak resident memory, 1920x1080, 64 bins, 2 spp: {:.2f} GiB ({} KiB) -- limit 4 GiB: {}\n", gib,
               usage.ru_maxrss, gib <= 4.0 ? "fits" : "EXCEEDED");
    return WIFEXITED(status) && WEXITSTATUS(status) == 0 && gib <= 4.0 ? 0 : 1;
}

// For every shipped scene: cold and warm kernel build times and samples per second, specialised
// against generic. Cold builds compile from source with both caches off (PoCL's is disabled for
// this process); warm builds load spectrace's cached binary. Medians of 5 renders.
int measure_specialisation() {
    setenv("POCL_KERNEL_CACHE", "0", 1);  // before the first OpenCL call of this process
    const std::string cache = "/tmp/spectrace-bench-cache";
    std::filesystem::remove_all(cache);
    DeviceSession cold("", "off");
    DeviceSession warm("", cache);
    cold.build("bench/fma_peak.cl", "-cl-std=CL1.2");  // the process's first compile pays LLVM's start-up
    std::vector<std::string> scenes;
    for (const auto& e : std::filesystem::directory_iterator(SPECTRACE_SOURCE_DIR "/scenes"))
        if (e.path().extension() == ".json") scenes.push_back(e.path().stem().string());
    std::sort(scenes.begin(), scenes.end());
    fmt::print("{:<22} {:<12} {:>9} {:>10} {:>12} {:>13} {:>9}\n", "scene", "kernel", "bins", "cold (s)", "warm (s)",
               "Msamples/s", "speed-up");
    for (const auto& name : scenes) {
        Scene s = load_scene(std::string(SPECTRACE_SOURCE_DIR "/scenes/") + name + ".json");
        s.render.spp = std::min(s.render.spp, 16);
        s.render.time_budget_s = 0;
        s.render.target_error = 0;
        double rate[2] = {0, 0};
        for (int generic = 0; generic < 2; ++generic) {
            RenderControls c;
            c.generic = generic != 0;
            const RenderResult first = render(cold, s, c);
            render(warm, s, c);  // fills the warm cache
            std::vector<double> builds, rates;
            for (int i = 0; i < 5; ++i) {
                const RenderResult r = render(warm, s, c);
                builds.push_back(r.stats.build_seconds);
                rates.push_back(double(r.width) * r.height * r.stats.samples / r.stats.render_seconds / 1e6);
            }
            std::sort(builds.begin(), builds.end());
            std::sort(rates.begin(), rates.end());
            rate[generic] = rates[2];
            fmt::print("{:<22} {:<12} {:>9} {:>10.3f} {:>12.4f} {:>13.2f} {:>9}\n", name,
                       generic ? "generic" : "specialised",
                       fmt::format("{}/{}", first.bins.active().size(), first.bins.count()), first.stats.build_seconds,
                       builds[2], rates[2], generic ? fmt::format("{:.2f}x", rate[0] / rate[1]) : "");
        }
    }
    return 0;
}

// Paths per second (camera samples for path, particles for light, both for hybrid: one of each
// per pixel and pass) and wavelength-samples per second (paths times traced lanes) of each
// integrator on issue 4's scenes and the material demos, at their own resolution and 4 spp.
// Medians of 5 renders after a warm-up render (kernel built and cached); the error is the
// estimated relative error after those 4 passes.
int measure_integrators() {
    const char* scenes[] = {"newton-prism", "laser-prism", "cornell-spectral", "rear-projection", "retroreflector"};
    const std::pair<Integrator, const char*> integrators[] = {
        {Integrator::Path, "path"}, {Integrator::Light, "light"}, {Integrator::Hybrid, "hybrid"}};
    fmt::print("{:<18} {:<8} {:>12} {:>11} {:>20} {:>9}\n", "scene", "part", "Mpaths/s", "Mrays/s", "Mwl-samples/s", "error");
    for (const char* name : scenes)
        for (const auto& [integrator, label] : integrators) {
            Scene s = load_scene(std::string(SPECTRACE_SOURCE_DIR "/scenes/") + name + ".json");
            s.render.integrator = integrator;
            s.render.spp = 4;
            s.render.time_budget_s = 0;
            s.render.target_error = 0;
            render(device(), s);  // builds and caches the kernels
            std::vector<double> paths, rays, lanes;
            double error = 0;
            for (int i = 0; i < 5; ++i) {
                const RenderResult r = render(device(), s);
                const double t = std::max(r.stats.render_seconds, 1e-9);
                const double p = double(r.width) * r.height * r.stats.samples / t;
                paths.push_back(p / 1e6);
                rays.push_back(double(r.stats.rays) / t / 1e6);
                lanes.push_back(p * r.bins.used_lanes() / 1e6);
                error = r.stats.relative_error;  // the same every time: a render is deterministic for its seed
            }
            for (auto* v : {&paths, &rays, &lanes}) std::sort(v->begin(), v->end());
            fmt::print("{:<18} {:<8} {:>12.3f} {:>11.2f} {:>20.1f} {:>8.2f}%\n", name, label, paths[2], rays[2], lanes[2],
                       error * 100);
        }
    return 0;
}

void register_benchmarks() {
    auto fixed = [](benchmark::internal::Benchmark* b) {
        b->UseManualTime()->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true)->Iterations(3);
    };
    fixed(benchmark::RegisterBenchmark("fma16_peak", fma_peak));
    fixed(benchmark::RegisterBenchmark("phong_spheres_640x400_16bins", [](benchmark::State& s) {
        render_scene(s, "phong-spheres", 640, 400, 16, 16, false);
    }));
    fixed(benchmark::RegisterBenchmark("phong_spheres_640x400_64bins", [](benchmark::State& s) {
        render_scene(s, "phong-spheres", 640, 400, 4, 64, false);
    }));
    fixed(benchmark::RegisterBenchmark("phong_spheres_640x400_1lane", [](benchmark::State& s) {
        render_scene(s, "phong-spheres", 640, 400, 16, 1, false, 1);
    }));
    fixed(benchmark::RegisterBenchmark("mesh_100k_640x400_16bins", [](benchmark::State& s) {
        render_built(s, mesh_scene(640, 400, 8));
    }));
    fixed(benchmark::RegisterBenchmark("glass_shared_lanes_320x180", [](benchmark::State& s) {
        render_built(s, glass_scene(false, 320, 180, 8));
    }));
    fixed(benchmark::RegisterBenchmark("glass_dispersed_lanes_320x180", [](benchmark::State& s) {
        render_built(s, glass_scene(true, 320, 180, 8));
    }));
    fixed(benchmark::RegisterBenchmark("bvh_build_100k", bvh_build));
    fixed(benchmark::RegisterBenchmark("texel_fetch_buffer", [](benchmark::State& s) { texel_fetch(s, "texel_fetch_buffer", false); }));
    fixed(benchmark::RegisterBenchmark("texel_fetch_image", [](benchmark::State& s) { texel_fetch(s, "texel_fetch_image", true); }));
    fixed(benchmark::RegisterBenchmark("texel_fetch_image_linear",
                                       [](benchmark::State& s) { texel_fetch(s, "texel_fetch_image_linear", true); }));
    for (const char* name : {"loop1", "sincos_2pi_u1", "sinpi_cospi_2u1", "pow1", "powr1", "exp2_log2_1", "atan2_1", "atan2pi_1",
                             "acos1", "acospi1", "fmod1", "int_remainder1", "loop16", "sincos_2pi_u16", "sinpi_cospi_2u16", "pow16",
                             "exp2_log2_16"})
        fixed(benchmark::RegisterBenchmark((std::string("maths_") + name).c_str(),
                                           [name](benchmark::State& s) { builtin_maths(s, name); }));
    for (const char* name : {"lambert-d65", "phong-spheres", "dispersion-spheres"})
        benchmark::RegisterBenchmark((std::string("pass_tables_") + name).c_str(), [name](benchmark::State& s) { pass_tables(s, name); })
            ->UseManualTime()->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true)->Iterations(50);
}

void print_summary_table(const MedianCollector& r);

void print_ratio(const std::map<std::string, std::map<std::string, double>>& m, const char* what, const char* a,
                 const char* b, const char* counter, const char* target) {
    const auto ia = m.find(a), ib = m.find(b);
    if (ia == m.end() || ib == m.end()) return;
    fmt::print("  {:<58} {:>6.2f}x   {}\n", what, ia->second.at(counter) / ib->second.at(counter), target);
}

void print_summary(const MedianCollector& r) {
    const auto& m = r.medians;
    print_summary_table(r);
    fmt::print("\nratios (same run)\n");
    print_ratio(m, "cost per ray, 16 lanes over 1 lane (phong-spheres)", "phong_spheres_640x400_1lane",
                "phong_spheres_640x400_16bins", "Mrays/s", "target <= 1.3x");
    print_ratio(m, "cost per sample, lanes dispersed over shared (glass sphere)", "glass_shared_lanes_320x180",
                "glass_dispersed_lanes_320x180", "Msamples/s", "");
    print_ratio(m, "rays/s, spheres over the 100k-triangle mesh", "phong_spheres_640x400_16bins", "mesh_100k_640x400_16bins",
                "Mrays/s", "");
    // The built-ins' own cost, the loop's taken off (kernels/common.cl, sin_turn and pow_positive).
    const auto net_ratio = [&](const char* what, const char* a, const char* b, const char* loop) {
        const auto ia = m.find(a), ib = m.find(b), il = m.find(loop);
        if (ia == m.end() || ib == m.end() || il == m.end()) return;
        const double l = il->second.at("ns/call");
        fmt::print("  {:<58} {:>6.2f}x\n", what, (ia->second.at("ns/call") - l) / (ib->second.at("ns/call") - l));
    };
    net_ratio("sincos(2 pi u) over sinpi(2u) + cospi(2u), float", "maths_sincos_2pi_u1", "maths_sinpi_cospi_2u1", "maths_loop1");
    net_ratio("sincos(2 pi u) over sinpi(2u) + cospi(2u), float16", "maths_sincos_2pi_u16", "maths_sinpi_cospi_2u16",
              "maths_loop16");
    net_ratio("pow(u, 37) over exp2(37 log2 u), float", "maths_pow1", "maths_exp2_log2_1", "maths_loop1");
    net_ratio("powr(u, 37) over exp2(37 log2 u), float", "maths_powr1", "maths_exp2_log2_1", "maths_loop1");
    net_ratio("pow(u, 37) over exp2(37 log2 u), float16", "maths_pow16", "maths_exp2_log2_16", "maths_loop16");
    net_ratio("atan2(a, b) / 2 pi over atan2pi(a, b) / 2, float", "maths_atan2_1", "maths_atan2pi_1", "maths_loop1");
    net_ratio("acos(y) / pi over acospi(y), float", "maths_acos1", "maths_acospi1", "maths_loop1");
    net_ratio("(int)fmod(f, n) over (int)f % n, float", "maths_fmod1", "maths_int_remainder1", "maths_loop1");
}

void print_summary_table(const MedianCollector& r) {
    const auto& m = r.medians;
    const auto peak = m.find("fma16_peak");
    if (peak == m.end()) return;
    const double gflops = peak->second.at("GFLOP/s");
    const unsigned cores = std::max(1u, device().entry().device.getInfo<CL_DEVICE_MAX_COMPUTE_UNITS>());
    fmt::print("\nsummary (medians of this run; device {} with {} compute units)\n", device().entry().name, cores);
    fmt::print("  {:<34} {:>12} {:>14} {:>18} {:>14}\n", "benchmark", "Mrays/s", "Mrays/s/core", "Mwl-samples/s",
               "wl-samples/FLOP");
    fmt::print("  {:<34} {:>12} {:>14} {:>18} {:>14}\n", "fma16_peak", "-", "-", fmt::format("{:.0f} GFLOP/s", gflops), "-");
    for (const auto& [name, c] : m) {
        if (name == "fma16_peak" || !c.count("Mrays/s")) continue;  // bvh_build has no rays
        fmt::print("  {:<34} {:>12.2f} {:>14.2f} {:>18.1f} {:>14.2e}\n", name, c.at("Mrays/s"), c.at("Mrays/s") / cores,
                   c.at("Mwl-samples/s"), c.at("Mwl-samples/s") * 1e6 / (gflops * 1e9));
    }
}

}  // namespace
}  // namespace spectrace

int main(int argc, char** argv) {
    for (int i = 1; i < argc; ++i)
        if (std::strcmp(argv[i], "--memory") == 0) return spectrace::measure_memory();
        else if (std::strcmp(argv[i], "--specialisation") == 0) return spectrace::measure_specialisation();
        else if (std::strcmp(argv[i], "--integrators") == 0) return spectrace::measure_integrators();
    // Interleave the repetitions of different benchmarks in random order, so the machine's drift
    // (it is shared) does not favour whichever benchmark ran first.
    std::vector<char*> args(argv, argv + argc);
    std::string interleave = "--benchmark_enable_random_interleaving=true";
    args.push_back(interleave.data());
    argc = static_cast<int>(args.size());
    argv = args.data();
    benchmark::Initialize(&argc, argv);
    spectrace::register_benchmarks();
    spectrace::MedianCollector reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    spectrace::print_summary(reporter);
    benchmark::Shutdown();
    return 0;
}
