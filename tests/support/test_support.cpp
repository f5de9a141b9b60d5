#include "test_support.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sys/wait.h>

#include "render/renderer.h"
#include "scene/scene_loader.h"

namespace spectrace::support {

DeviceSession& device() {
    static DeviceSession session("", SPECTRACE_TEST_CACHE_DIR);
    return session;
}

Scene scene_from_json(const std::string& json) { return parse_scene(json, "<test>"); }

Scene shipped_scene(const std::string& name, int width, int height, int spp) {
    return with_fixed_sampling(load_scene(std::string(SPECTRACE_SOURCE_DIR "/scenes/") + name + ".json"), width, height, spp);
}

CommandResult run_spectrace(const std::string& args, const std::string& env) {
    const std::string cmd = env + (env.empty() ? "" : " ") + "'" SPECTRACE_BINARY "' " + args + " 2>&1";
    CommandResult r;
    std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
    if (!pipe) return r;
    std::array<char, 4096> buf;
    while (std::fgets(buf.data(), buf.size(), pipe.get())) r.output += buf.data();
    const int status = pclose(pipe.release());
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

MeanAndError pixel_mean(const RenderResult& r) {
    const std::size_t bins = static_cast<std::size_t>(r.bins.count()), pixels = r.spectral.size() / bins;
    std::vector<double> v(pixels, 0.0);
    for (std::size_t p = 0; p < pixels; ++p) {
        for (std::size_t b = 0; b < bins; ++b) v[p] += r.spectral[p * bins + b];
        // A line counts as its radiance spread over its bin.
        const std::size_t nl = r.bins.lines().size();
        for (std::size_t l = 0; l < nl; ++l) v[p] += r.lines[p * nl + l] / r.bins.width();
        v[p] /= double(bins);
    }
    double m = 0, s2 = 0;
    for (double x : v) m += x / double(pixels);
    for (double x : v) s2 += (x - m) * (x - m) / double(pixels - 1);
    return {m, std::sqrt(s2 / double(pixels))};
}

double image_mean_luminance(const std::vector<float>& xyz) {
    double m = 0;
    for (std::size_t i = 1; i < xyz.size(); i += 3) m += xyz[i];
    return m / double(xyz.size() / 3);
}

SeedStatistics over_seeds(Scene scene, int seeds) {
    std::vector<double> m;
    SeedStatistics s;
    for (int seed = 1; seed <= seeds; ++seed) {
        scene.render.seed = static_cast<std::uint32_t>(seed);
        const RenderResult r = render(device(), scene);
        m.push_back(image_mean_luminance(r.xyz));
        s.relative_error += r.stats.relative_error / seeds;
    }
    double var = 0;
    for (double x : m) s.mean += x / seeds;
    for (double x : m) var += (x - s.mean) * (x - s.mean) / (seeds - 1);
    s.standard_error = std::sqrt(var / seeds);
    return s;
}

SeedStatistics over_seeds(Scene scene, Integrator integrator) {
    scene.render.integrator = integrator;
    return over_seeds(std::move(scene));
}

::testing::AssertionResult same_mean(const SeedStatistics& a, const SeedStatistics& b) {
    const double tolerance = 4 * std::hypot(a.standard_error, b.standard_error) + 1e-3 * a.mean;
    auto result = std::abs(a.mean - b.mean) < tolerance ? ::testing::AssertionSuccess() : ::testing::AssertionFailure();
    return result << a.mean << " +- " << a.standard_error << " vs " << b.mean << " +- " << b.standard_error
                  << " (tolerance " << tolerance << ")";
}

std::string temp_folder(const std::string& name) {
    const auto dir = std::filesystem::path(SPECTRACE_TEST_TMP_DIR) / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir.string();
}

bool refract(Vec3 d, Vec3 n, double eta, Vec3* out, double* transmittance) {
    const double ci = -dot(d, n), c2 = 1 - eta * eta * (1 - ci * ci);
    if (c2 < 0) return false;
    const double ct = std::sqrt(c2);
    if (transmittance) {
        const double rs = (eta * ci - ct) / (eta * ci + ct), rp = (ci - eta * ct) / (ci + eta * ct);
        *transmittance *= 1 - (rs * rs + rp * rp) / 2;
    }
    *out = normalize(d * eta + n * (eta * ci - ct));
    return true;
}

}  // namespace spectrace::support
