#include "spectral/emitter_table.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace spectrace {

namespace {

constexpr std::size_t kFaceNodes = static_cast<std::size_t>(kEmitterAxis.nodes * kEmitterAxis.nodes);

// The compiled-in doubles as the three faces' slices of coefficients.
const std::vector<SigmoidPolynomial>& nodes() {
    static const std::vector<SigmoidPolynomial> n = grid_nodes(kEmitterTable, kEmitterTableDoubles);
    return n;
}

}  // namespace

EmitterCoefficients emitter_coefficients(const std::array<double, 3>& rgb_in) {
    std::array<double, 3> rgb;
    for (int k = 0; k < 3; ++k) rgb[k] = std::max(0.0, rgb_in[k]);
    const GridCell g = grid_cell(kEmitterAxis, rgb);
    if (!(g.m > 0)) return {};
    const double m = g.m;
    const auto c = grid_mix(kEmitterAxis, nodes().data() + static_cast<std::size_t>(g.face) * kFaceNodes, g);
    return {static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2]), static_cast<float>(2 * m)};
}

}  // namespace spectrace
