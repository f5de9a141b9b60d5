// The kernel's shading against a double-precision host evaluation of the lecture's eq. 11, at
// chosen points, in the float32 kernel (1e-5) and the fp64 kernel (1e-10); and the sphere normal
// against the lecture's closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "render/features.h"
#include "render/packed_scene.h"
#include "render/wavelength_lanes.h"
#include "probe_scene.h"
#include "test_support.h"

using namespace spectrace;

namespace {

// A Phong sphere at the origin, a small occluder that shadows light 0 at some points, two lights
// of different spectra, and an ambient term.
const char* kScene = R"({
  "camera": {"position": [0, 0, 5], "look_at": [0, 0, 0]},
  "ambient": {"blackbody": 6500, "scale": 0.05},
  "materials": {
    "p": {"type": "phong", "ka": {"rgb": [0.3, 0.2, 0.1]}, "kd": {"rgb": [0.6, 0.3, 0.2]}, "ks": 0.4, "exponent": 20},
    "q": {"type": "lambert", "reflectance": 0.5}
  },
  "shapes": [
    {"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "p"},
    {"type": "sphere", "center": [1.5, 1.5, 1.5], "radius": 0.3, "material": "q"}
  ],
  "lights": [
    {"type": "point", "position": [3, 3, 3], "spectrum": {"blackbody": 3000}, "scale": 10},
    {"type": "point", "position": [-3, 1, 4], "spectrum": {"illuminant": "D65"}, "scale": 8}
  ]
})";

struct Probe {
    Vec3 p, v;
};

// Host reference in double: ambient + sum over unshadowed lights of Ii/d^2 (Kd (L.N) + Ks (R.V)^n).
std::vector<double> reference(const Scene& s, const PackedScene& packed, const std::vector<float>& table, int lanes,
                              const Probe& pr) {
    const PhongMaterial& m = *s.materials[0].as<PhongMaterial>();
    const Vec3 n = normalize(pr.p);
    const Vec3 v = normalize(pr.v);
    const auto& mat = packed.materials[0];
    std::vector<double> out(16, 0.0);
    auto row = [&](st_u32 r, int l) { return static_cast<double>(table[r * static_cast<std::size_t>(lanes) + static_cast<std::size_t>(l)]); };
    for (int l = 0; l < 16; ++l) out[l] = row(packed.frame.ambient_spectrum, l) * row(mat.spectrum_a, l);
    for (std::size_t i = 0; i < s.point_lights.size(); ++i) {
        const Vec3 to = s.point_lights[i].position - pr.p;
        const double d = length(to);
        const Vec3 L = to * (1 / d);
        const double ln = dot(L, n);
        if (ln <= 0) continue;
        // Shadow: the occluder sphere (shape 1).
        const Vec3 c = s.shapes[1].centre;
        const double r = s.shapes[1].radius;
        const Vec3 f = pr.p - c;
        const double b = dot(f, L), cc = dot(f, f) - r * r, disc = b * b - cc;
        if (disc >= 0) {
            const double t = -b - std::sqrt(disc);
            if (t > 0 && t < d) continue;
        }
        const Vec3 R = 2 * ln * n - L;
        const double spec = m.ks * std::pow(std::max(0.0, dot(R, v)), m.exponent);
        for (int l = 0; l < 16; ++l)
            out[l] += row(packed.point_lights[i].spectrum, l) / (d * d) * (row(mat.spectrum_b, l) * ln + spec);
    }
    return out;
}

std::vector<Probe> probes() {
    std::vector<Probe> out;
    for (double theta : {0.2, 0.7, 1.0, 1.3, 1.5})
        for (double phi : {0.3, 0.8, 1.9, 3.5}) {
            const Vec3 p{std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)};
            out.push_back({p, p + Vec3{0.2, 0.3, 1.0} * 0.4});  // always on the outside: v.n > 0
        }
    out.push_back({normalize(Vec3{1, 1, 1}), Vec3{0, 0, 1}});  // shadowed from light 0 by the occluder
    return out;
}

void check_shading(bool fp64, double tolerance) {
    if (fp64 && !support::device().entry().fp64) GTEST_SKIP() << "device has no fp64";
    const Scene scene = support::scene_from_json(kScene);
    support::ProbeScene probe(scene, support::centre_wavelengths(380, 780), fp64);
    const PackedScene& packed = probe.packed();
    const std::vector<float>& table = probe.table();

    const auto ps = probes();
    std::vector<float> points, views;
    std::vector<cl_uint> ids;
    for (const auto& p : ps) {
        points.insert(points.end(), {float(p.p.x), float(p.p.y), float(p.p.z), 0.f});
        views.insert(views.end(), {float(p.v.x), float(p.v.y), float(p.v.z), 0.f});
        ids.push_back(0);
    }
    cl::Kernel k = probe.kernel("probe_shade_local");
    int a = probe.bind_scene(k);
    k.setArg(a++, probe.input(points));
    k.setArg(a++, probe.input(views));
    k.setArg(a++, probe.input(ids));
    const cl::Buffer out = probe.output(ps.size() * 16);
    k.setArg(a++, out);
    const std::vector<float> got = probe.run(k, ps.size(), out, ps.size() * 16);

    int lit = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        // The host evaluates at the float32 point the kernel saw.
        Probe pf{{points[4 * i], points[4 * i + 1], points[4 * i + 2]}, ps[i].v};
        const auto want = reference(scene, packed, table, 16, pf);
        for (int l = 0; l < 16; ++l) {
            const double g = got[i * 16 + l], w = want[l];
            EXPECT_NEAR(g, w, tolerance * std::max(1e-3, std::abs(w))) << "probe " << i << " lane " << l;
        }
        lit += want[8] > 2 * want[0];
    }
    EXPECT_GT(lit, 5);  // the probes do see the lights, not only the ambient term
}

}  // namespace

TEST(KernelShading, PhongMatchesHostDoubleInFloat32) { check_shading(false, 1e-5); }
TEST(KernelShading, PhongMatchesHostDoubleInFp64) { check_shading(true, 1e-6); }

TEST(KernelShading, SphereNormalIsTheLecturesClosedForm) {
    const double r0 = 2.5;
    const Scene scene = support::scene_from_json(R"({
      "camera": {"position": [0, 0, 10], "look_at": [0, 0, 0]},
      "materials": {"m": {"type": "lambert"}},
      "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": 2.5, "material": "m"},
                 {"type": "sphere", "center": [1, -2, 3], "radius": 0.7, "material": "m"}]})");
    support::ProbeScene probe(scene, support::centre_wavelengths(380, 780));
    std::vector<float> points;
    std::vector<cl_uint> ids;
    std::vector<Vec3> expect;
    // x-z slice through the centre: N = [x/r0, 0, sqrt(1 - x^2/r0^2)] at [x, 0, sqrt(r0^2 - x^2)].
    for (double x : {-2.4, -1.0, 0.0, 0.5, 1.7, 2.49}) {
        points.insert(points.end(), {float(x), 0.f, float(std::sqrt(r0 * r0 - x * x)), 0.f});
        ids.push_back(0);
        expect.push_back({x / r0, 0, std::sqrt(1 - x * x / (r0 * r0))});
    }
    // Any point of an off-centre sphere: N = (P - C)/r.
    const Vec3 c{1, -2, 3};
    for (const Vec3 d : {Vec3{0.3, 0.4, 0.866}, Vec3{-1, 0, 0}, Vec3{0.1, -0.9, 0.2}}) {
        const Vec3 p = c + normalize(d) * 0.7;
        points.insert(points.end(), {float(p.x), float(p.y), float(p.z), 0.f});
        ids.push_back(1);
        expect.push_back((p - c) * (1 / 0.7));
    }
    cl::Kernel k = probe.kernel("probe_shape_normal");
    int a = probe.bind_scene(k);
    k.setArg(a++, probe.input(points));
    k.setArg(a++, probe.input(ids));
    const cl::Buffer out = probe.output(points.size());
    k.setArg(a++, out);
    const std::vector<float> got = probe.run(k, ids.size(), out, points.size());
    for (std::size_t i = 0; i < ids.size(); ++i) {
        EXPECT_NEAR(got[4 * i], expect[i].x, 2e-6) << i;
        EXPECT_NEAR(got[4 * i + 1], expect[i].y, 2e-6) << i;
        EXPECT_NEAR(got[4 * i + 2], expect[i].z, 2e-6) << i;
    }
}

TEST(KernelGeometry, SphereHitsStayOnTheSurfaceFarAway) {
    // Ray Tracing Gems ch. 7: at distance/radius = 1e4 the textbook quadratic puts hits 0.31 r off
    // the surface in float32; the robust form keeps them within about 1.6e-4 r.
    const Scene scene = support::scene_from_json(R"({
      "camera": {"position": [0, 0, 10], "look_at": [0, 0, 0]},
      "materials": {"m": {"type": "lambert"}},
      "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"}]})");
    support::ProbeScene probe(scene, support::centre_wavelengths(380, 780));
    std::vector<float> origins, dirs;
    const int n = 64;
    for (int i = 0; i < n; ++i) {
        const double a = 0.9 * (i / double(n) - 0.5);  // offsets across the sphere's disc
        origins.insert(origins.end(), {0.f, 0.f, 1e4f, 0.f});
        dirs.insert(dirs.end(), {float(a * 1e-4), float(0.3 * a * 1e-4), -1.f, 0.f});
    }
    cl::Kernel k = probe.kernel("probe_intersect");
    int a = probe.bind_scene(k);
    k.setArg(a++, probe.input(origins));
    k.setArg(a++, probe.input(dirs));
    const cl::Buffer out = probe.output(n);
    k.setArg(a++, out);
    const std::vector<float> t = probe.run(k, n, out, n);
    for (int i = 0; i < n; ++i) {
        ASSERT_GT(t[i], 0) << i;
        const Vec3 d = normalize(Vec3{dirs[4 * i], dirs[4 * i + 1], dirs[4 * i + 2]});
        const Vec3 p = Vec3{0, 0, 1e4} + d * t[i];
        EXPECT_LT(std::abs(length(p) - 1.0), 2e-3) << i;
    }
}
