#include "spectral/reflectance_table.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace spectrace {

namespace {

// The compiled-in floats as slices of coefficients (sigmoid_grid.h's mix works on them).
const std::vector<SigmoidPolynomial>& nodes() {
    static const std::vector<SigmoidPolynomial> n = grid_nodes(kReflectanceTable, kReflectanceTableFloats);
    return n;
}

// Brightness as the sigmoid's argument that gives it (inverse of rgb_upsampling.h's sigmoid),
// held where the fits hold it: a grey's coefficient c2 is this, so interpolating in it keeps
// greys exact, and the other coefficients are smoother in it than in z near black and white.
double sigmoid_argument(double z) {
    z = std::clamp(z, 1e-4, 1 - 1e-4);
    return (2 * z - 1) / (2 * std::sqrt(z * (1 - z)));
}

// The slice below brightness z (the last but one at most).
int slice_below(double z) {
    int lo = 0, hi = kReflectanceSlices - 1;
    while (hi - lo > 1) {
        const int mid = (lo + hi) / 2;
        (reflectance_slice_z(mid) <= z ? lo : hi) = mid;
    }
    return lo;
}

}  // namespace

ReflectanceCoefficients reflectance_coefficients(const std::array<double, 3>& rgb_in) {
    std::array<double, 3> rgb;
    for (int k = 0; k < 3; ++k) rgb[k] = std::clamp(rgb_in[k], 0.0, 1.0);  // NaN: refused before (texture_image.cpp)
    GridCell g = grid_cell(kReflectanceAxis, rgb);
    if (!(g.m > 0)) {  // black: the grey corner of slice 0
        g.i = g.j = kReflectanceAxis.nodes - 2;
        g.u = g.v = 1;
    }
    const int k = slice_below(g.m);
    const double w0 = sigmoid_argument(reflectance_slice_z(k)), w1 = sigmoid_argument(reflectance_slice_z(k + 1));
    // Slices darker than the fits' floor are one colour (w1 = w0): the lower stands for both.
    const double a = w1 > w0 ? std::clamp((sigmoid_argument(g.m) - w0) / (w1 - w0), 0.0, 1.0) : 0.0;
    const SigmoidPolynomial* face = nodes().data() + static_cast<std::size_t>(g.face * kReflectanceSlices) * kReflectanceSliceNodes;
    const auto lo = grid_mix(kReflectanceAxis, face + static_cast<std::size_t>(k) * kReflectanceSliceNodes, g);
    const auto hi = grid_mix(kReflectanceAxis, face + static_cast<std::size_t>(k + 1) * kReflectanceSliceNodes, g);
    return {static_cast<float>((1 - a) * lo[0] + a * hi[0]), static_cast<float>((1 - a) * lo[1] + a * hi[1]),
            static_cast<float>((1 - a) * lo[2] + a * hi[2])};
}

}  // namespace spectrace
