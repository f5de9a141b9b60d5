#include "spectral/emitter_table.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "spectral/sigmoid_grid.h"

namespace spectrace {

namespace {

constexpr GridAxis kAxis{33, GridSpacing::Square};

// The three faces' slices at brightness 1/2 (sigmoid_grid.h), where rgb / 2m lies.
struct Table {
    std::array<std::vector<SigmoidPolynomial>, 3> faces;
    Table() {
        for (int face = 0; face < 3; ++face) faces[static_cast<std::size_t>(face)] = fit_grid_slice(kAxis, face, 0.5);
    }
};

const Table& table() {
    static const Table t;
    return t;
}

}  // namespace

EmitterCoefficients emitter_coefficients(const std::array<double, 3>& rgb_in) {
    std::array<double, 3> rgb;
    for (int k = 0; k < 3; ++k) rgb[k] = std::max(0.0, rgb_in[k]);
    const GridCell g = grid_cell(kAxis, rgb);
    if (!(g.m > 0)) return {};
    const double m = g.m;
    const auto c = grid_mix(kAxis, table().faces[static_cast<std::size_t>(g.face)].data(), g);
    return {static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2]), static_cast<float>(2 * m)};
}

}  // namespace spectrace
