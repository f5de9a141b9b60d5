// RGB reflectances by the million (image textures): each colour's sigmoid coefficients
// (rgb_upsampling.h) read from a table of fitted colours instead of fitted one by one.
//
// The table (sigmoid_grid.h) has three faces of kReflectanceSlices slices each, at brightnesses
// smoothstep(smoothstep(k / (slices - 1))), dense towards black and white where the coefficients
// change fastest, as Jakob and Hanika's. A colour's coefficients are the mix of its cell's eight
// nodes: bilinear within the two slices around it, and between them linear in the sigmoid's
// argument for the brightness (which keeps greys exact). The table is fitted at build time (generator/make_sigmoid_tables.cpp, a
// few seconds) and compiled in; its error is measured in tests/unit/test_reflectance_table.cpp.
#pragma once

#include <array>
#include <cstddef>

#include "spectral/sigmoid_grid.h"

namespace spectrace {

constexpr GridAxis kReflectanceAxis{33, GridSpacing::Smoothstep};
constexpr int kReflectanceSlices = 33;
constexpr std::size_t kReflectanceSliceNodes = static_cast<std::size_t>(kReflectanceAxis.nodes * kReflectanceAxis.nodes);
// [face][slice][i][j][coefficient]
constexpr std::size_t kReflectanceTableFloats = 3 * kReflectanceSlices * kReflectanceSliceNodes * 3;

// The brightness of slice k.
inline double reflectance_slice_z(int k) {
    const auto smoothstep = [](double x) { return x * x * (3 - 2 * x); };
    return smoothstep(smoothstep(static_cast<double>(k) / (kReflectanceSlices - 1)));
}

struct ReflectanceCoefficients {
    float c0 = 0, c1 = 0, c2 = 0;  // of sigmoid(c0 t^2 + c1 t + c2), t over 360-830 nm (SigmoidPolynomial)
};

// Linear Rec.709 (D65 white) in [0, 1]^3; components outside are clamped into it.
ReflectanceCoefficients reflectance_coefficients(const std::array<double, 3>& rgb);

// The table as fitted by the generator (generated/sigmoid_tables_data.cpp).
extern const float kReflectanceTable[kReflectanceTableFloats];

}  // namespace spectrace
