// The rainbow: a water drop lit by a collimated beam sends the light of one internal reflection
// back at most 4r - 2i from the antisolar direction, where the deviation is stationary (Descartes,
// 1637): cos^2 i = (n^2 - 1) / 3, sin i = n sin r. The light tracer must put the primary bow's peak
// there for each wavelength, with the catalogue's water.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <fmt/format.h>

#include "spectral/ior.h"
#include "test_support.h"

using namespace spectrace;

namespace {

double descartes_primary_deg(double n) {
    const double i = std::acos(std::sqrt((n * n - 1) / 3)), r = std::asin(std::sin(i) / n);
    return (4 * r - 2 * i) * 180 / M_PI;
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
