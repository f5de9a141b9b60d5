// `spectrace convergence SCENE`: the error against run time of a scene, estimated and true, at
// doubling sample counts; a CSV and, where python3-matplotlib is installed, a log-log plot
// (tools/plot_convergence.py).
#pragma once

#include <string>

namespace spectrace {

struct ConvergenceCommand {
    std::string scene;
    std::string reference;   // a scene-linear EXR of the same size; empty: render one at 16x max_spp
    std::string csv = "convergence.csv";
    std::string plot;        // PNG; empty: the CSV's name with .png
    int max_spp = 0;         // 0: the scene's spp
    int seeds = 1;           // renders per sample count (seeds 1..N); the CSV holds their means
    int width = 0, height = 0;
    std::string device, kernel_cache, ocio_config;
};

int run_convergence(const ConvergenceCommand& cmd);

}  // namespace spectrace
