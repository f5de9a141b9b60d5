// spectrace: an OpenCL spectral renderer. See README.md.
#include <cmath>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "app/colors.h"
#include "app/commands.h"
#include "app/compare.h"
#include "app/convergence.h"
#include "render/interrupt.h"
#include "util/errors.h"

using namespace spectrace;

namespace {

// CLI11's range checks let NaN through (every comparison with it is false).
const CLI::Validator kFinite(
    [](std::string& text) {
        try {
            std::size_t used = 0;
            const double v = std::stod(text, &used);
            if (used == text.size() && std::isfinite(v)) return std::string();
        } catch (const std::exception&) {
        }
        return "expected a finite number, got \"" + text + "\"";
    },
    "FINITE");

// --ocio-config: an empty path would quietly mean the default config.
CLI::Option* add_ocio_config_option(CLI::App* app, std::string& ocio_config) {
    return app
        ->add_option("--ocio-config", ocio_config, "OpenColorIO config (default: $OCIO, else spectrace's own)")
        ->check(CLI::Validator(
            [](std::string& path) {
                return path.empty() ? std::string("an empty path names no config: leave the option out for $OCIO or "
                                                  "spectrace's own config")
                                    : std::string();
            },
            "PATH"));
}

// The colour options of an image output: render's and merge's.
void add_colour_options(CLI::App* app, std::string& ocio_config, spectrace::DisplayChoice& display, std::string& working_space) {
    add_ocio_config_option(app, ocio_config);
    app->add_option("--display", display.display, "OCIO display for .png/.jpg/.tif (default: the config's)");
    app->add_option("--view", display.view, "OCIO view (default: the display's)");
    app->add_option("--look", display.look, "OCIO look, replacing the view's ('none' for none)");
    app->add_option("--working-space", working_space, "colour space of .exr pixels")->capture_default_str();
}

CLI::App* add_render(CLI::App& app, RenderCommand& r) {
    CLI::App* render = app.add_subcommand("render", "render a JSON scene to an image");
    render->add_option("scene", r.scene, "scene file (JSON)")->required();
    render->add_option("-o,--output", r.output, "output image: .exr (scene-linear), .png, .jpg, .tif (display)");
    render->add_option("--spp", r.spp, "samples per pixel (default: the scene's)")->check(CLI::Range(1, 1 << 20));
    render->add_option("--bins", r.bins, "wavelength bins (default: the scene's)")->check(CLI::Range(1, 1024));
    render->add_option("--width", r.width, "image width in pixels")->check(CLI::Range(1, 16384));
    render->add_option("--height", r.height, "image height in pixels")->check(CLI::Range(1, 16384));
    render->add_option("--time", r.time_budget, "stop after this many seconds (0: no limit)")->check(kFinite & CLI::NonNegativeNumber);
    render->add_option("--target-error", r.target_error, "stop at this estimated relative error (e.g. 0.01)")
        ->check(kFinite & CLI::Range(0.0, 1.0));
    render->add_option("--exposure", r.exposure, "exposure in stops, added to the scene's")->check(kFinite & CLI::Range(-64.0, 64.0));
    render->add_option("--device", r.device, "OpenCL device: an index from 'spectrace devices' or a name substring");
    add_colour_options(render, r.ocio_config, r.display, r.working_space);
    render->add_flag("--spectral", r.spectral, "with .exr: also write one channel per wavelength bin and per line");
    render->add_flag("--polarised", r.polarised,
                     "with --spectral (or --shard): the Stokes vector, channels S1, S2, S3 beside S0 per bin and line "
                     "(polarisation on)");
    render->add_flag("--aov", r.aov, "with .exr: also write albedo, shading normal (N) and depth (Z) layers");
    render->add_option("--kernel-cache", r.kernel_cache, "kernel binary cache folder ('off' to disable)");
    render->add_option("--stats", r.stats_file, "write render statistics (JSON) to this file");
    render->add_option("--integrator", r.integrator, "integrator (default: the scene's)")
        ->check(CLI::IsMember({"whitted", "path", "light", "hybrid", "sppm"}));
    render->add_option("--dispersion", r.dispersion,
                       "at dispersive interfaces: packets (every lane, default) or hero (one lane; a baseline)")
        ->check(CLI::IsMember({"packets", "hero"}));
    render->add_option("--polarisation", r.polarisation,
                       "track polarisation: auto (where the scene needs it, default), on or off (the scene's)")
        ->check(CLI::IsMember({"auto", "on", "off"}));
    render->add_option("--seed", r.seed, "random seed (default: the scene's)")->check(CLI::Range(0, 2147483647));
    render->add_flag("--no-adaptive", r.no_adaptive,
                     "with --target-error, keep sampling every pixel (else converged pixels stop)");
    render->add_flag("--generic", r.generic, "build the kernel with every feature, not only the scene's");
    render->add_flag("--fp64", r.fp64, "build the kernel in double precision (reference checks)");
    render->add_flag("-v,--verbose", r.verbose, "print build options and progress");
    render->add_flag("--sandbox", r.sandbox, "refuse files (OBJ meshes) outside the scene's folder");
    render->add_flag("-q,--quiet", r.quiet, "no progress display");
    render->add_option("--shard", r.shard, "K/N: render the K-th of N sample ranges into a .film file for 'spectrace merge'");
    return render;
}

CLI::App* add_merge(CLI::App& app, MergeCommand& m) {
    CLI::App* merge = app.add_subcommand("merge", "add up the film files of a split render into an image (or a film)");
    merge->add_option("parts", m.parts, "film files (.film) of the same render, disjoint sample ranges")->required();
    merge->add_option("-o,--output", m.output, "output: an image (.exr, .png, .jpg, .tif) or a .film")->required();
    add_colour_options(merge, m.ocio_config, m.display, m.working_space);
    merge->add_option("--exposure", m.exposure, "exposure in stops")->check(kFinite & CLI::Range(-64.0, 64.0));
    merge->add_flag("--spectral", m.spectral, "with .exr: also write the spectral channels");
    merge->add_flag("--partial", m.partial, "write an image even when the films leave planned samples out (a warning)");
    merge->add_option("--stats", m.stats_file, "write the merged render's statistics (JSON) to this file");
    return merge;
}

CLI::App* add_convergence(CLI::App& app, ConvergenceCommand& conv) {
    CLI::App* convergence = app.add_subcommand("convergence", "error against run time at doubling sample counts: CSV and plot");
    convergence->add_option("scene", conv.scene, "scene file (JSON)")->required();
    convergence->add_option("--reference", conv.reference, "reference EXR of the same size (default: render one at 16x --spp)");
    convergence->add_option("--spp", conv.max_spp, "the largest sample count (default: the scene's)")->check(CLI::Range(1, 1 << 20));
    convergence->add_option("--seeds", conv.seeds, "renders per sample count, averaged")->check(CLI::Range(1, 1000));
    convergence->add_option("--width", conv.width, "image width in pixels")->check(CLI::Range(1, 16384));
    convergence->add_option("--height", conv.height, "image height in pixels")->check(CLI::Range(1, 16384));
    convergence->add_option("--csv", conv.csv, "the CSV to write")->capture_default_str();
    convergence->add_option("--plot", conv.plot, "the PNG plot (default: the CSV's name with .png)");
    convergence->add_option("--device", conv.device, "OpenCL device");
    convergence->add_option("--kernel-cache", conv.kernel_cache, "kernel binary cache folder ('off' to disable)");
    return convergence;
}

// `spectrace compare`'s arguments.
struct CompareArgs {
    std::string image, reference, ocio, mask;
    bool json = false;
};

CLI::App* add_compare(CLI::App& app, CompareArgs& c) {
    CLI::App* compare = app.add_subcommand("compare", "how far image A is from image B (the reference)");
    compare->add_option("image", c.image, "the image (.exr scene-linear, or a display image)")->required();
    compare->add_option("reference", c.reference, "the reference image, the same size")->required();
    compare->add_flag("--json", c.json, "print the figures as JSON");
    compare->add_option("--mask", c.mask, "compare only the pixels where this image's first channel is above 0");
    add_ocio_config_option(compare, c.ocio);
    return compare;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"spectrace " SPECTRACE_VERSION ": an OpenCL spectral renderer"};
    app.set_version_flag("--version", "spectrace " SPECTRACE_VERSION);
    app.require_subcommand(1);

    RenderCommand r;
    CLI::App* render = add_render(app, r);
    MergeCommand m;
    CLI::App* merge = add_merge(app, m);
    ConvergenceCommand conv;
    CLI::App* convergence = add_convergence(app, conv);
    CompareArgs cmp;
    CLI::App* compare = add_compare(app, cmp);
    std::string colors_ocio;
    CLI::App* colors = app.add_subcommand("colors", "list the colour spaces, displays, views and looks of an OpenColorIO config");
    auto* colors_ocio_option = add_ocio_config_option(colors, colors_ocio);
    std::string colors_write_config;
    colors->add_option("--write-config", colors_write_config,
                       "write spectrace's own config into this folder, with its hue-keeping LUTs as .cube files")
        ->excludes(colors_ocio_option);

    CLI::App* devices = app.add_subcommand("devices", "list OpenCL platforms and devices; * marks usable ones");

    std::string check_scene;
    bool check_generic = false;
    CLI::App* check = app.add_subcommand("check", "validate a scene and print the kernel features it needs");
    check->add_option("scene", check_scene, "scene file (JSON)")->required();
    check->add_flag("--generic", check_generic, "show the generic kernel's options instead");
    bool check_sandbox = false;
    check->add_flag("--sandbox", check_sandbox, "refuse files (OBJ meshes, images) outside the scene's folder");
    std::string check_ocio;
    add_ocio_config_option(check, check_ocio);

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        app.exit(e);
        return kExitBadInput;
    }
    r.exposure_set = render->count("--exposure") > 0;

    try {
        if (*render) {
            install_interrupt_handlers();
            return run_render(r);
        }
        if (*devices) return run_devices();
        if (*colors) return colors_write_config.empty() ? run_colors(colors_ocio) : write_own_config(colors_write_config);
        if (*merge) {
            install_interrupt_handlers();
            return run_merge(m);
        }
        if (*convergence) return run_convergence(conv);
        if (*compare) return run_compare(cmp.image, cmp.reference, cmp.json, cmp.ocio, cmp.mask);
        if (*check) return run_check(check_scene, check_generic, check_sandbox, check_ocio);
    } catch (const InputError& e) {
        fmt::print(stderr, "spectrace: error: {}\n", e.what());
        return kExitBadInput;
    } catch (const Interrupted& e) {
        fmt::print(stderr, "spectrace: {}\n", e.what());
        return 128 + interrupt_signal();
    } catch (const NoDeviceError& e) {
        fmt::print(stderr, "spectrace: error: {}\n", e.what());
        return kExitNoDevice;
    } catch (const std::exception& e) {
        fmt::print(stderr, "spectrace: error: {}\n", e.what());
        return kExitRuntime;
    }
    return kExitRuntime;
}
