// Polarised output (--spectral --polarised): the camera measures the Stokes vector S0..S3 per bin
// in its own frame (S1 > 0 along the image's right, S2 > 0 at +45 degrees towards its up, S3 > 0
// turning counter-clockwise as the camera sees the light come). Checked against Fresnel's s and p
// parts of a reflection seen with the camera rolled, against an ideal polariser in front of the
// camera, against a Jones-vector oracle of two total reflections (the circular part and its
// handedness), and through polarisers on the light tracer's camera links.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <fstream>

#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include "polarisation_scenes.h"
#include "render/renderer.h"
#include "test_support.h"
#include "util/vec3.h"

using namespace spectrace;

namespace {

constexpr double kDeg = M_PI / 180.0;

RenderResult render_polarised(Scene scene) {
    scene.render.polarised_output = true;
    return render(support::device(), scene);
}

// Component k (0..3) of the Stokes vector of bin b at pixel p.
double stokes(const RenderResult& r, int k, std::size_t p, std::size_t b) {
    const std::size_t nb = static_cast<std::size_t>(r.bins.count());
    return k == 0 ? r.spectral[p * nb + b] : r.stokes[static_cast<std::size_t>(k - 1)].spectral[p * nb + b];
}

// Glass of index 1.5 under a uniform sky of radiance 1, seen at `deg` from its normal (y) by a
// camera rolled so that the plane of incidence's s axis (world x) lies `psi_deg` from the image's
// right towards its up; whitted, so that the reflection is exact: S0 = (R_s + R_p) / 2 and the
// polarised part (R_s - R_p) / 2 along s. With `sheet_deg` >= 0, an ideal polariser just in front
// of the camera, its axis that far from the right towards up.
std::string glass_seen_rolled(double deg, double psi_deg, double sheet_deg = -1, const char* integrator = "whitted") {
    const double a = deg * kDeg, b = (psi_deg - 90) * kDeg;  // the up vector's angle from x towards p
    const Vec3 eye{0, std::cos(a), -std::sin(a)}, x{1, 0, 0}, p{0, std::sin(a), std::cos(a)};
    const Vec3 up = x * std::cos(b) + p * std::sin(b), forward = -eye, right = normalize(cross(forward, up));
    const Vec3 true_up = cross(right, forward);
    std::string sheet, material;
    if (sheet_deg >= 0) {
        const double t = sheet_deg * kDeg;
        const Vec3 axis = right * std::cos(t) + true_up * std::sin(t), c = eye * 0.5 - right * 0.1 - true_up * 0.1;
        const Vec3 u = right * 0.2, v = true_up * 0.2;
        sheet = fmt::format(R"({{"type": "rectangle", "corner": [{}, {}, {}], "edge_u": [{}, {}, {}], "edge_v": [{}, {}, {}],
                               "material": "sheet"}}, )",
                            c.x, c.y, c.z, u.x, u.y, u.z, v.x, v.y, v.z);
        material = fmt::format(R"("sheet": {{"type": "polariser", "axis": [{}, {}, {}]}}, )", axis.x, axis.y, axis.z);
    }
    return fmt::format(R"({{"camera": {{"position": [{}, {}, {}], "look_at": [0, 0, 0], "up": [{}, {}, {}], "fov": 0.0002}},
        "film": {{"width": 4, "height": 4}}, "spectral": {{"range": [380, 780], "bins": 16, "sampling": "centres"}},
        "render": {{"integrator": "{}", "spp": 2, "max_depth": 3}}, "background": 1,
        "materials": {{{} "glass": {{"type": "dielectric", "ior": 1.5}}, "black": {{"type": "lambert", "reflectance": 0}}}},
        "shapes": [{} {{"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "glass"}},
                   {{"type": "plane", "point": [0, -1, 0], "normal": [0, 1, 0], "material": "black"}}]}})",
                       eye.x, eye.y, eye.z, up.x, up.y, up.z, integrator, material, sheet);
}

// Fresnel's s and p reflectances of glass of index n at incidence angle a (radians).
std::pair<double, double> reflectances(double n, double a) {
    const double ci = std::cos(a), ct = std::sqrt(1 - std::sin(a) * std::sin(a) / (n * n));
    const double rs = (ci - n * ct) / (ci + n * ct), rp = (n * ci - ct) / (n * ci + ct);
    return {rs * rs, rp * rp};
}

// A floor under a point light seen from 30 above through an ideal polariser whose axis lies
// `axis_deg` from the image's right (world x) towards its up (world -z); a 2-degree view, so that
// every ray sees the axis at that angle to within 1e-4.
std::string floor_through_polariser(const char* integrator, double axis_deg, int spp) {
    const double t = axis_deg * kDeg;
    return fmt::format(R"({{
      "camera": {{"position": [0, 30, 0.01], "look_at": [0, 0, 0], "up": [0, 0, -1], "fov": 2}},
      "film": {{"width": 8, "height": 8}}, "spectral": {{"range": [400, 700], "bins": 16}},
      "render": {{"integrator": "{}", "spp": {}, "max_depth": 4, "seed": 5}},
      "materials": {{"sheet": {{"type": "polariser", "axis": [{}, 0, {}]}}, "floor": {{"type": "lambert", "reflectance": 0.7}}}},
      "shapes": [{{"type": "rectangle", "corner": [-3, 29, -3], "edge_u": [6, 0, 0], "edge_v": [0, 0, 6], "material": "sheet"}},
                 {{"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "floor"}}],
      "lights": [{{"type": "point", "position": [0.1, 2, 0.2], "spectrum": {{"illuminant": "D65"}}, "scale": 300}}]}})",
                       integrator, spp, std::cos(t), -std::sin(t));
}

// The Stokes vector of the light the camera sees in support::rhomb_scene (clear sheet), by Jones
// vectors: linear at 45 degrees between s (z) and p = k x s (x) after the lamp's sheet, each total
// reflection multiplying the s and p amplitudes by r_s and r_p (the kernel's forms, with
// cos_t = +i sqrt(n^2 sin^2 - 1): under the time factor e^(-i omega t) of a complex index
// n + ik, the wave beyond the face decays), leaving along -y with p = -x. In the camera's frame
// (right x, up z). *turns_left: whether the field turns counter-clockwise as the camera sees it,
// from its time evolution.
std::array<double, 4> rhomb_stokes(bool* turns_left) {
    using C = std::complex<double>;
    const double n = 1.5, ci = std::sqrt(0.5);
    const C cos_t(0, std::sqrt(n * n * 0.5 - 1));
    const C rs = (n * ci - cos_t) / (n * ci + cos_t), rp = (ci - n * cos_t) / (ci + n * cos_t);
    const C es = rs * rs / std::sqrt(2.0), ep = rp * rp / std::sqrt(2.0);
    const C ex = -ep, ey = es;  // right x = -p, up z = s
    const double s0 = std::norm(ex) + std::norm(ey);
    const C cross_term = std::conj(ex) * ey;
    auto field = [&](double wt) {  // Re(E e^(-i wt)) in (right, up)
        const C phase = std::exp(C(0, -wt));
        return std::array<double, 2>{(ex * phase).real(), (ey * phase).real()};
    };
    const auto e0 = field(0), e1 = field(0.01);
    *turns_left = e0[0] * e1[1] - e0[1] * e1[0] > 0;  // (E(0) x E(dt)) . k, k towards the camera
    return {s0, std::norm(ex) - std::norm(ey), 2 * cross_term.real(), 2 * cross_term.imag()};
}

}  // namespace

TEST(PolarisedOutput, AReflectionSeenRolledIsLinearAlongItsSAxis) {
    // Glass at 70 degrees and at Brewster's angle: S0 = (R_s + R_p) / 2, and the s-polarised part
    // (R_s - R_p) / 2 at psi from the image's right: S1 = that cos 2 psi, S2 = that sin 2 psi, S3 = 0.
    for (double deg : {70.0, std::atan(1.5) / kDeg})
        for (double psi : {0.0, 30.0, 90.0, 125.0}) {
            const RenderResult r = render_polarised(support::scene_from_json(glass_seen_rolled(deg, psi)));
            ASSERT_EQ(r.stokes.size(), 3u);
            const auto [rs, rp] = reflectances(1.5, deg * kDeg);
            const double mean = (rs + rp) / 2, polarised = (rs - rp) / 2;
            for (std::size_t p = 0; p < 16; ++p)
                for (std::size_t b = 0; b < 16; b += 5) {
                    // 2e-6: the pixels' rays part by 2e-6 radians, and dR/dtheta is about 1
                    EXPECT_NEAR(stokes(r, 0, p, b), mean, 2e-6) << deg << " degrees, psi " << psi;
                    EXPECT_NEAR(stokes(r, 1, p, b), polarised * std::cos(2 * psi * kDeg), 2e-6) << deg << " degrees, psi " << psi;
                    EXPECT_NEAR(stokes(r, 2, p, b), polarised * std::sin(2 * psi * kDeg), 2e-6) << deg << " degrees, psi " << psi;
                    EXPECT_NEAR(stokes(r, 3, p, b), 0, 2e-6) << deg << " degrees, psi " << psi;
                }
        }
}

TEST(PolarisedOutput, PathTracingChoosesTheReflectionWithTheSameStokesRatios) {
    // The path tracer takes the reflection with probability F = (R_s + R_p) / 2 at weight 1, so a
    // pixel's S0 is noisy, but every reflected sample carries S1 / S0 = (R_s - R_p) / (R_s + R_p)
    // cos 2 psi exactly: the ratio of the sums is exact for any number of samples.
    const double deg = 70, psi = 30;
    Scene scene = support::scene_from_json(glass_seen_rolled(deg, psi, -1, "path"));
    scene.render.spp = 64;
    const RenderResult r = render_polarised(scene);
    const auto [rs, rp] = reflectances(1.5, deg * kDeg);
    const double degree = (rs - rp) / (rs + rp);
    int reflected = 0;
    for (std::size_t p = 0; p < 16; ++p)
        for (std::size_t b = 0; b < 16; ++b) {
            const double s0 = stokes(r, 0, p, b);
            if (s0 == 0) continue;
            ++reflected;
            // 1e-5: float32 rounding (6e-8) over the few dozen operations of a path and a pixel's
            // float sums, about 3e-6 here, where a wrong frame or row would be off by 0.1 or more
            EXPECT_NEAR(stokes(r, 1, p, b) / s0, degree * std::cos(2 * psi * kDeg), 1e-5) << "pixel " << p << ", bin " << b;
            EXPECT_NEAR(stokes(r, 2, p, b) / s0, degree * std::sin(2 * psi * kDeg), 1e-5) << "pixel " << p << ", bin " << b;
        }
    EXPECT_GT(reflected, 100);  // F = 0.17 of 64 samples: every pixel's bins took some
}

TEST(PolarisedOutput, AgreesWithAnIdealPolariserInFrontOfTheCamera) {
    // What a sheet at theta passes is (S0 + S1 cos 2 theta + S2 sin 2 theta) / 2 of the light the
    // camera measures without it (whitted: the same rays either way), lane for lane.
    const double deg = 65, psi = 20;
    const RenderResult r = render_polarised(support::scene_from_json(glass_seen_rolled(deg, psi)));
    for (double theta : {0.0, 45.0, 60.0, 135.0}) {
        const RenderResult seen = render(support::device(), support::scene_from_json(glass_seen_rolled(deg, psi, theta)));
        const double c = std::cos(2 * theta * kDeg), s = std::sin(2 * theta * kDeg);
        for (std::size_t i = 0; i < seen.spectral.size(); ++i) {
            const double expected = (r.spectral[i] + r.stokes[0].spectral[i] * c + r.stokes[1].spectral[i] * s) / 2;
            EXPECT_NEAR(seen.spectral[i], expected, 2e-6 * r.spectral[i]) << "sheet at " << theta << ", value " << i;
        }
    }
}

TEST(PolarisedOutput, TwoTotalReflectionsMakeItEllipticalWithTheOraclesHandedness) {
    // The Fresnel rhomb of test_polarisation.cpp, clear sheet: S2 and S3 from the Jones oracle
    // (S3 / S0 = -0.96), and S3 > 0 exactly when the field turns counter-clockwise as the camera
    // sees it (the EXR's polarisationHandedness "right").
    bool turns_left = false;
    const std::array<double, 4> o = rhomb_stokes(&turns_left);
    ASSERT_EQ(o[3] > 0, turns_left);
    ASSERT_GT(std::abs(o[3] / o[0]), 0.9);
    const RenderResult r = render_polarised(support::scene_from_json(support::rhomb_scene(0, true)));
    for (std::size_t p = 0; p < 16; ++p)
        for (std::size_t b = 0; b < 16; b += 3) {
            const double s0 = stokes(r, 0, p, b);
            ASSERT_GT(s0, 0.1);
            for (int k = 1; k < 4; ++k)
                EXPECT_NEAR(stokes(r, k, p, b) / s0, o[static_cast<std::size_t>(k)] / o[0], 2e-5) << "S" << k << ", bin " << b;
        }
}

TEST(PolarisedOutput, LightThroughAPolariserIsLinearAlongItsAxisInEveryIntegrator) {
    // An ideal sheet in front of the camera: S1 / S0 = cos 2 theta, S2 / S0 = sin 2 theta, S3 = 0,
    // whether camera paths carry the measurement (whitted, path) or the light tracer's camera
    // links carry the particles' state through the sheet (light).
    for (const char* integrator : {"whitted", "path", "light"})
        for (double theta : {0.0, 30.0, 45.0, 100.0}) {
            const RenderResult r =
                render_polarised(support::scene_from_json(floor_through_polariser(integrator, theta, std::string(integrator) == "light" ? 8 : 2)));
            double sum[4] = {0, 0, 0, 0};
            for (std::size_t p = 0; p < 64; ++p)
                for (std::size_t b = 0; b < 16; ++b)
                    for (int k = 0; k < 4; ++k) sum[k] += stokes(r, k, p, b);
            ASSERT_GT(sum[0], 0) << integrator;
            EXPECT_NEAR(sum[1] / sum[0], std::cos(2 * theta * kDeg), 1e-3) << integrator << ", axis at " << theta;
            EXPECT_NEAR(sum[2] / sum[0], std::sin(2 * theta * kDeg), 1e-3) << integrator << ", axis at " << theta;
            EXPECT_NEAR(sum[3] / sum[0], 0, 1e-6) << integrator << ", axis at " << theta;
            EXPECT_EQ(r.stats.nonfinite, 0u);
        }
}

TEST(PolarisedOutput, MeasuringS1ToS3LeavesS0BitIdentical) {
    // The rows that measure S1..S3 never feed back into a path's weight or its choices: S0 is the
    // image rendered with polarisation on, bit for bit (rainbow-polariser: packets, polarisers,
    // dielectrics). Where nothing polarises (lambert-d65), S1..S3 are exactly 0.
    Scene on = support::shipped_scene("rainbow-polariser", 48, 27, 2);
    on.render.polarisation = PolarisationMode::On;
    const RenderResult a = render(support::device(), on), b = render_polarised(on);
    ASSERT_EQ(a.spectral.size(), b.spectral.size());
    for (std::size_t i = 0; i < a.spectral.size(); ++i) ASSERT_EQ(a.spectral[i], b.spectral[i]) << "value " << i;
    double polarised = 0;
    for (const StokesImage& s : b.stokes)
        for (float v : s.spectral) polarised += std::abs(v);
    EXPECT_GT(polarised, 0);
    const RenderResult plain = render_polarised(support::shipped_scene("lambert-d65", 32, 18, 2));
    for (const StokesImage& s : plain.stokes)
        for (float v : s.spectral) ASSERT_EQ(v, 0.f);
}

TEST(PolarisedOutput, TheCommandLineWritesTheStokesChannelsAndRefusesWhatCannotCarryThem) {
    const std::string dir = support::temp_folder("polarised_output");
    std::ofstream(dir + "/glass.json") << glass_seen_rolled(70, 30);
    const support::CommandResult ok = support::run_spectrace("render '" + dir + "/glass.json' --spectral --polarised -o '" + dir + "/s.exr'");
    ASSERT_EQ(ok.exit_code, 0) << ok.output;
    auto in = OIIO::ImageInput::open(dir + "/s.exr");
    ASSERT_TRUE(in);
    const OIIO::ImageSpec& spec = in->spec();
    ASSERT_EQ(spec.nchannels, 3 + 4 * 16);
    EXPECT_EQ(spec.channelnames[3], "S0.392,500000nm");
    EXPECT_EQ(spec.channelnames[3 + 16], "S1.392,500000nm");
    EXPECT_EQ(spec.channelnames[3 + 48 + 15], "S3.767,500000nm");
    EXPECT_EQ(spec.get_string_attribute("polarisationHandedness"), "right");
    EXPECT_EQ(spec.get_string_attribute("S2.392,500000nm"), "380.000000nm:1;405.000000nm:1;");
    std::vector<float> px(static_cast<std::size_t>(spec.nchannels) * 16);
    ASSERT_TRUE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, px.data()));
    const auto [rs, rp] = reflectances(1.5, 70 * kDeg);
    EXPECT_NEAR(px[3 + 16], (rs - rp) / 2 * std::cos(60 * kDeg), 1e-5);  // S1 of the first bin
    // A split render keeps S1..S3 in its films, and the merge writes them.
    const std::string scene = "'" + dir + "/glass.json'";
    for (int k = 0; k < 2; ++k)
        ASSERT_EQ(support::run_spectrace(fmt::format("render {} --polarised --shard {}/2 -o '{}/part{}.film'", scene, k, dir, k)).exit_code, 0);
    const support::CommandResult merged =
        support::run_spectrace("merge '" + dir + "/part0.film' '" + dir + "/part1.film' --spectral -o '" + dir + "/m.exr'");
    ASSERT_EQ(merged.exit_code, 0) << merged.output;
    auto m = OIIO::ImageInput::open(dir + "/m.exr");
    ASSERT_TRUE(m);
    ASSERT_EQ(m->spec().nchannels, spec.nchannels);
    EXPECT_EQ(m->spec().get_string_attribute("polarisationHandedness"), "right");
    std::vector<float> mp(px.size());
    ASSERT_TRUE(m->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, mp.data()));
    for (std::size_t i = 0; i < px.size(); ++i) EXPECT_NEAR(mp[i], px[i], 1e-6 + 1e-6 * std::abs(px[i])) << "value " << i;
    // Polarised output needs the spectral channels (or a film) and polarisation; a polarised
    // film does not merge with a plain one.
    const support::CommandResult bare = support::run_spectrace("render " + scene + " --polarised -o '" + dir + "/a.exr'");
    EXPECT_EQ(bare.exit_code, 2);
    EXPECT_NE(bare.output.find("give --spectral too"), std::string::npos) << bare.output;
    const support::CommandResult off =
        support::run_spectrace("render " + scene + " --spectral --polarised --polarisation off -o '" + dir + "/b.exr'");
    EXPECT_EQ(off.exit_code, 2);
    EXPECT_NE(off.output.find("--polarisation off: the output is polarised (--polarised)"), std::string::npos) << off.output;
    ASSERT_EQ(support::run_spectrace("render " + scene + " --polarisation on --shard 1/2 -o '" + dir + "/plain1.film'").exit_code, 0);
    EXPECT_EQ(support::run_spectrace("merge '" + dir + "/part0.film' '" + dir + "/plain1.film' -o '" + dir + "/x.exr'").exit_code, 2);
}
