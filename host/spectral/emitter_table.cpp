#include "spectral/emitter_table.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "spectral/rgb_upsampling.h"

namespace spectrace {

namespace {

constexpr int kNodes = 33;  // per axis of a face

// Node i of an axis stands for the component ratio (i / (kNodes - 1))^2 of the largest: denser
// towards 0, where the coefficients of saturated colours change fastest.
double node_ratio(int i) {
    const double q = static_cast<double>(i) / (kNodes - 1);
    return q * q;
}

// The colour (largest component 1/2 at `face`) of node (i, j): the other two components in
// cyclic order.
std::array<double, 3> node_rgb(int face, int i, int j) {
    std::array<double, 3> rgb;
    rgb[static_cast<std::size_t>(face)] = 0.5;
    rgb[static_cast<std::size_t>((face + 1) % 3)] = 0.5 * node_ratio(i);
    rgb[static_cast<std::size_t>((face + 2) % 3)] = 0.5 * node_ratio(j);
    return rgb;
}

bool fits(const SigmoidPolynomial& s, const std::array<double, 3>& rgb) {
    const auto got = reflectance_to_rgb(s);
    for (int k = 0; k < 3; ++k)
        if (!(std::abs(got[k] - std::clamp(rgb[k], 1e-4, 1 - 1e-4)) < 1e-7)) return false;
    return true;
}

// Every face's nodes, each fitted from its neighbour towards grey (the far corner, exact), so
// that every fit starts next to its solution.
struct Table {
    std::vector<SigmoidPolynomial> nodes;  // [face][i][j]
    Table() : nodes(3 * kNodes * kNodes) {
        for (int face = 0; face < 3; ++face)
            for (int i = kNodes - 1; i >= 0; --i)
                for (int j = kNodes - 1; j >= 0; --j) {
                    const auto rgb = node_rgb(face, i, j);
                    SigmoidPolynomial s;
                    if (i == kNodes - 1 && j == kNodes - 1) {
                        s = fit_reflectance_rgb(rgb);  // grey: exact
                    } else {
                        const int ni = j < kNodes - 1 ? i : i + 1, nj = j < kNodes - 1 ? j + 1 : j;
                        s = fit_reflectance_rgb_near(rgb, at(face, ni, nj), node_rgb(face, ni, nj));
                        if (!fits(s, rgb)) s = fit_reflectance_rgb(rgb);
                    }
                    at(face, i, j) = s;
                }
    }
    SigmoidPolynomial& at(int face, int i, int j) { return nodes[static_cast<std::size_t>((face * kNodes + i) * kNodes + j)]; }
};

const Table& table() {
    static const Table t;
    return t;
}

}  // namespace

EmitterCoefficients emitter_coefficients(const std::array<double, 3>& rgb_in) {
    std::array<double, 3> rgb;
    for (int k = 0; k < 3; ++k) rgb[k] = std::max(0.0, rgb_in[k]);
    const int face = static_cast<int>(std::max_element(rgb.begin(), rgb.end()) - rgb.begin());
    const double m = rgb[static_cast<std::size_t>(face)];
    if (!(m > 0)) return {};
    // Grid coordinates of the other two components' ratios to m, in [0, kNodes - 1] (node_ratio).
    const double x = std::sqrt(rgb[static_cast<std::size_t>((face + 1) % 3)] / m) * (kNodes - 1);
    const double y = std::sqrt(rgb[static_cast<std::size_t>((face + 2) % 3)] / m) * (kNodes - 1);
    const int i = std::min(static_cast<int>(x), kNodes - 2), j = std::min(static_cast<int>(y), kNodes - 2);
    const double u = x - i, v = y - j;
    const auto& n = table().nodes;
    auto node = [&](int a, int b) -> const SigmoidPolynomial& { return n[static_cast<std::size_t>((face * kNodes + a) * kNodes + b)]; };
    std::array<double, 3> c{};
    for (int k = 0; k < 3; ++k)
        c[static_cast<std::size_t>(k)] = (1 - u) * (1 - v) * node(i, j).c[k] + u * (1 - v) * node(i + 1, j).c[k] +
                                         (1 - u) * v * node(i, j + 1).c[k] + u * v * node(i + 1, j + 1).c[k];
    return {static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2]), static_cast<float>(2 * m)};
}

}  // namespace spectrace
