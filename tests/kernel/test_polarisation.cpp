// Polarisation through whole renders: Malus's law behind a rotated polariser, Brewster's angle,
// a pile of plates and a prism's two faces against the closed forms of Fresnel's s and p
// amplitudes, and the rule that compiles it in only where a scene needs it.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include <fmt/format.h>

#include "render/features.h"
#include "render/renderer.h"
#include "polarisation_scenes.h"
#include "test_support.h"
#include "util/vec3.h"

using namespace spectrace;

namespace {

constexpr double kDeg = M_PI / 180.0;

// A beam along +x, linearly polarised at `beam_deg` (from the horizontal -z, counter-clockwise
// towards +y as seen looking into the beam), through a polariser sheet at x = 1 whose axis is
// `axis_deg` the same way (k1 = 1 along it, `blocked` across), onto a Lambert screen at x = 3 that the camera sees from the side: every particle
// takes the same path whatever the angles, so the image scales with the polariser's factor.
std::string malus_scene(double beam_deg, double axis_deg, double blocked, const char* integrator = "light") {
    const double t = axis_deg * kDeg;
    return fmt::format(R"({{
      "camera": {{"position": [1.6, 1.0, 2.0], "look_at": [3.0, 1.0, 0.0], "up": [0, 1, 0], "fov": 40}},
      "film": {{"width": 32, "height": 18}},
      "spectral": {{"range": [400, 700], "bins": 16}},
      "render": {{"integrator": "{}", "spp": 4, "max_depth": 3, "seed": 1}},
      "materials": {{"polariser": {{"type": "polariser", "axis": [0, {}, {}], "blocked": {}}},
                    "screen": {{"type": "lambert", "reflectance": 0.8}}}},
      "shapes": [
        {{"type": "rectangle", "corner": [1.0, 0.5, -0.5], "edge_u": [0, 1, 0], "edge_v": [0, 0, 1], "material": "polariser"}},
        {{"type": "rectangle", "corner": [3.0, 0.0, -1.0], "edge_u": [0, 0, 2], "edge_v": [0, 2, 0], "material": "screen"}}],
      "lights": [{{"type": "beam", "center": [0, 1, 0], "direction": [1, 0, 0],
                  "slit": {{"width": 0.2, "length": 0.2, "along": [0, 0, 1]}}, "spectrum": {{"illuminant": "D65"}},
                  "scale": 10, "polarisation": {{"linear": {}}}}}]}})",
                       integrator, std::sin(t), -std::cos(t), blocked, beam_deg);
}

// plane_under_sky (tests/support) with a glass of index 1.5 seen at `deg` through a polariser
// sheet halfway to the camera, its axis `axis_deg` from the plane of incidence's s axis (world x).
std::string glass_through_polariser(double deg, double axis_deg, const char* integrator, int spp) {
    const double a = deg * kDeg, t = axis_deg * kDeg;
    const Vec3 d{0, -std::cos(a), std::sin(a)}, x{1, 0, 0}, v = cross(x, d), c = Vec3{0, std::cos(a), -std::sin(a)} * 0.5;
    const Vec3 corner = c - x * 0.1 - v * 0.1, axis = x * std::cos(t) + v * std::sin(t);
    std::string json = support::plane_under_sky(deg, R"({"type": "dielectric", "ior": 1.5})", integrator);
    const std::string shapes = R"("shapes": [)";
    json.insert(json.find(shapes) + shapes.size(),
                fmt::format(R"({{"type": "rectangle", "corner": [{}, {}, {}], "edge_u": [0.2, 0, 0], "edge_v": [{}, {}, {}],
                              "material": "polariser"}}, )",
                            corner.x, corner.y, corner.z, 0.2 * v.x, 0.2 * v.y, 0.2 * v.z));
    const std::string materials = R"("materials": {)";
    json.insert(json.find(materials) + materials.size(),
                fmt::format(R"("polariser": {{"type": "polariser", "axis": [{}, {}, {}]}}, )", axis.x, axis.y, axis.z));
    const std::string four = R"("spp": 4)";
    json.replace(json.find(four), four.size(), fmt::format(R"("spp": {})", spp));
    return json;
}

// A camera looking along +z through a polariser sheet (axis along x, the plates' s axis, or y)
// and then `plates` parallel glass slabs (index 1.5, 0.1 thick) turned `deg` about x, at an
// emitter of radiance 1 behind them, small enough that no ray the plates turn aside (by 180 - 2 deg
// degrees) meets it, large enough that every ray reflected an even number of times does; the
// background is black.
std::string pile_of_plates(int plates, double deg, bool axis_along_s) {
    std::string boxes;
    for (int i = 0; i < plates; ++i)
        boxes += fmt::format(R"({{"type": "box", "size": [20, 20, 0.1], "material": "glass",
                                 "transform": {{"rotate": {{"axis": [1, 0, 0], "angle": {}}}, "translate": [0, 0, {}]}}}}, )",
                             deg, 2 + 0.5 * i);
    return fmt::format(R"({{"camera": {{"position": [0, 0, 0], "look_at": [0, 0, 1], "up": [0, 1, 0], "fov": 0.0002}},
        "film": {{"width": 4, "height": 4}}, "spectral": {{"range": [380, 780], "bins": 16, "sampling": "centres"}},
        "render": {{"integrator": "whitted", "spp": 1, "max_depth": 60, "min_branch_weight": 1e-9}},
        "materials": {{"glass": {{"type": "dielectric", "ior": 1.5}}, "polariser": {{"type": "polariser", "axis": [{}, {}, 0]}},
                      "lamp": {{"type": "emissive", "radiance": 1}}}},
        "shapes": [{} {{"type": "rectangle", "corner": [-0.1, -0.1, 0.5], "edge_u": [0.2, 0, 0], "edge_v": [0, 0.2, 0], "material": "polariser"}},
                   {{"type": "rectangle", "corner": [-5, -5, 30], "edge_u": [10, 0, 0], "edge_v": [0, 10, 0], "material": "lamp"}}]}})",
                       axis_along_s ? 1 : 0, axis_along_s ? 0 : 1, boxes);
}

// The s and p power transmittances of an interface from index ni to nt at cosines ci (incident)
// and ct (refracted): 1 - |r|^2 of Fresnel's amplitudes.
std::pair<double, double> transmittances(double ni, double nt, double ci, double ct) {
    const double rs = (ni * ci - nt * ct) / (ni * ci + nt * ct), rp = (nt * ci - ni * ct) / (nt * ci + ni * ct);
    return {1 - rs * rs, 1 - rp * rp};
}

// A camera whose ray meets the left face of a 60-degree prism of index 1.5 at its middle, `deg`
// from the face's normal (the view 1e-6 degrees wide: the pixels' rays part by less than float
// rounding), and an emitter of radiance 1 across the ray that leaves by the right face, 5 away
// and 0.4 wide: whitted sees through both faces, and no deeper (max_depth 2: light reflected
// inside can leave towards the emitter too). Returns the scene and the two-face
// transmittance of the s and p parts, from the same geometry traced here.
std::pair<std::string, std::pair<double, double>> prism_view(double deg) {
    const double a = deg * kDeg, half = 30 * kDeg;
    const Vec3 n1{-std::cos(half), std::sin(half), 0}, n2{std::cos(half), std::sin(half), 0};
    const Vec3 hit{-0.25, 0.5 * std::cos(half), 0};
    const Vec3 d = normalize(-n1 * std::cos(a) + Vec3{n1.y, -n1.x, 0} * std::sin(a));  // tilted towards the apex
    Vec3 inside, out;
    EXPECT_TRUE(support::refract(d, n1, 1 / 1.5, &inside));
    // Where the ray leaves: the right face's plane, n2 . x = n2 . apex.
    const Vec3 apex{0, std::cos(half), 0};
    const Vec3 exit = hit + inside * (dot(apex - hit, n2) / dot(inside, n2));
    EXPECT_TRUE(support::refract(inside, -n2, 1.5, &out));
    const auto [ts1, tp1] = transmittances(1, 1.5, -dot(d, n1), -dot(inside, n1));
    const auto [ts2, tp2] = transmittances(1.5, 1, dot(inside, n2), dot(out, n2));
    const Vec3 eye = hit - d * 3, lamp = exit + out * 5, u = Vec3{0, 0, 0.4}, v = cross(out, u);
    const Vec3 corner = lamp - u * 0.5 - v * 0.5;
    return {fmt::format(R"({{"camera": {{"position": [{}, {}, {}], "look_at": [{}, {}, {}], "up": [0, 0, 1], "fov": 1e-6}},
        "film": {{"width": 4, "height": 4}}, "spectral": {{"range": [380, 780], "bins": 16, "sampling": "centres"}},
        "render": {{"integrator": "whitted", "spp": 1, "max_depth": 2, "min_branch_weight": 1e-9}},
        "materials": {{"glass": {{"type": "dielectric", "ior": 1.5}}, "lamp": {{"type": "emissive", "radiance": 1}}}},
        "shapes": [{{"type": "prism", "apex": 60, "side": 1, "length": 1, "material": "glass"}},
                   {{"type": "rectangle", "corner": [{}, {}, {}], "edge_u": [{}, {}, {}], "edge_v": [{}, {}, {}], "material": "lamp"}}]}})",
                        eye.x, eye.y, eye.z, hit.x, hit.y, hit.z, corner.x, corner.y, corner.z, u.x, u.y, u.z, v.x, v.y, v.z),
            {ts1 * ts2, tp1 * tp2}};
}

double mean_luminance(const std::string& json) {
    return support::image_mean_luminance(render(support::device(), support::scene_from_json(json)).xyz);
}

}  // namespace

TEST(Polarisation, MalusLawThroughARotatedPolariser) {
    // I(theta) = I0 (k1 cos^2 theta + k2 sin^2 theta) for light polarised at 0 degrees and the axis
    // at theta, at 8 angles, for an ideal sheet and a leaky one, with the beam itself rotated too.
    for (double blocked : {0.0, 0.1})
        for (double beam : {0.0, 30.0}) {
            const double open = mean_luminance(malus_scene(beam, beam, blocked));
            ASSERT_GT(open, 0);
            for (double theta : {10.0, 22.5, 45.0, 60.0, 80.0, 90.0, 120.0, 160.0}) {
                const double c = std::cos(theta * kDeg), expected = c * c + blocked * (1 - c * c);
                EXPECT_NEAR(mean_luminance(malus_scene(beam, beam + theta, blocked)) / open, expected, 2e-6)
                    << "beam " << beam << " axis +" << theta << " blocked " << blocked;
            }
        }
}

TEST(Polarisation, AtBrewstersAngleTheReflectionIsSPolarised) {
    // Glass of index 1.5 under a uniform sky, seen at Brewster's angle atan 1.5: r_p = 0, so the
    // reflection is all s, R = R_s / 2 of the unpolarised sky, R_s = ((n^2 - 1) / (n^2 + 1))^2. A
    // polariser along s passes it all (R_s / 2 of the sky; the refracted rays end on a black floor),
    // one across s nothing, one at 45 degrees half. Whitted splits at the glass: exact to rounding.
    const double brewster = std::atan(1.5) / kDeg, rs = std::pow((1.5 * 1.5 - 1) / (1.5 * 1.5 + 1), 2);
    for (auto [axis, expected] : {std::pair{0.0, rs / 2}, {90.0, 0.0}, {45.0, rs / 4}, {135.0, rs / 4}}) {
        const RenderResult r = render(support::device(), support::scene_from_json(glass_through_polariser(brewster, axis, "whitted", 4)));
        for (std::size_t i = 0; i < r.spectral.size(); ++i)
            ASSERT_NEAR(r.spectral[i], expected, 2e-6) << "polariser at " << axis << " degrees from s, value " << i;
    }
    // Off Brewster's angle the p part comes back: across s the polariser passes R_p / 2.
    const double a = 70 * kDeg, ct = std::sqrt(1 - std::pow(std::sin(a) / 1.5, 2));
    const double rp = std::pow((1.5 * std::cos(a) - ct) / (1.5 * std::cos(a) + ct), 2);
    const RenderResult r = render(support::device(), support::scene_from_json(glass_through_polariser(70, 90, "whitted", 4)));
    for (std::size_t i = 0; i < r.spectral.size(); ++i) ASSERT_NEAR(r.spectral[i], rp / 2, 2e-6) << i;
}

TEST(Polarisation, PileOfPlatesAgainstTheClosedForm) {
    // Unpolarised light through m plates (2m faces of reflectance R_s or R_p each, every order of
    // reflection between them summed incoherently) leaves with T = (1 - R) / (1 + (2m - 1) R) of
    // each part (Stokes 1862), so a polariser along s passes T_s / 2, across s T_p / 2, and the
    // degree of polarisation is (T_p - T_s) / (T_p + T_s). Whitted sums the orders to depth 60,
    // pruning branches under 1e-9 (which leaves out under 1e-6 of T here; at 70 degrees, R_s = 0.3,
    // two plates need 1e-12, and three overflow the branch stack, so those are left out).
    for (auto [deg, plates] : {std::pair{45.0, 2}, {std::atan(1.5) / kDeg, 2}, {70.0, 1}})
        for (int m = 1; m <= plates; ++m) {
            const double a = deg * kDeg, ct = std::sqrt(1 - std::pow(std::sin(a) / 1.5, 2));
            const double rs = std::pow((std::cos(a) - 1.5 * ct) / (std::cos(a) + 1.5 * ct), 2);
            const double rp = std::pow((1.5 * std::cos(a) - ct) / (1.5 * std::cos(a) + ct), 2);
            const double ts = (1 - rs) / (1 + (2 * m - 1) * rs), tp = (1 - rp) / (1 + (2 * m - 1) * rp);
            const RenderResult s = render(support::device(), support::scene_from_json(pile_of_plates(m, deg, true)));
            const RenderResult p = render(support::device(), support::scene_from_json(pile_of_plates(m, deg, false)));
            EXPECT_EQ(s.stats.dropped_branches, 0u);
            EXPECT_EQ(p.stats.dropped_branches, 0u);
            for (std::size_t i = 0; i < s.spectral.size(); ++i) {
                ASSERT_NEAR(s.spectral[i], ts / 2, 2e-6) << m << " plates at " << deg << " degrees, value " << i;
                ASSERT_NEAR(p.spectral[i], tp / 2, 2e-6) << m << " plates at " << deg << " degrees, value " << i;
            }
            const double dop = (p.spectral[0] - s.spectral[0]) / (p.spectral[0] + s.spectral[0]);
            EXPECT_NEAR(dop, (tp - ts) / (tp + ts), 1e-5) << m << " plates at " << deg << " degrees";
        }
}

TEST(Polarisation, TwoPrismFacesTransmitTheProductOfTheirSAndPParts) {
    // Through both faces of a prism, unpolarised light keeps (T_s1 T_s2 + T_p1 T_p2) / 2: the first
    // face polarises what the second meets. The unpolarised approximation (the per-face mean,
    // (1 - R1)(1 - R2)) is short of it by 0.2 % at minimum deviation (48.6 degrees) and more near
    // grazing exit. Whitted with polarisation against the product, within float rounding; and off.
    // (At 30 degrees the ray leaves at 77 degrees; at 85 it enters near grazing.)
    for (double deg : {30.0, 48.59, 60.0, 75.0, 85.0}) {
        const auto [json, t] = prism_view(deg);
        const double expected = (t.first + t.second) / 2;
        const RenderResult r = render(support::device(), support::scene_from_json(json));
        for (std::size_t i = 0; i < r.spectral.size(); ++i) ASSERT_NEAR(r.spectral[i], expected, 2e-6) << deg << " degrees";
        Scene off = support::scene_from_json(json);
        off.render.polarisation = PolarisationMode::Off;
        const RenderResult u = render(support::device(), off);
        EXPECT_LT(u.spectral[0], expected - 1e-4) << deg << " degrees: the approximation loses light";
    }
}

TEST(Polarisation, TotalReflectionPartsSFromPByItsPhase) {
    // Each total reflection at 45 degrees in glass of 1.5 delays p against s by delta, tan(delta / 2)
    // = cos t sqrt(sin^2 t - 1 / n^2) / sin^2 t (Born and Wolf 1.5.4): 36.87 degrees. Light at +45
    // degrees between s (z) and p (x) leaves the two reflections elliptical: S1 = 0 and, as p = k x s
    // turns from +x to -x with the ray, S2 = -cos 2 delta (S3 = +-sin 2 delta) in the frame (z, x).
    // A polariser at theta from z towards x passes (1 - cos 2 delta sin 2 theta) / 2 of it: half
    // along s or p, 0.36 and 0.64 at +-45 degrees, where without the phase it would pass 0 and 1.
    const double n = 1.5, st2 = 0.5, delta = 2 * std::atan(std::sqrt(0.5) * std::sqrt(st2 - 1 / (n * n)) / st2);
    const double all = mean_luminance(support::rhomb_scene(0, true));
    ASSERT_GT(all, 0);
    for (double theta : {0.0, 22.5, 45.0, 67.5, 90.0, 112.5, 135.0, 157.5})
        EXPECT_NEAR(mean_luminance(support::rhomb_scene(theta, false)) / all, (1 - std::cos(2 * delta) * std::sin(2 * theta * kDeg)) / 2,
                    2e-6)
            << "polariser at " << theta << " degrees; 2 delta = " << 2 * delta / kDeg << " degrees";
}

TEST(Polarisation, ShadowRaysAndViewsThroughAPolariserKeepTheMeanOfItsTwoTransmittances) {
    // A floor under a point light at height 2, with a polariser sheet (k1 = 0.9 along its axis,
    // k2 = 0.1 across) just under the light (the camera below it, at 1.5) or above the light
    // (the camera above it, at 3): unpolarised light keeps (k1 + k2) / 2 = 0.5 either way (shadow
    // rays, camera rays, the light tracer's camera links).
    auto scene = [](const char* integrator, bool sheet, bool light_side) {
        const std::string shape = fmt::format(
            R"({{"type": "rectangle", "corner": [-3, {}, -3], "edge_u": [6, 0, 0], "edge_v": [0, 0, 6], "material": "sheet"}}, )",
            light_side ? 1.9 : 2.5);
        return fmt::format(R"({{
          "camera": {{"position": [0, {}, 0.01], "look_at": [0, 0, 0], "up": [0, 0, -1], "fov": 40}},
          "film": {{"width": 16, "height": 16}}, "spectral": {{"range": [400, 700], "bins": 16}},
          "render": {{"integrator": "{}", "spp": 2, "max_depth": 4, "seed": 3}},
          "materials": {{"sheet": {{"type": "polariser", "axis": [1, 0, 1], "transmittance": 0.9, "blocked": 0.1}},
                        "floor": {{"type": "lambert", "reflectance": 0.7}}}},
          "shapes": [{} {{"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "floor"}}],
          "lights": [{{"type": "point", "position": [0.3, 2, 0.2], "spectrum": {{"illuminant": "D65"}}, "scale": 3}}]}})",
                           light_side ? 1.5 : 3.0, integrator, sheet ? shape : "");
    };
    for (const char* integrator : {"whitted", "path", "light"})
        for (bool light_side : {true, false}) {
            const double open = mean_luminance(scene(integrator, false, light_side));
            ASSERT_GT(open, 0) << integrator;
            EXPECT_NEAR(mean_luminance(scene(integrator, true, light_side)) / open, 0.5, 2e-6)
                << integrator << (light_side ? ", sheet before the light" : ", sheet before the camera");
        }
}

TEST(Polarisation, StiffCasesStayFinite) {
    // A polariser whose axis points along the beam (it has no part across the ray: any axis across
    // stands in), a beam fully blocked (nothing passes: the state goes unpolarised, not 0/0), and a
    // circularly polarised beam through a polariser (half passes at every angle).
    std::string along = malus_scene(0, 0, 0);
    const std::string axis = R"("axis": [0, 0, -1])";
    along.replace(along.find(axis), axis.size(), R"("axis": [1, 0, 0])");
    const RenderResult r = render(support::device(), support::scene_from_json(along));
    EXPECT_EQ(r.stats.nonfinite, 0u);
    const double open = mean_luminance(malus_scene(0, 0, 0)), seen = support::image_mean_luminance(r.xyz);
    EXPECT_GE(seen, 0);
    EXPECT_LE(seen, open * (1 + 1e-6));
    const RenderResult blocked = render(support::device(), support::scene_from_json(malus_scene(0, 90, 0)));
    EXPECT_EQ(blocked.stats.nonfinite, 0u);
    EXPECT_LT(support::image_mean_luminance(blocked.xyz), 1e-6 * open);
    for (double theta : {0.0, 30.0, 75.0}) {
        std::string circular = malus_scene(0, theta, 0);
        const std::string linear = R"("polarisation": {"linear": 0})";
        circular.replace(circular.find(linear), linear.size(), R"("polarisation": {"stokes": [2, 0, 0, 2]})");
        EXPECT_NEAR(mean_luminance(circular) / open, 0.5, 2e-6) << theta;
    }
}

TEST(Polarisation, OnlyScenesThatNeedItCompileItIn) {
    // The rule (render/features.h, polarisation_reason): a polariser, a polarised beam, a dielectric
    // (into it and out: two interfaces) or two mirrors turn it on; "on" and "off" override.
    const std::string lambert = support::plane_under_sky(30, R"({"type": "lambert"})", "path");
    const std::string glass = support::plane_under_sky(30, R"({"type": "dielectric", "ior": 1.5})", "path");
    const std::string mirror = support::plane_under_sky(30, R"({"type": "mirror"})", "path");
    auto with_mode = [](std::string json, const char* mode) {
        const std::string key = R"("max_depth": 3)";
        return json.replace(json.find(key), key.size(), fmt::format(R"("max_depth": 3, "polarisation": "{}")", mode));
    };
    auto on = [](const std::string& json) {
        const Features f = analyse_features(support::scene_from_json(json));
        EXPECT_EQ(f.polarisation, f.build_options().find("-DST_HAS_POLARISATION") != std::string::npos);
        return f.polarisation;
    };
    EXPECT_FALSE(on(lambert));
    EXPECT_FALSE(on(mirror));  // one mirror: a single interface, nothing for a second to see
    EXPECT_TRUE(on(glass));
    EXPECT_TRUE(on(with_mode(lambert, "on")));
    EXPECT_FALSE(on(with_mode(glass, "off")));
    EXPECT_TRUE(on(malus_scene(0, 0, 0)));  // a polariser and a polarised beam
    EXPECT_TRUE(analyse_features(support::scene_from_json(malus_scene(0, 0, 0))).polariser);
    EXPECT_EQ(polarisation_reason(support::scene_from_json(glass)),
              "light crosses two or more interfaces (dielectric \"m\": into it and out)");
    // Two mirrors: light can meet one after the other.
    std::string two = mirror;
    const std::string floor = R"({"type": "plane", "point": [0, -1, 0], "normal": [0, 1, 0], "material": "black"})";
    two.replace(two.find(floor), floor.size(), R"({"type": "plane", "point": [0, -1, 0], "normal": [0, 1, 0], "material": "m"})");
    EXPECT_TRUE(on(two));
    // check says so.
    const std::string dir = support::temp_folder("polarisation_check");
    std::ofstream(dir + "/glass.json") << glass;
    const support::CommandResult c = support::run_spectrace("check '" + dir + "/glass.json'");
    EXPECT_EQ(c.exit_code, 0);
    EXPECT_NE(c.output.find("polarisation  on: light crosses two or more interfaces"), std::string::npos) << c.output;
}

TEST(Polarisation, TrackedWhereNothingPolarisesTheImageIsBitIdentical) {
    // Compiled in ("on") where no interface polarises anything (a Lambert plane; Phong spheres and
    // one mirror, whose matrix passes unpolarised light by exactly 1), the image is the one without.
    for (const char* name : {"lambert-d65", "phong-spheres"}) {
        Scene off = support::shipped_scene(name, 48, 27, 2), on = off;
        off.render.polarisation = PolarisationMode::Off;
        on.render.polarisation = PolarisationMode::On;
        ASSERT_TRUE(analyse_features(on).polarisation);
        const RenderResult a = render(support::device(), off), b = render(support::device(), on);
        ASSERT_EQ(a.spectral.size(), b.spectral.size());
        for (std::size_t i = 0; i < a.spectral.size(); ++i) ASSERT_EQ(a.spectral[i], b.spectral[i]) << name << " value " << i;
    }
}
