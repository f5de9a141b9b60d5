#include "geometry/transform.h"

#include <cmath>

namespace spectrace {

Transform Transform::translate(Vec3 v) {
    Transform t;
    t.t = v;
    return t;
}

Transform Transform::scale(Vec3 s) {
    Transform t;
    t.m = {{{s.x, 0, 0}, {0, s.y, 0}, {0, 0, s.z}}};
    return t;
}

Transform Transform::rotate(Vec3 axis, double degrees) {
    const Vec3 a = normalize(axis);
    const double r = degrees * M_PI / 180.0, c = std::cos(r), s = std::sin(r), k = 1 - c;
    Transform t;
    t.m = {{{c + a.x * a.x * k, a.x * a.y * k - a.z * s, a.x * a.z * k + a.y * s},
            {a.y * a.x * k + a.z * s, c + a.y * a.y * k, a.y * a.z * k - a.x * s},
            {a.z * a.x * k - a.y * s, a.z * a.y * k + a.x * s, c + a.z * a.z * k}}};
    return t;
}

Vec3 Transform::vector(Vec3 v) const {
    return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z, m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
            m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
}

Vec3 Transform::point(Vec3 p) const { return vector(p) + t; }

double Transform::determinant() const {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

Vec3 Transform::normal(Vec3 n) const {
    // Cofactor matrix = det * inverse transpose; the sign of det keeps the orientation.
    const auto& a = m;
    const Vec3 r{(a[1][1] * a[2][2] - a[1][2] * a[2][1]) * n.x + (a[1][2] * a[2][0] - a[1][0] * a[2][2]) * n.y +
                     (a[1][0] * a[2][1] - a[1][1] * a[2][0]) * n.z,
                 (a[0][2] * a[2][1] - a[0][1] * a[2][2]) * n.x + (a[0][0] * a[2][2] - a[0][2] * a[2][0]) * n.y +
                     (a[0][1] * a[2][0] - a[0][0] * a[2][1]) * n.z,
                 (a[0][1] * a[1][2] - a[0][2] * a[1][1]) * n.x + (a[0][2] * a[1][0] - a[0][0] * a[1][2]) * n.y +
                     (a[0][0] * a[1][1] - a[0][1] * a[1][0]) * n.z};
    return normalize(determinant() < 0 ? -r : r);
}

bool Transform::is_similarity(double* factor) const {
    const Vec3 cx{m[0][0], m[1][0], m[2][0]}, cy{m[0][1], m[1][1], m[2][1]}, cz{m[0][2], m[1][2], m[2][2]};
    const double s = length(cx);
    const double tol = 1e-9 * s;
    const bool ok = std::abs(length(cy) - s) <= tol && std::abs(length(cz) - s) <= tol && std::abs(dot(cx, cy)) <= tol * s &&
                    std::abs(dot(cx, cz)) <= tol * s && std::abs(dot(cy, cz)) <= tol * s;
    if (factor) *factor = s;
    return ok;
}

Transform then(const Transform& a, const Transform& b) {
    Transform r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r.m[i][j] = b.m[i][0] * a.m[0][j] + b.m[i][1] * a.m[1][j] + b.m[i][2] * a.m[2][j];
    r.t = b.point(a.t);
    return r;
}

}  // namespace spectrace
