#include "app/convergence.h"

#include <cstdlib>
#include <filesystem>

#include <fmt/format.h>

#include "app/compare.h"
#include "color/color_pipeline.h"
#include "device/device_session.h"
#include "render/error_estimate.h"
#include "render/renderer.h"
#include "scene/scene_loader.h"
#include "util/errors.h"
#include "util/temporary_file.h"

namespace spectrace {

namespace {

// Quotes a path for the shell.
std::string quoted(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

}  // namespace

int run_convergence(const ConvergenceCommand& cmd) {
    Scene scene = load_scene(cmd.scene);
    if (cmd.width > 0) scene.film.width = cmd.width;
    if (cmd.height > 0) scene.film.height = cmd.height;
    scene.render.time_budget_s = 0;
    scene.render.target_error = 0;
    const int max_spp = cmd.max_spp > 0 ? cmd.max_spp : scene.render.spp;
    const std::string plot = cmd.plot.empty() ? std::filesystem::path(cmd.csv).replace_extension(".png").string() : cmd.plot;
    check_writable_output(cmd.csv);
    check_outputs_apart({{"--csv output", cmd.csv}, {"plot", plot}}, {{"scene file", cmd.scene}, {"reference", cmd.reference}});
    DeviceSession device(cmd.device, cmd.kernel_cache);

    std::vector<float> reference;
    std::string reference_note;
    if (!cmd.reference.empty()) {
        const ColorPipeline color(cmd.ocio_config);
        int w = 0, h = 0;
        reference = read_xyz_image(cmd.reference, color, w, h);
        if (w != scene.film.width || h != scene.film.height)
            throw InputError(fmt::format("{}: expected a {}x{} reference like the render, it has {}x{}", cmd.reference,
                                         scene.film.width, scene.film.height, w, h));
        reference_note = cmd.reference;
    } else {
        Scene long_render = scene;
        long_render.render.spp = 16 * max_spp;
        long_render.render.seed = 0x7fffffffu;
        fmt::print("reference     {} spp (seed {}) ...\n", long_render.render.spp, long_render.render.seed);
        reference = render(device, long_render).xyz;
        reference_note = fmt::format("rendered at {} spp, seed {}", long_render.render.spp, long_render.render.seed);
    }

    std::string csv = fmt::format("# spectrace convergence {}; reference {}; means over {} seed(s)\n", cmd.scene, reference_note,
                                  cmd.seeds);
    csv += "seconds,samples,estimated_error,true_error,estimated_p95,true_p95\n";
    for (int spp = 1; spp <= max_spp; spp *= 2) {
        double seconds = 0, est = 0, est95 = 0, tru = 0, tru95 = 0;
        bool estimated = true;
        for (int seed = 1; seed <= cmd.seeds; ++seed) {
            scene.render.spp = spp;
            scene.render.seed = static_cast<std::uint32_t>(seed);
            const RenderResult r = render(device, scene);
            const ErrorEstimate t = error_against(r.xyz, reference, r.width, r.height);
            seconds += r.stats.render_seconds / cmd.seeds;
            estimated = estimated && r.stats.relative_error >= 0;
            est += r.stats.relative_error / cmd.seeds;
            est95 += r.stats.error_p95 / cmd.seeds;
            tru += t.relative / cmd.seeds;
            tru95 += t.p95 / cmd.seeds;
        }
        const std::string e = estimated ? fmt::format("{:.6g}", est) : "", e95 = estimated ? fmt::format("{:.6g}", est95) : "";
        csv += fmt::format("{:.6g},{},{},{:.6g},{},{:.6g}\n", seconds, spp, e, tru, e95, tru95);
        fmt::print("{:>8} spp  {:8.3f} s  estimated {:>8}  true {:.4g}\n", spp, seconds, estimated ? fmt::format("{:.4g}", est) : "-",
                   tru);
    }
    write_file_atomically(cmd.csv, csv);
    fmt::print("wrote         {}\n", cmd.csv);

    const std::string script = SPECTRACE_SOURCE_DIR "/tools/plot_convergence.py";
    const std::string title = std::filesystem::path(cmd.scene).stem().string();
    // Debian's python3 first: python3-matplotlib installs there, whatever else is on the PATH.
    const std::string python = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
    const int rc = std::system(
        fmt::format("{} {} {} {} {} 2>&1", python, quoted(script), quoted(cmd.csv), quoted(plot), quoted(title)).c_str());
    if (rc == 0) fmt::print("wrote         {}\n", plot);
    else fmt::print(stderr, "spectrace: warning: no plot (tools/plot_convergence.py needs python3-matplotlib)\n");
    return kExitOk;
}

}  // namespace spectrace
