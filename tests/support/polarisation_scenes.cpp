#include "polarisation_scenes.h"

#include <cmath>

#include <fmt/format.h>

namespace spectrace::support {

std::string rhomb_scene(double axis_deg, bool clear) {
    const double t = axis_deg * M_PI / 180;
    return fmt::format(R"({{
      "camera": {{"position": [-0.35, -1.5, 0], "look_at": [-0.35, 0, 0], "up": [0, 0, 1], "fov": 1e-6}},
      "film": {{"width": 4, "height": 4}}, "spectral": {{"range": [380, 780], "bins": 16, "sampling": "centres"}},
      "render": {{"integrator": "whitted", "spp": 1, "max_depth": 6, "min_branch_weight": 1e-9}},
      "materials": {{"glass": {{"type": "dielectric", "ior": 1.5}},
                    "sheet": {{"type": "polariser", "axis": [{}, 0, {}], "blocked": {}}},
                    "at45": {{"type": "polariser", "axis": [1, 0, 1]}},
                    "lamp": {{"type": "emissive", "radiance": 1}}}},
      "shapes": [
        {{"type": "prism", "apex": 90, "side": 1, "length": 1, "material": "glass"}},
        {{"type": "rectangle", "corner": [-0.7, -0.5, -0.5], "edge_u": [0, 0, 1], "edge_v": [0.7, 0, 0], "material": "sheet"}},
        {{"type": "rectangle", "corner": [0, -0.5, -0.5], "edge_u": [0, 0, 1], "edge_v": [0.7, 0, 0], "material": "at45"}},
        {{"type": "rectangle", "corner": [0.25, -1, -0.1], "edge_u": [0, 0, 0.2], "edge_v": [0.2, 0, 0], "material": "lamp"}}]}})",
                       std::sin(t), std::cos(t), clear ? 1 : 0);
}

}  // namespace spectrace::support
