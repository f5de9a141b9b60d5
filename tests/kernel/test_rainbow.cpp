// The rainbow: a water drop lit by a collimated beam sends the light of one internal reflection
// back at most 4r - 2i from the antisolar direction, where the deviation is stationary (Descartes,
// 1637): cos^2 i = (n^2 - 1) / 3, sin i = n sin r. The light tracer must put the primary bow's peak
// there for each wavelength, with the catalogue's water; and its light is polarised along the bow.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <fmt/format.h>

#include "spectral/ior.h"
#include "test_support.h"
#include "util/vec3.h"

using namespace spectrace;

namespace {

double descartes_primary_deg(double n) {
    const double i = std::acos(std::sqrt((n * n - 1) / 3)), r = std::asin(std::sin(i) / n);
    return (4 * r - 2 * i) * 180 / M_PI;
}

// Fresnel's s and p power reflectances from index n1 into n2 at incidence cosine ci.
std::pair<double, double> reflectances(double ci, double n1, double n2) {
    const double st = n1 / n2 * std::sqrt(std::max(0.0, 1 - ci * ci));
    if (st >= 1) return {1, 1};
    const double ct = std::sqrt(1 - st * st);
    const double rs = (n1 * ci - n2 * ct) / (n1 * ci + n2 * ct), rp = (n2 * ci - n1 * ct) / (n2 * ci + n1 * ct);
    return {rs * rs, rp * rp};
}

// A geometric-optics drop of index n in a uniform beam: the power it sends into angles [lo, hi)
// from the antisolar direction by external reflection (at 2i) and by one internal reflection (at
// 4r - 2i), in the s part (across the plane of scattering: along the bow) and the p part, summed
// over impact parameters b = sin i weighted by the beam's area, 2b db.
std::pair<double, double> drop_oracle(double n, double lo, double hi) {
    const int steps = 400000;
    double s = 0, p = 0;
    for (int j = 0; j < steps; ++j) {
        const double b = (j + 0.5) / steps, i = std::asin(b), r = std::asin(b / n), w = 2 * b / steps;
        const auto [rs, rp] = reflectances(std::cos(i), 1, n);
        const auto [ris, rip] = reflectances(std::cos(r), n, 1);
        const double outside = 2 * i * 180 / M_PI, once = (4 * r - 2 * i) * 180 / M_PI;
        if (outside >= lo && outside < hi) { s += w * rs; p += w * rp; }
        if (once >= lo && once < hi) { s += w * (1 - rs) * ris * (1 - rs); p += w * (1 - rp) * rip * (1 - rp); }
    }
    return {s, p};
}

}  // namespace

TEST(Rainbow, PrimaryBowPeaksAtDescartesAnglePerWavelength) {
    // A drop of radius 1 cm at the origin, a beam of three laser lines along -z just covering it,
    // and a white screen 10 m back towards the light (z = 10). The camera, behind the drop on the
    // axis, sees the whole screen; every pixel's angle from the antisolar axis is known, so the
    // bow's light is binned by angle over all azimuths (0.01 degree bins).
    const double D = 10, R = 0.01;
    const std::vector<double> lines{450, 550, 650};
    const Scene s = support::scene_from_json(fmt::format(R"({{
      "camera": {{"position": [0, 0, -0.5], "look_at": [0, 0, 10], "up": [0, 1, 0], "fov": 84}},
      "film": {{"width": 640, "height": 640}},
      "spectral": {{"range": [400, 700], "bins": 4}},
      "render": {{"integrator": "light", "spp": 48, "max_depth": 6, "seed": 7}},
      "materials": {{"water": {{"type": "dielectric", "ior": {{"catalogue": "water"}}}},
                    "screen": {{"type": "lambert", "reflectance": 1}}}},
      "shapes": [{{"type": "sphere", "center": [0, 0, 0], "radius": {R}, "material": "water"}},
                 {{"type": "rectangle", "corner": [-12, -12, {D}], "edge_u": [24, 0, 0], "edge_v": [0, 24, 0], "material": "screen"}}],
      "lights": [{{"type": "beam", "center": [0, 0, 0.5], "direction": [0, 0, -1], "radius": {r},
                  "spectrum": {{"lines": [[450, 1], [550, 1], [650, 1]]}}}}]}})",
                                                             fmt::arg("R", R), fmt::arg("D", D), fmt::arg("r", R * 1.001)));
    const RenderResult r = render(support::device(), s);
    ASSERT_EQ(r.stats.nonfinite, 0u);
    ASSERT_EQ(r.bins.lines().size(), 3u);
    // Pixel -> the screen point its ray meets -> the angle there from the axis, seen from the drop.
    const double h = std::tan(84.0 / 2 * M_PI / 180);
    const double bin_deg = 0.01;
    const int nbins = static_cast<int>(60 / bin_deg);
    for (std::size_t l = 0; l < lines.size(); ++l) {
        std::vector<double> profile(static_cast<std::size_t>(nbins), 0.0), area(static_cast<std::size_t>(nbins), 0.0);
        for (int y = 0; y < r.height; ++y)
            for (int x = 0; x < r.width; ++x) {
                const double u = (2 * (x + 0.5) / r.width - 1) * h, v = (1 - 2 * (y + 0.5) / r.height) * h;
                // The camera looks along +z with up +y, so right is -x: the point is (-u, v) * 10.5.
                const double rho = std::hypot(u, v) * (D + 0.5);
                const double theta = std::atan2(rho, D) * 180 / M_PI;
                const int k = static_cast<int>(theta / bin_deg);
                if (k < 0 || k >= nbins) continue;
                profile[static_cast<std::size_t>(k)] += r.lines[(static_cast<std::size_t>(y) * r.width + x) * lines.size() + l];
                area[static_cast<std::size_t>(k)] += 1;
            }
        // The primary bow: the brightest angle between 35 and 45 degrees (mean per pixel in the bin).
        int best = -1;
        double peak = 0;
        for (int k = static_cast<int>(35 / bin_deg); k < static_cast<int>(45 / bin_deg); ++k) {
            const auto i = static_cast<std::size_t>(k);
            if (area[i] < 20) continue;
            const double mean = profile[i] / area[i];
            if (mean > peak) { peak = mean; best = k; }
        }
        ASSERT_GE(best, 0) << lines[l] << " nm";
        const double measured = (best + 0.5) * bin_deg;
        const double expected = descartes_primary_deg(catalogue_glass("water")->at(lines[l]));
        if (std::getenv("SPECTRACE_RAINBOW_DEBUG")) std::printf("%g nm: measured %.3f, Descartes %.3f\n", lines[l], measured, expected);
        EXPECT_NEAR(measured, expected, 0.1) << lines[l] << " nm: n = " << catalogue_glass("water")->at(lines[l]);
    }
}

TEST(Rainbow, PrimaryBowIsPolarisedAlongTheBow) {
    // The same drop and screen, with a polarising sheet just in front of the screen, its axis along
    // x and then along y (the screen, seen through it, is halved alike in both). The bow's light is
    // polarised along the bow, with degree P (its internal reflection meets the drop's back near
    // Brewster's angle): at azimuth phi about the axis the sheet along x passes I (1 - P cos 2phi) / 2
    // and the one along y I (1 + P cos 2phi) / 2, so over a band of angles
    // (seen obliquely, a sheet passes its axis's part across the ray: below), so two sheets give
    // each pixel's s and p parts. Their degree of polarisation over bands of angle, against the
    // geometric-optics drop: at the bow's peak about 0.91 (0.92 for Descartes's ray itself; Können
    // 1985 gives about 0.96 for sunlight's finite disc), falling inside the bow, and the faint
    // external reflection beyond it about 0.24. Over seeds 7-10 P varies by 0.006 (one standard
    // deviation): the tolerance is four.
    // One line at 550 nm, in water of that wavelength's index.
    const double D = 10, R = 0.01, n = catalogue_glass("water")->at(550), bow = descartes_primary_deg(n);
    auto render_with_axis = [&](const char* axis) {
        return render(support::device(), support::scene_from_json(fmt::format(R"({{
      "camera": {{"position": [0, 0, -0.5], "look_at": [0, 0, 10], "up": [0, 1, 0], "fov": 84}},
      "film": {{"width": 480, "height": 480}},
      "spectral": {{"range": [400, 700], "bins": 4}},
      "render": {{"integrator": "light", "spp": 32, "max_depth": 6, "seed": 7}},
      "materials": {{"water": {{"type": "dielectric", "ior": {n}}},
                    "screen": {{"type": "lambert", "reflectance": 1}}, "sheet": {{"type": "polariser", "axis": {axis}}}}},
      "shapes": [{{"type": "sphere", "center": [0, 0, 0], "radius": {R}, "material": "water"}},
                 {{"type": "rectangle", "corner": [-12, -12, {D}], "edge_u": [24, 0, 0], "edge_v": [0, 24, 0], "material": "screen"}},
                 {{"type": "rectangle", "corner": [-12, -12, {Dp}], "edge_u": [24, 0, 0], "edge_v": [0, 24, 0], "material": "sheet"}}],
      "lights": [{{"type": "beam", "center": [0, 0, 0.5], "direction": [0, 0, -1], "radius": {r},
                  "spectrum": {{"lines": [[550, 1]]}}}}]}})",
                                                                     fmt::arg("R", R), fmt::arg("D", D), fmt::arg("Dp", D - 0.05),
                                                                     fmt::arg("r", R * 1.001), fmt::arg("axis", axis), fmt::arg("n", n))));
    };
    const RenderResult x = render_with_axis("[1, 0, 0]"), y = render_with_axis("[0, 1, 0]");
    ASSERT_EQ(x.stats.nonfinite + y.stats.nonfinite, 0u);
    const double h = std::tan(84.0 / 2 * M_PI / 180);
    // The bands: the bow's peak, wider ones inside it, and beyond it (the image reaches 47 degrees).
    for (auto [lo, hi] : {std::pair{bow - 0.3, bow + 0.3}, {bow - 0.6, bow + 0.3}, {bow - 1.5, bow + 0.3}, {bow - 6, bow + 0.3},
                          {43.0, 46.0}}) {
        double along = 0, across = 0;  // the s (along the bow) and p parts over the band
        for (int py = 0; py < x.height; ++py)
            for (int px = 0; px < x.width; ++px) {
                const double u = (2 * (px + 0.5) / x.width - 1) * h, v = (1 - 2 * (py + 0.5) / x.height) * h;
                // The camera looks along +z with up +y, so right is -x: the screen point is (-u, v) * 10.5.
                const Vec3 k = normalize(Vec3{-u * (D + 0.5), v * (D + 0.5), D});
                const double theta = std::acos(k.z) * 180 / M_PI;
                if (theta < lo || theta >= hi) continue;
                // The sheet passes its axis's part across the ray: the fraction of light polarised
                // along s (across the plane of scattering, along the bow) that it keeps is
                // cos^2 of the angle between s and that part.
                const Vec3 s = normalize(cross(Vec3{0, 0, 1}, k)), p = cross(k, s);
                auto kept = [&](Vec3 axis) { return dot(axis, s) * dot(axis, s) / (dot(axis, s) * dot(axis, s) + dot(axis, p) * dot(axis, p)); };
                const double cx = kept({1, 0, 0}), cy = kept({0, 1, 0});
                if (std::abs(cy - cx) < 0.5) continue;  // near 45 degrees the two sheets tell s from p poorly
                const std::size_t i = static_cast<std::size_t>(py) * x.width + px;
                // I_x = I_p + (I_s - I_p) cx and I_y = I_p + (I_s - I_p) cy.
                const double diff = (y.lines[i] - x.lines[i]) / (cy - cx), ip = x.lines[i] - diff * cx;
                across += ip;
                along += ip + diff;
            }
        const auto [os, op] = drop_oracle(n, lo, hi);
        const double measured = (along - across) / (along + across), expected = (os - op) / (os + op);
        if (std::getenv("SPECTRACE_RAINBOW_DEBUG"))
            std::printf("band %.2f-%.2f degrees: P = %.4f, oracle %.4f\n", lo, hi, measured, expected);
        EXPECT_NEAR(measured, expected, 0.025) << "band " << lo << "-" << hi << " degrees";
        if (lo == bow - 0.3) {
            EXPECT_GE(expected, 0.9);
            EXPECT_GE(measured, 0.9 - 0.025) << "the bow's peak: polarised along the bow";
        }
    }
}
