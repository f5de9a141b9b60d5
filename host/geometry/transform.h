// Affine transforms for shapes: scale, then rotate, then translate (docs/scene-format.md).
#pragma once

#include <array>

#include "util/vec3.h"

namespace spectrace {

struct Transform {
    // Row-major 3x3 linear part and a translation: p' = M p + t.
    std::array<std::array<double, 3>, 3> m{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    Vec3 t{0, 0, 0};

    static Transform translate(Vec3 v);
    static Transform scale(Vec3 s);
    static Transform rotate(Vec3 axis, double degrees);  // right-handed, about a unit-normalised axis

    Vec3 point(Vec3 p) const;
    Vec3 vector(Vec3 v) const;
    Vec3 normal(Vec3 n) const;  // by the inverse transpose, normalised
    double determinant() const;
    // The uniform scale factor when the linear part is a rotation times a uniform scale.
    bool is_similarity(double* factor) const;
};

// a then b: (b * a)(p) = b(a(p)).
Transform then(const Transform& a, const Transform& b);

}  // namespace spectrace
