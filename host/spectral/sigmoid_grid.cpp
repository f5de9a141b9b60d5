#include "spectral/sigmoid_grid.h"

#include <algorithm>
#include <cmath>

namespace spectrace {

namespace {

double node_ratio(const GridAxis& a, int i) {
    const double q = static_cast<double>(i) / (a.nodes - 1);
    return a.spacing == GridSpacing::Square ? q * q : q * q * (3 - 2 * q);
}

// The inverse of node_ratio, in node units (smoothstep's inverse: 1/2 - sin(asin(1 - 2r) / 3)).
double node_coordinate(const GridAxis& a, double r) {
    const double q = a.spacing == GridSpacing::Square ? std::sqrt(r) : 0.5 - std::sin(std::asin(1 - 2 * r) / 3);
    return q * (a.nodes - 1);
}

bool fits(const SigmoidPolynomial& s, const std::array<double, 3>& rgb) {
    const auto got = reflectance_to_rgb(s);
    for (int k = 0; k < 3; ++k)
        if (!(std::abs(got[k] - std::clamp(rgb[k], 1e-4, 1 - 1e-4)) < 1e-7)) return false;
    return true;
}

}  // namespace

std::array<double, 3> grid_rgb(const GridAxis& a, int face, double z, int i, int j) {
    std::array<double, 3> rgb;
    rgb[static_cast<std::size_t>(face)] = z;
    rgb[static_cast<std::size_t>((face + 1) % 3)] = z * node_ratio(a, i);
    rgb[static_cast<std::size_t>((face + 2) % 3)] = z * node_ratio(a, j);
    return rgb;
}

std::vector<SigmoidPolynomial> fit_grid_slice(const GridAxis& a, int face, double z) {
    const int n = a.nodes;
    std::vector<SigmoidPolynomial> nodes(static_cast<std::size_t>(n * n));
    auto at = [&](int i, int j) -> SigmoidPolynomial& { return nodes[static_cast<std::size_t>(i * n + j)]; };
    for (int i = n - 1; i >= 0; --i)
        for (int j = n - 1; j >= 0; --j) {
            const auto rgb = grid_rgb(a, face, z, i, j);
            SigmoidPolynomial s;
            if (i == n - 1 && j == n - 1) {
                s = fit_reflectance_rgb(rgb);  // grey: exact
            } else {
                const int ni = j < n - 1 ? i : i + 1, nj = j < n - 1 ? j + 1 : j;
                s = fit_reflectance_rgb_near(rgb, at(ni, nj), grid_rgb(a, face, z, ni, nj));
                if (!fits(s, rgb)) s = fit_reflectance_rgb(rgb);
            }
            at(i, j) = s;
        }
    return nodes;
}

GridCell grid_cell(const GridAxis& a, const std::array<double, 3>& rgb) {
    const int n = a.nodes;
    GridCell c;
    c.face = static_cast<int>(std::max_element(rgb.begin(), rgb.end()) - rgb.begin());
    c.m = rgb[static_cast<std::size_t>(c.face)];
    if (!(c.m > 0)) return c;  // black: no cell
    // Grid coordinates of the other two components' ratios to m, in [0, n - 1].
    const double x = node_coordinate(a, rgb[static_cast<std::size_t>((c.face + 1) % 3)] / c.m);
    const double y = node_coordinate(a, rgb[static_cast<std::size_t>((c.face + 2) % 3)] / c.m);
    c.i = std::min(static_cast<int>(x), n - 2);
    c.j = std::min(static_cast<int>(y), n - 2);
    c.u = x - c.i;
    c.v = y - c.j;
    return c;
}

std::array<double, 3> grid_mix(const GridAxis& a, const SigmoidPolynomial* slice, const GridCell& g) {
    const int n = a.nodes;
    auto node = [&](int a, int b) -> const SigmoidPolynomial& { return slice[a * n + b]; };
    const double u = g.u, v = g.v;
    std::array<double, 3> c{};
    for (int k = 0; k < 3; ++k)
        c[static_cast<std::size_t>(k)] = (1 - u) * (1 - v) * node(g.i, g.j).c[k] + u * (1 - v) * node(g.i + 1, g.j).c[k] +
                                         (1 - u) * v * node(g.i, g.j + 1).c[k] + u * v * node(g.i + 1, g.j + 1).c[k];
    return c;
}

}  // namespace spectrace
