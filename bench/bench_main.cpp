// spectrace benchmarks (Google Benchmark). Each benchmark renders or computes on the OpenCL
// device with manual timing; repetitions give medians, and a closing table compares rates
// measured in this same run (the machine is shared and noisy: compare ratios, quote medians).
//
//   spectrace_bench                      all benchmarks, 5 repetitions
//   spectrace_bench --benchmark_filter=Phong
//   spectrace_bench --memory             peak resident memory of a 1920x1080, 64-bin render
//   spectrace_bench --specialisation     every shipped scene: build times and speed, specialised vs generic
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
    Scene s = load_scene(std::string(SPECTRACE_SOURCE_DIR "/scenes/") + name + ".json");
    s.film.width = width;
    s.film.height = height;
    s.render.spp = spp;
    s.spectral.bins = bins;
    s.render.time_budget_s = 0;
    s.render.target_error = 0;
    return s;
}

void fma_peak(benchmark::State& state) {
    auto& dev = device();
    const auto built = dev.build("bench/fma_peak.cl", "-cl-std=CL1.2");
    cl::Kernel k(built.program, "fma_peak");
    const std::size_t global = 64 * 1024;
    const int iterations = 2000;
    cl::Buffer out(dev.context(), CL_MEM_WRITE_ONLY, global * sizeof(float));
    k.setArg(0, out);
    k.setArg(1, iterations);
    dev.queue().enqueueNDRangeKernel(k, cl::NullRange, cl::NDRange(global), cl::NDRange(kLocalSize));
    dev.queue().finish();
    for (auto _ : state) {
        const auto t0 = std::chrono::steady_clock::now();
        dev.queue().enqueueNDRangeKernel(k, cl::NullRange, cl::NDRange(global), cl::NDRange(kLocalSize));
        dev.queue().finish();
        state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    const double flop = double(global) * iterations * 8 * 16 * 2;
    state.counters["GFLOP/s"] = benchmark::Counter(flop / 1e9, benchmark::Counter::kIsIterationInvariantRate);
}

// Renders a scene and reports rays/s, samples/s and wavelength-samples/s of the render loop
// (kernel build excluded).
void render_scene(benchmark::State& state, const std::string& name, int width, int height, int spp, int bins,
                  bool generic) {
    const Scene s = scene_at(name, width, height, spp, bins);
    RenderControls c;
    c.generic = generic;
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
}

void print_summary(const MedianCollector& r) {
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
        if (name == "fma16_peak" || !c.count("Mrays/s")) continue;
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
    benchmark::Initialize(&argc, argv);
    spectrace::register_benchmarks();
    spectrace::MedianCollector reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    spectrace::print_summary(reporter);
    benchmark::Shutdown();
    return 0;
}
