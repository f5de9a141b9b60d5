#include "scene/environment_map.h"

#include <array>
#include <cmath>

namespace spectrace {

double environment_row_weight(const EnvironmentMap& map, int y) { return std::sin(M_PI * (y + 0.5) / map.height); }

Spectrum mean_radiance(const EnvironmentMap& map) {
    std::array<double, 3> sum{0, 0, 0};
    double weight = 0;
    for (int y = 0; y < map.height; ++y) {
        const double w = environment_row_weight(map, y);
        for (int x = 0; x < map.width; ++x)
            for (int k = 0; k < 3; ++k) sum[k] += w * map.rgb[3 * (static_cast<std::size_t>(y) * map.width + x) + k];
        weight += w * map.width;
    }
    return Spectrum::from_rgb({sum[0] / weight, sum[1] / weight, sum[2] / weight}, true);
}

}  // namespace spectrace
