#include "color/oklab.h"

#include <cmath>

namespace spectrace::oklab {

namespace {

// Ottosson's matrices: XYZ to cone-like LMS, and the cube-rooted LMS to L, a, b.
constexpr Mat3 kXyzToLms{{{0.8189330101, 0.3618667424, -0.1288597137},
                          {0.0329845436, 0.9293118715, 0.0361456387},
                          {0.0482003018, 0.2643662691, 0.6338517070}}};
constexpr Mat3 kLmsToLab{{{0.2104542553, 0.7936177850, -0.0040720468},
                          {1.9779984951, -2.4285922050, 0.4505937099},
                          {0.0259040371, 0.7827717662, -0.8086757660}}};
const Mat3 kLmsToXyz = inverse(kXyzToLms);
const Mat3 kLabToLms = inverse(kLmsToLab);

constexpr double kPi = 3.14159265358979323846;

}  // namespace

const Mat3& lab_to_lms_roots() { return kLabToLms; }
const Mat3& lms_to_xyz() { return kLmsToXyz; }

Mat3 multiply(const Mat3& a, const Mat3& b) {
    Mat3 m{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k) m[i][j] += a[i][k] * b[k][j];
    return m;
}

Mat3 inverse(const Mat3& m) {
    const double c00 = m[1][1] * m[2][2] - m[1][2] * m[2][1], c01 = m[1][2] * m[2][0] - m[1][0] * m[2][2],
                 c02 = m[1][0] * m[2][1] - m[1][1] * m[2][0];
    const double inv_det = 1.0 / (m[0][0] * c00 + m[0][1] * c01 + m[0][2] * c02);
    return {{{c00 * inv_det, (m[0][2] * m[2][1] - m[0][1] * m[2][2]) * inv_det, (m[0][1] * m[1][2] - m[0][2] * m[1][1]) * inv_det},
             {c01 * inv_det, (m[0][0] * m[2][2] - m[0][2] * m[2][0]) * inv_det, (m[0][2] * m[1][0] - m[0][0] * m[1][2]) * inv_det},
             {c02 * inv_det, (m[0][1] * m[2][0] - m[0][0] * m[2][1]) * inv_det, (m[0][0] * m[1][1] - m[0][1] * m[1][0]) * inv_det}}};
}

Vec3 from_xyz(const Vec3& xyz) {
    Vec3 lms = apply(kXyzToLms, xyz);
    for (double& c : lms) c = std::cbrt(c);
    return apply(kLmsToLab, lms);
}

Vec3 to_xyz(const Vec3& lab) {
    Vec3 lms = apply(kLabToLms, lab);
    for (double& c : lms) c = c * c * c;
    return apply(kLmsToXyz, lms);
}

double hue_degrees(const Vec3& lab) {
    const double h = std::atan2(lab[2], lab[1]) * 180.0 / kPi;
    return h < 0 ? h + 360.0 : h;
}

double chroma(const Vec3& lab) { return std::hypot(lab[1], lab[2]); }

double hue_difference(double a, double b) {
    const double d = std::fmod(std::fabs(a - b), 360.0);
    return d > 180.0 ? 360.0 - d : d;
}

}  // namespace spectrace::oklab
