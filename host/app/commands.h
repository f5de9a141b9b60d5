// The subcommands of the spectrace command line. Each returns the process exit code.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "color/color_pipeline.h"

namespace spectrace {

struct RenderCommand {
    std::string scene;
    std::string output;  // "" = <scene name>.png in the current folder
    int spp = 0, bins = 0, width = 0, height = 0;
    double time_budget = -1, target_error = -1;
    double exposure = 0;
    bool exposure_set = false;
    std::string device;
    std::string ocio_config;
    DisplayChoice display;
    std::string working_space = "ACEScg";
    std::string kernel_cache;
    std::string stats_file;
    bool spectral = false;
    bool polarised = false;  // with spectral: S1, S2, S3 channels per bin too (polarisation on)
    bool aov = false;  // .exr: albedo, normal and depth layers
    std::string integrator;  // overrides the scene's
    std::string dispersion;  // overrides the scene's: packets or hero
    std::string polarisation;  // overrides the scene's render.polarisation: auto, on or off
    std::int64_t seed = -1;  // overrides the scene's when >= 0
    bool generic = false;
    bool fp64 = false;
    bool no_adaptive = false;  // with a target error, keep sampling every pixel
    bool verbose = false;
    bool sandbox = false;  // files the scene names must lie in its folder
    bool quiet = false;    // no progress display
    std::string shard;     // "K/N": render the K-th of N sample ranges into a film file (app/film_file.h)
};

// `spectrace merge PARTS -o OUT`: the films of a split render added up, written as an image (as a
// single render would write it) or as a film again.
struct MergeCommand {
    std::vector<std::string> parts;
    std::string output;
    std::string ocio_config, working_space = "ACEScg", stats_file;
    DisplayChoice display;
    double exposure = 0;
    bool spectral = false;
    bool partial = false;  // an image from films that leave planned samples out (else refused)
};

int run_merge(const MergeCommand& cmd);

int run_render(const RenderCommand& cmd);
int run_devices();
// `ocio_config`: the config the scene's images name colour spaces of (LoadOptions::ocio_config).
int run_check(const std::string& scene, bool generic, bool sandbox, const std::string& ocio_config);

}  // namespace spectrace
