#include "test_support.h"

#include <OpenImageIO/imageio.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sys/wait.h>

#include <fmt/format.h>

#include "render/renderer.h"
#include "scene/scene_loader.h"
#include "spectral/cie.h"
#include "util/temporary_file.h"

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

std::array<double, 3> image_mean_rgb(const RenderResult& r) {
    std::array<double, 3> xyz{0, 0, 0};
    const std::size_t pixels = r.xyz.size() / 3;
    for (std::size_t p = 0; p < pixels; ++p)
        for (int k = 0; k < 3; ++k) xyz[k] += r.xyz[3 * p + k] / static_cast<double>(pixels);
    return cie::xyz_to_linear_rec709(xyz);
}

std::vector<double> block_sums(const RenderResult& r) {
    std::vector<double> out(kBlocks * kBlocks * 3, 0.0);
    for (int y = 0; y < r.height; ++y)
        for (int x = 0; x < r.width; ++x) {
            const int b = (y * kBlocks / r.height) * kBlocks + x * kBlocks / r.width;
            for (int c = 0; c < 3; ++c)
                out[static_cast<std::size_t>(b * 3 + c)] += r.xyz[static_cast<std::size_t>((y * r.width + x) * 3 + c)];
        }
    return out;
}

OverSeeds over_seed_values(const std::vector<std::vector<double>>& per_seed) {
    OverSeeds st;
    st.seeds = static_cast<int>(per_seed.size());
    const std::size_t n = per_seed.front().size();
    const double k = st.seeds;
    st.mean.assign(n, 0.0);
    st.variance_of_mean.assign(n, 0.0);
    for (const auto& r : per_seed)
        for (std::size_t i = 0; i < n; ++i) st.mean[i] += r[i] / k;
    for (const auto& r : per_seed)
        for (std::size_t i = 0; i < n; ++i) st.variance_of_mean[i] += (r[i] - st.mean[i]) * (r[i] - st.mean[i]) / ((k - 1) * k);
    return st;
}

SeedStatistics over_seeds(Scene scene, int seeds) {
    std::vector<double> m;
    std::vector<std::vector<double>> blocks;
    SeedStatistics s;
    for (int seed = 1; seed <= seeds; ++seed) {
        scene.render.seed = static_cast<std::uint32_t>(seed);
        const RenderResult r = render(device(), scene);
        m.push_back(image_mean_luminance(r.xyz));
        blocks.push_back(block_sums(r));
        s.relative_error += r.stats.relative_error / seeds;
    }
    double var = 0;
    for (double x : m) s.mean += x / seeds;
    for (double x : m) var += (x - s.mean) * (x - s.mean) / (seeds - 1);
    s.standard_error = std::sqrt(var / seeds);
    s.blocks = over_seed_values(blocks);
    return s;
}

SeedStatistics over_seeds(Scene scene, Integrator integrator) {
    scene.render.integrator = integrator;
    return over_seeds(std::move(scene));
}

namespace {

// The regularised incomplete beta function I_x(a, b), by its continued fraction (modified Lentz).
double incomplete_beta(double a, double b, double x) {
    if (x <= 0) return 0;
    if (x >= 1) return 1;
    if (x > (a + 1) / (a + b + 2)) return 1 - incomplete_beta(b, a, 1 - x);
    const double front = std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x)) / a;
    const double tiny = 1e-300;
    double f = 1, c = 1, d = 0;
    for (int i = 0; i <= 400; ++i) {
        const int m = i / 2;
        double num = 1;
        if (i > 0) num = i % 2 ? -((a + m) * (a + b + m) * x) / ((a + 2 * m) * (a + 2 * m + 1))
                               : (m * (b - m) * x) / ((a + 2 * m - 1) * (a + 2 * m));
        d = 1 + num * d;
        d = std::abs(d) < tiny ? tiny : d;
        d = 1 / d;
        c = 1 + num / c;
        c = std::abs(c) < tiny ? tiny : c;
        f *= c * d;
        if (std::abs(1 - c * d) < 1e-15) break;
    }
    return front * (f - 1);
}

}  // namespace

double student_t_two_sided_p(double t, double dof) { return incomplete_beta(dof / 2, 0.5, dof / (dof + t * t)); }

double student_t_two_sided_quantile(double p, double dof) {
    double lo = 0, hi = 1e6;  // P is 1 at 0 and falls with t
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (student_t_two_sided_p(mid, dof) > p ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

::testing::AssertionResult same_image(const OverSeeds& a, const OverSeeds& b) {
    std::vector<std::size_t> lit;
    for (std::size_t i = 0; i < a.mean.size(); ++i)
        if (std::max(std::abs(a.mean[i]), std::abs(b.mean[i])) > 0) lit.push_back(i);
    if (lit.empty()) return ::testing::AssertionSuccess() << "both black";
    const double family = 1e-3;
    const double p_each = -std::expm1(std::log1p(-family) / static_cast<double>(lit.size()));  // Sidak
    const double bound = student_t_two_sided_quantile(p_each, std::min(a.seeds, b.seeds) - 1.0);
    double worst = 0;
    std::size_t at = lit.front();
    for (std::size_t i : lit) {
        const double rounding = 1e-3 * std::max(std::abs(a.mean[i]), std::abs(b.mean[i]));
        const double z = std::abs(a.mean[i] - b.mean[i]) / std::sqrt(a.variance_of_mean[i] + b.variance_of_mean[i] + rounding * rounding);
        if (z > worst) { worst = z; at = i; }
    }
    auto result = worst <= bound ? ::testing::AssertionSuccess() : ::testing::AssertionFailure();
    const char* channel[] = {"X", "Y", "Z"};
    return result << "largest |z| " << worst << " (bound " << bound << " over " << lit.size() << " block values) in block "
                  << at / 3 << " of " << kBlocks << "x" << kBlocks << " (row " << at / 3 / kBlocks << ", column "
                  << at / 3 % kBlocks << "), " << channel[at % 3] << ": " << a.mean[at] << " +- "
                  << std::sqrt(a.variance_of_mean[at]) << " vs " << b.mean[at] << " +- " << std::sqrt(b.variance_of_mean[at]);
}

::testing::AssertionResult same_image(const SeedStatistics& a, const SeedStatistics& b) { return same_image(a.blocks, b.blocks); }

RenderResult reference_render(const Scene& scene, const std::string& name) {
    // Keyed by the test binary's modification time: a rebuilt binary (host or kernel change) makes
    // its references anew.
    const auto built = std::filesystem::last_write_time("/proc/self/exe").time_since_epoch().count();
    const std::filesystem::path dir(SPECTRACE_TEST_REFERENCE_DIR);
    const auto path = dir / (name + "-" + std::to_string(scene.film.width) + "x" + std::to_string(scene.film.height) + "-" +
                             std::to_string(scene.render.spp) + "spp-seed" + std::to_string(scene.render.seed) + "-" +
                             std::to_string(built) + ".xyz");
    RenderResult r;
    r.width = scene.film.width;
    r.height = scene.film.height;
    const std::size_t floats = static_cast<std::size_t>(r.width) * static_cast<std::size_t>(r.height) * 3;
    if (std::ifstream in{path, std::ios::binary}) {
        r.xyz.resize(floats);
        if (in.read(reinterpret_cast<char*>(r.xyz.data()), static_cast<std::streamsize>(floats * sizeof(float))) &&
            in.peek() == std::char_traits<char>::eof())
            return r;
    }
    r = render(device(), scene);
    std::filesystem::create_directories(dir);
    write_file_atomically(path.string(), std::string_view(reinterpret_cast<const char*>(r.xyz.data()), floats * sizeof(float)));
    return r;
}

std::string temp_folder(const std::string& name) {
    const auto dir = std::filesystem::path(SPECTRACE_TEST_TMP_DIR) / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir.string();
}

std::string write_image(const std::string& name, const std::string& file, int width, int height,
                        const std::function<std::array<float, 3>(int, int)>& texel) {
    std::vector<float> px(static_cast<std::size_t>(width) * height * 3);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const std::array<float, 3> c = texel(x, y);
            for (int k = 0; k < 3; ++k) px[3 * (static_cast<std::size_t>(y) * width + x) + k] = c[k];
        }
    const std::string path = temp_folder(name) + "/" + file;
    const bool png = file.size() > 4 && file.substr(file.size() - 4) == ".png";
    auto out = OIIO::ImageOutput::create(path);
    EXPECT_TRUE(out && out->open(path, OIIO::ImageSpec(width, height, 3, png ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::FLOAT)) &&
                out->write_image(OIIO::TypeDesc::FLOAT, px.data()) && out->close())
        << path;
    return path;
}

std::string write_environment_map(const std::string& name, int width, int height,
                                  const std::function<std::array<float, 3>(int, int)>& texel) {
    return write_image("environment-" + name, "map.exr", width, height, texel);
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

std::string plane_under_sky(double deg, const std::string& material, const std::string& integrator) {
    const double a = deg * M_PI / 180;
    return fmt::format(R"({{"camera": {{"position": [0, {}, {}], "look_at": [0, 0, 0], "up": [1, 0, 0], "fov": 0.0002}},
        "film": {{"width": 4, "height": 4}}, "spectral": {{"range": [380, 780], "bins": 16, "sampling": "centres"}},
        "render": {{"integrator": "{}", "spp": 4, "max_depth": 3}}, "background": 1,
        "materials": {{"m": {}, "black": {{"type": "lambert", "reflectance": 0}}}},
        "shapes": [{{"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "m"}},
                   {{"type": "plane", "point": [0, -1, 0], "normal": [0, 1, 0], "material": "black"}}]}})",
                       std::cos(a), -std::sin(a), integrator, material);
}

void expect_reflects_like_mirror(const std::string& material, double deg, const std::function<double(double)>& reflectance,
                                 const std::string& integrator, double tolerance) {
    std::string table;
    for (int b = 0; b < 16; ++b) {
        const double nm = 380 + 25 * (b + 0.5);
        table += fmt::format("{}[{}, {:.17g}]", b ? ", " : "", nm, reflectance(nm));
    }
    const std::string mirror_material = fmt::format(R"({{"type": "mirror", "reflectance": {{"table": [{}]}}}})", table);
    const RenderResult a = render(device(), scene_from_json(plane_under_sky(deg, material, integrator)));
    const RenderResult b = render(device(), scene_from_json(plane_under_sky(deg, mirror_material, integrator)));
    ASSERT_EQ(a.xyz.size(), b.xyz.size());
    for (std::size_t i = 0; i < a.xyz.size(); ++i)
        EXPECT_NEAR(a.xyz[i], b.xyz[i], tolerance * std::abs(b.xyz[i]) + 1e-7)
            << material << ", " << integrator << ", " << deg << " degrees, value " << i;
    EXPECT_GT(b.xyz[1], 0.005f);  // the sky is seen in it
}

}  // namespace spectrace::support
