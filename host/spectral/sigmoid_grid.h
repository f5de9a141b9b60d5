// Grids of fitted reflectance coefficients over the RGB cube, the tables behind spectral
// upsampling by the million (emitter_table.h: environment maps; reflectance_table.h: textures).
//
// A colour's largest component, at index `face`, is its brightness z; the other two, in cyclic
// order, are ratios of it in [0, 1]. A slice is the 2-D grid of colours of one face and one z, its
// nodes per axis spaced by a GridAxis. Each node is fitted (fit_reflectance_rgb_near) from its neighbour
// towards grey (the far corner, exact), so that every fit starts next to its solution.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "spectral/rgb_upsampling.h"

namespace spectrace {

// Node i of an axis of n stands for the ratio q^2 (Square) or smoothstep(q) (Smoothstep) of
// q = i / (n - 1): both are dense towards 0, where the coefficients of saturated colours change
// fastest; Smoothstep is dense towards 1 too, where bright colours near grey need it (their
// sigmoids saturate).
enum class GridSpacing { Square, Smoothstep };
struct GridAxis {
    int nodes = 33;
    GridSpacing spacing = GridSpacing::Square;
};

// The colour of node (i, j) of the slice of `face` at brightness z.
std::array<double, 3> grid_rgb(const GridAxis& a, int face, double z, int i, int j);

// The slice's nodes, [i * nodes + j].
std::vector<SigmoidPolynomial> fit_grid_slice(const GridAxis& a, int face, double z);

// A compiled-in table (generator/make_sigmoid_tables.cpp: three coefficients a node, `values` in
// all, float or double) as its nodes, for grid_mix.
template <typename T>
std::vector<SigmoidPolynomial> grid_nodes(const T* table, std::size_t values) {
    std::vector<SigmoidPolynomial> v(values / 3);
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = SigmoidPolynomial{{table[3 * i], table[3 * i + 1], table[3 * i + 2]}};
    return v;
}

// Where a colour (components >= 0, its largest m > 0 at `face`) lies in its face's slices: the
// cell (i, j) and the bilinear weights (u, v) within it.
struct GridCell {
    int face = 0;
    double m = 0;  // the largest component
    int i = 0, j = 0;
    double u = 0, v = 0;
};
GridCell grid_cell(const GridAxis& a, const std::array<double, 3>& rgb);

// The bilinear mix of a slice's four nodes around a cell.
std::array<double, 3> grid_mix(const GridAxis& a, const SigmoidPolynomial* slice, const GridCell& c);

}  // namespace spectrace
