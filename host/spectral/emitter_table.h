// RGB emitters by the million (environment maps): each texel's spectrum is the RGB emitter's of
// spectrum.h, 2 m sigmoid(rgb / 2 m) x D65 (m its largest component), with the sigmoid's three
// coefficients read from a table instead of fitted one by one (a fit takes ~0.75 ms).
//
// rgb / 2m has its largest component at 1/2, so every colour lies on one of three faces of the
// cube [0, 1/2]^3; a face is a slice of fitted nodes over its other two components (sigmoid_grid.h),
// and a colour's coefficients are the bilinear mix of its cell's four. Greys are exact (the face's
// far corner), and the error elsewhere is measured in tests/unit/test_emitter_table.cpp. The table
// is fitted at build time (generator/make_sigmoid_tables.cpp) and compiled in.
#pragma once

#include <array>
#include <cstddef>

#include "spectral/sigmoid_grid.h"

namespace spectrace {

constexpr GridAxis kEmitterAxis{33, GridSpacing::Square};
constexpr double kEmitterSliceZ = 0.5;  // the faces' brightness: rgb / 2m
// [face][i][j][coefficient]
constexpr std::size_t kEmitterTableDoubles = 3 * static_cast<std::size_t>(kEmitterAxis.nodes * kEmitterAxis.nodes) * 3;

struct EmitterCoefficients {
    float c0 = 0, c1 = 0, c2 = 0;  // of sigmoid(c0 t^2 + c1 t + c2), t over 360-830 nm (SigmoidPolynomial)
    float scale = 0;               // 2 m: the spectrum is scale x sigmoid x D65 of unit luminance
};

// Linear Rec.709 (D65 white), negative components taken as 0.
EmitterCoefficients emitter_coefficients(const std::array<double, 3>& rgb);

// The table as fitted by the generator (generated/sigmoid_tables_data.cpp).
extern const double kEmitterTable[kEmitterTableDoubles];

}  // namespace spectrace
