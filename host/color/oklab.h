// Oklab (Björn Ottosson, 2020): a perceptual colour space whose hue lines stay where the eye
// sees one hue, including the blues where CIELAB bends towards purple. Used to keep hue while a
// colour is mapped into a display's gamut, and to measure hue in the tests.
#pragma once

#include <array>

namespace spectrace::oklab {

using Vec3 = std::array<double, 3>;
using Mat3 = std::array<Vec3, 3>;

// CIE XYZ (D65, white Y = 1) to Oklab (L, a, b): white is (1, 0, 0). Negative LMS responses keep
// their sign through the cube root, so imaginary colours map somewhere finite.
Vec3 from_xyz(const Vec3& xyz);
Vec3 to_xyz(const Vec3& lab);

// Hue angle in degrees [0, 360) and chroma of an Oklab colour.
double hue_degrees(const Vec3& lab);
double chroma(const Vec3& lab);

// The smallest difference between two hue angles in degrees, in [0, 180].
double hue_difference(double a, double b);

// to_xyz in its two linear steps, for code that walks many Oklab colours: Oklab to the cube roots
// of LMS, then (after cubing) LMS to XYZ.
const Mat3& lab_to_lms_roots();
const Mat3& lms_to_xyz();

inline Vec3 apply(const Mat3& m, const Vec3& v) {
    return {m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2], m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
            m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2]};
}
Mat3 multiply(const Mat3& a, const Mat3& b);
Mat3 inverse(const Mat3& m);

}  // namespace spectrace::oklab
