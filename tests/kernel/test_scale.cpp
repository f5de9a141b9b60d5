// Tiny and huge scenes: the same scene at 1e-4 and 1e4 times its size renders the same image.
// Ray origins are offset by a few ulps of the hit point's own magnitude, not by one fixed epsilon,
// so self-intersection stays away at every scale.
#include <gtest/gtest.h>

#include <cmath>

#include "render/renderer.h"
#include "scene/scene_loader.h"
#include "test_support.h"

using namespace spectrace;

namespace {

// Every length times k, point-light intensities times k^2 (so irradiance I/d^2 is unchanged).
Scene scaled(Scene s, double k) {
    s.camera.position = s.camera.position * k;
    s.camera.look_at = s.camera.look_at * k;
    for (Shape& sh : s.shapes) {
        sh.centre = sh.centre * k;
        sh.radius *= k;
        sh.point = sh.point * k;
        sh.edge_u = sh.edge_u * k;
        sh.edge_v = sh.edge_v * k;
        for (auto& p : sh.convex.planes) p[3] *= k;
        for (Vec3& v : sh.convex.mesh.positions) v = v * k;
        for (Vec3& v : sh.mesh.positions) v = v * k;
    }
    for (Material& m : s.materials)
        if (auto* c = m.as<CheckerMaterial>()) c->cell_size *= k;
    for (PointLight& l : s.point_lights) {
        l.position = l.position * k;
        l.intensity = Spectrum(l.intensity.kind(), l.intensity.scale() * k * k);
    }
    return s;
}

double fraction_close(const RenderResult& a, const RenderResult& b, double tolerance) {
    double peak = 0;
    for (float v : a.xyz) peak = std::max(peak, double(v));
    std::size_t close = 0;
    for (std::size_t i = 0; i < a.xyz.size(); ++i) close += std::abs(a.xyz[i] - b.xyz[i]) <= tolerance * peak;
    return double(close) / double(a.xyz.size());
}

void check_scale_invariance(const char* file) {
    Scene s = load_scene(std::string(SPECTRACE_SOURCE_DIR "/scenes/") + file);
    s.film.width = 64;
    s.film.height = 36;
    s.render.spp = 2;
    const RenderResult ref = render(support::device(), s);
    for (double k : {1e-4, 1e4}) {
        const RenderResult r = render(support::device(), scaled(s, k));
        EXPECT_EQ(r.stats.nonfinite, 0u) << file << " x" << k;
        // Pixels on silhouettes and checker edges may flip with rounding; everything else agrees.
        const double f = fraction_close(ref, r, 2e-3);
        EXPECT_GE(f, 0.99) << file << " x" << k;
    }
}

}  // namespace

TEST(Scale, PhongSpheresRendersTheSameTinyAndHuge) { check_scale_invariance("phong-spheres.json"); }
TEST(Scale, GlassAndPrismsRenderTheSameTinyAndHuge) { check_scale_invariance("tir.json"); }
