// The lens caustic of scenes/caustic.json: past its focus the table catches each wavelength's
// light as a disc whose size the lens's two spherical surfaces and the catalogue index set, and
// blue, focused nearest the lens, spreads widest. The check traces the spot's rays through the
// two spheres (Snell's law, Fresnel-weighted) to the table and compares each bin's RMS disc
// radius with the render's, measured on the table: the camera ray through each pixel meets it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "spectral/ior.h"
#include "test_support.h"

using namespace spectrace;

namespace {

constexpr double kApertureScale = 0.05, kHeight = 0.4;      // the scene's lens transform
constexpr double kCurvature = 6.32, kEdge = 0.04;          // tools/make_lens.py (unit aperture)

// The far (exit) or near (entry) hit of a ray with a sphere; false on a miss.
bool sphere_hit(Vec3 o, Vec3 d, Vec3 c, double r, bool far, Vec3* p) {
    const Vec3 oc = o - c;
    const double b = dot(oc, d), disc = b * b - (dot(oc, oc) - r * r);
    if (disc < 0) return false;
    *p = o + d * (-b + (far ? 1 : -1) * std::sqrt(disc));
    return true;
}

struct Disc {
    double x = 0, z = 0;   // centroid on the table
    double rms = 0;        // radius about the centroid, metres
    double outer = 0;      // the farthest ray from the centroid
};

// Rays from the spot uniformly over its cone (which the lens holds), through both caps.
Disc traced_disc(const PointLight& spot, double n) {
    const double sag = kCurvature - std::sqrt(kCurvature * kCurvature - 1), half = kEdge / 2 + sag;
    const double rc = kCurvature * kApertureScale;
    const Vec3 top{0, kHeight + (half - kCurvature) * kApertureScale, 0}, bottom{0, kHeight - (half - kCurvature) * kApertureScale, 0};
    const Vec3 axis = normalize(Vec3{0, kHeight, 0} - spot.position);
    const Vec3 a = normalize(cross(axis, Vec3{0, 0, 1})), b = cross(axis, a);
    const double cos_max = spot.cos_outer;
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u01(0, 1);
    double w = 0, sx = 0, sz = 0, sxx = 0, szz = 0;
    std::vector<Vec3> hits;
    for (int i = 0; i < 400000; ++i) {
        const double cz = 1 - u01(rng) * (1 - cos_max), sz_ = std::sqrt(1 - cz * cz), phi = 2 * M_PI * u01(rng);
        const Vec3 d = axis * cz + (a * std::cos(phi) + b * std::sin(phi)) * sz_;
        Vec3 p, q, d2, d3;
        // The spot's smooth edge, as kernels/width/lights.cl's cone_factor.
        const double x = std::clamp((cz - spot.cos_outer) / (spot.cos_inner - spot.cos_outer), 0.0, 1.0);
        double t = x * x * (3 - 2 * x);
        if (!sphere_hit(spot.position, d, top, rc, false, &p)) continue;
        if (std::hypot(p.x, p.z) > kApertureScale) continue;  // outside the aperture: the edge or nothing
        if (!support::refract(d, normalize(p - top), 1 / n, &d2, &t)) continue;
        if (!sphere_hit(p, d2, bottom, rc, true, &q) || std::hypot(q.x, q.z) > kApertureScale) continue;
        if (!support::refract(d2, -normalize(q - bottom), n, &d3, &t) || d3.y >= 0) continue;
        const Vec3 h = q + d3 * (-q.y / d3.y);
        hits.push_back(h);
        w += t;
        sx += t * h.x;
        sz += t * h.z;
        sxx += t * h.x * h.x;
        szz += t * h.z * h.z;
    }
    Disc disc;
    disc.x = sx / w;
    disc.z = sz / w;
    disc.rms = std::sqrt(sxx / w - disc.x * disc.x + szz / w - disc.z * disc.z);
    for (const Vec3& h : hits) disc.outer = std::max(disc.outer, std::hypot(h.x - disc.x, h.z - disc.z));
    return disc;
}

}  // namespace

TEST(Caustic, EachWavelengthsDiscOnTheTableMatchesARayTraceThroughTheLens) {
    Scene s = support::shipped_scene("caustic", 320, 180, 16);
    s.spectral.bins = 8;
    s.spectral.jitter = false;
    // Only the spot, narrowed to inside the lens (whose rim is 3.07 degrees off its axis), and
    // only the light's first diffuse vertex (no table light re-imaged by the lens): the table's
    // light is then the caustic alone, with faint ghosts from reflections inside the lens, which
    // the window below leaves out where they fall outside the disc.
    s.render.max_diffuse_depth = 1;
    s.shapes.erase(std::remove_if(s.shapes.begin(), s.shapes.end(),
                                  [&](const Shape& sh) { return s.materials[static_cast<std::size_t>(sh.material)].emission() != nullptr; }),
                   s.shapes.end());
    ASSERT_EQ(s.point_lights.size(), 1u);
    PointLight& spot = s.point_lights[0];
    spot.cos_inner = std::cos(2.8 * M_PI / 180);
    spot.cos_outer = std::cos(3.0 * M_PI / 180);
    const RenderResult r = render(support::device(), s);
    ASSERT_EQ(r.stats.nonfinite, 0u);

    // Each pixel's point on the table (y = 0), through the pinhole camera.
    const Camera& c = s.camera;
    const Vec3 f = normalize(c.look_at - c.position), right = normalize(cross(f, c.up)), up = cross(right, f);
    const double hh = std::tan(c.vertical_fov_deg * M_PI / 360), hw = hh * r.width / r.height;
    const std::size_t nb = 8;
    std::vector<double> rendered(nb), traced(nb);
    for (std::size_t bin = 0; bin < nb; ++bin) {
        const Disc expected = traced_disc(spot, catalogue_glass("N-SF11")->at(r.bins.centre(static_cast<int>(bin))));
        const double window = 1.3 * expected.outer;
        double w = 0, sx = 0, sz = 0, sxx = 0, szz = 0;
        for (int y = 0; y < r.height; ++y)
            for (int x = 0; x < r.width; ++x) {
                const double v = r.spectral[(static_cast<std::size_t>(y) * r.width + x) * nb + bin];
                const Vec3 d = f + right * (((x + 0.5) / r.width * 2 - 1) * hw) + up * ((1 - (y + 0.5) / r.height * 2) * hh);
                if (v <= 0 || d.y >= 0) continue;
                const Vec3 h = c.position + d * (-c.position.y / d.y);
                if (std::hypot(h.x - expected.x, h.z - expected.z) > window) continue;
                // The table area a pixel covers: its solid angle (cos^3 of its angle off the
                // axis: 1/|d|^3, f being unit) times distance squared over the incidence cosine.
                // Weighted by it, the sums are the disc's power, not its image.
                const double area = std::pow(length(h - c.position), 2) / std::pow(length(d), 3) / (std::abs(d.y) / length(d));
                w += v * area;
                sx += v * area * h.x;
                sz += v * area * h.z;
                sxx += v * area * h.x * h.x;
                szz += v * area * h.z * h.z;
            }
        ASSERT_GT(w, 0) << "bin " << bin;
        const double mx = sx / w, mz = sz / w;
        rendered[bin] = std::sqrt(sxx / w - mx * mx + szz / w - mz * mz);
        traced[bin] = expected.rms;
        EXPECT_LT(std::hypot(mx - expected.x, mz - expected.z), 0.05 * expected.rms) << "bin " << bin << ": centroid";
        EXPECT_NEAR(rendered[bin] / traced[bin], 1.0, 0.03)
            << "bin " << bin << " at " << r.bins.centre(static_cast<int>(bin)) << " nm: rendered " << rendered[bin] << " m, traced "
            << traced[bin] << " m";
    }
    // Blue spreads widest: each bin's disc is smaller than the one before, and the bluest is
    // well beyond the reddest (the chromatic aberration the scene shows).
    for (std::size_t bin = 1; bin < nb; ++bin) EXPECT_LT(rendered[bin], rendered[bin - 1]) << "bin " << bin;
    EXPECT_GT(rendered.front() / rendered.back(), 1.15);
}
