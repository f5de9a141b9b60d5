// The light integrator (particle tracing with splats to the camera).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "geometry/mesh.h"
#include "render/kernel_plan.h"
#include "render/packed_scene.h"
#include "render/renderer.h"
#include "scene/shape_bounds.h"
#include "scene/scene_loader.h"
#include "spectral/ior.h"
#include "util/errors.h"
#include "test_support.h"

using namespace spectrace;

namespace {

double image_mean(const RenderResult& r) { return support::image_mean_luminance(r.xyz); }

}  // namespace

TEST(Light, AgreesWithWhittedOnDirectLight) {
    // A Lambert plane under a point light: whitted's shadow rays are exact; the light tracer
    // estimates the same image from particles. The image mean must agree within four standard
    // errors, taken from the light render's own two-halves error estimate over its pixels.
    Scene s = load_scene(SPECTRACE_SOURCE_DIR "/scenes/lambert-d65.json");
    s.film.width = 48;
    s.film.height = 32;
    s.render.spp = 64;
    const RenderResult w = render(support::device(), s);
    s.render.integrator = Integrator::Light;
    const RenderResult l = render(support::device(), s);
    const double pixels = 48.0 * 32.0;
    const double se = l.stats.relative_error / std::sqrt(pixels);  // of the image mean, relative
    EXPECT_LT(std::abs(image_mean(l) / image_mean(w) - 1), 4 * se + 2e-3) << "se " << se;
    EXPECT_EQ(l.stats.nonfinite, 0u);
}

namespace {

// newton-prism with the beam as its only light: its window panes and the spot on the screen left
// out.
Scene newton_prism_beam_only() {
    Scene s = load_scene(SPECTRACE_SOURCE_DIR "/scenes/newton-prism.json");
    const auto emits = [&](const Shape& shape) { return s.materials[static_cast<std::size_t>(shape.material)].emission(); };
    EXPECT_TRUE(std::any_of(s.shapes.begin(), s.shapes.end(), emits));
    EXPECT_FALSE(emits(s.shapes[0]) || emits(s.shapes[1]));  // the prism and the screen stay first
    s.shapes.erase(std::remove_if(s.shapes.begin(), s.shapes.end(), emits), s.shapes.end());
    s.point_lights.clear();
    s.render.light_paths_per_pixel = 1;
    s.render.time_budget_s = 0;
    s.render.target_error = 0;
    return s;
}

// The same, small, under the given integrator.
Scene newton_prism_beam_only(int width, int height, int spp, Integrator integrator) {
    Scene s = newton_prism_beam_only();
    s.film.width = width;
    s.film.height = height;
    s.render.spp = spp;
    s.render.integrator = integrator;
    return s;
}

}  // namespace

TEST(Light, IsDeterministicForItsSeed) {
    // Splats add in 64-bit fixed point, so the order of the atomic additions does not matter.
    Scene s = load_scene(SPECTRACE_SOURCE_DIR "/scenes/newton-prism.json");
    s.film.width = 64;
    s.film.height = 36;
    s.render.spp = 2;
    const RenderResult a = render(support::device(), s);
    const RenderResult b = render(support::device(), s);
    EXPECT_EQ(a.spectral, b.spectral);
    EXPECT_GT(a.stats.lane_splits, 0u);
}

TEST(Light, NewtonPrismPutsEveryBinOnTheScreenVioletHighest) {
    // The rainbow: every traced bin reaches the screen, and the centroid of each bin's light
    // moves monotonically down the image from violet to red (the prism bends the beam upwards;
    // red is deviated least).
    Scene s = newton_prism_beam_only(120, 68, 4, Integrator::Hybrid);
    s.spectral.bins = 8;
    s.spectral.jitter = false;
    const RenderResult r = render(support::device(), s);
    const std::size_t bins = 8;
    std::vector<double> row(bins, 0.0), weight(bins, 0.0);
    for (int y = 0; y < r.height; ++y)
        for (int x = 0; x < r.width; ++x)
            for (std::size_t b = 0; b < bins; ++b) {
                const double v = r.spectral[(static_cast<std::size_t>(y) * r.width + x) * bins + b];
                row[b] += v * y;
                weight[b] += v;
            }
    for (std::size_t b = 0; b < bins; ++b) ASSERT_GT(weight[b], 0.0) << "bin " << b;
    for (std::size_t b = 1; b < bins; ++b) EXPECT_GT(row[b] / weight[b], row[b - 1] / weight[b - 1]) << "bin " << b;
}

namespace {

// A glass sphere just above a Lambert floor under a point light, seen from a camera that looks
// under the sphere at the floor (the sphere itself is out of the frame): direct light (the path
// tracer's share in hybrid) and the caustic the sphere focuses there (the light tracer's share).
Scene caustic_scene(Integrator integrator) {
    Scene s = support::scene_from_json(R"({
      "camera": {"position": [0, 0.04, 2.5], "look_at": [0, 0, 0], "fov": 3},
      "film": {"width": 48, "height": 32},
      "render": {"spp": 32, "max_depth": 16, "seed": 4},
      "materials": {"glass": {"type": "dielectric", "ior": 1.5}, "floor": {"type": "lambert", "reflectance": 0.8}},
      "shapes": [{"type": "sphere", "center": [0, 0.6, 0], "radius": 0.5, "material": "glass"},
                 {"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "floor"}],
      "lights": [{"type": "point", "position": [0.3, 3, 0.2], "spectrum": {"illuminant": "D65"}, "scale": 10}]})");
    s.render.integrator = integrator;
    return s;
}

}  // namespace

TEST(Hybrid, EqualsTheLightTracerWhereOnlyABeamShines) {
    // In newton-prism without its window and spot every path starts at the beam. The path tracer finds
    // none of it (it renders black), so hybrid leaves its path part out; its light part owns all
    // of a beam's light, so hybrid gives the light tracer's image bit for bit. (Without merging:
    // with it, camera paths through the prism also gather the beam's photons, the light that
    // neither the light tracer nor the path tracer finds: tests/kernel/test_photon_merging.cpp.)
    Scene s = newton_prism_beam_only(48, 27, 2, Integrator::Path);
    s.render.photon_merging = false;
    const RenderResult path = render(support::device(), s);
    EXPECT_TRUE(std::all_of(path.spectral.begin(), path.spectral.end(), [](float v) { return v == 0; }));
    s.render.integrator = Integrator::Light;
    const RenderResult light = render(support::device(), s);
    EXPECT_GT(support::image_mean_luminance(light.xyz), 0.0);
    s.render.integrator = Integrator::Hybrid;
    const KernelPlan plan = plan_kernels(s);
    ASSERT_EQ(plan.parts.size(), 1u);
    EXPECT_EQ(plan.parts[0].kernel_name(), "render_light");
    EXPECT_NE(plan.parts[0].options.find("-DST_HYBRID"), std::string::npos);
    const RenderResult hybrid = render(support::device(), s);
    EXPECT_EQ(light.spectral, hybrid.spectral);
}

TEST(Hybrid, CountsEveryPathOnceAndFindsTheCaustic) {
    // The camera sees only the floor, so light tracing alone finds every path here (direct light
    // and caustic); hybrid splits the same paths between its two parts, so the two agree in the
    // mean; the path tracer alone misses the caustic (a point light through glass): darker.
    // A caustic's estimate is heavy-tailed, so the standard error comes from independent renders
    // (8 seeds each), not from the per-pixel estimate.
    auto over_seeds = [](Integrator integrator) {
        const auto s = support::over_seeds(caustic_scene(integrator));
        return std::pair{s.mean, s.standard_error};
    };
    const auto [light, se_light] = over_seeds(Integrator::Light);
    const auto [hybrid, se_hybrid] = over_seeds(Integrator::Hybrid);
    const auto [path, se_path] = over_seeds(Integrator::Path);
    const double se = std::hypot(se_light, se_hybrid);
    EXPECT_LT(std::abs(hybrid - light), 4 * se + 1e-3 * light) << hybrid << " vs " << light << " se " << se;
    EXPECT_LT(path + 8 * std::hypot(se_path, se_hybrid), hybrid) << path << " vs " << hybrid;
}

TEST(LightOwnership, ASpotReachesOnlyWhatSomeRayInItsConeCanMeet) {
    // A spot at the origin looking along +x with a 20 degree cone, against spheres at distance 5
    // of radius 0.5 (5.74 degrees wide): in the cone while the sphere's edge is inside it.
    PointLight spot;
    spot.position = {0, 0, 0};
    spot.direction = {1, 0, 0};
    spot.cos_outer = std::cos(20 * M_PI / 180);
    auto sphere_at = [](double degrees) {
        Shape s;
        s.kind = ShapeKind::Sphere;
        s.centre = Vec3{std::cos(degrees * M_PI / 180), std::sin(degrees * M_PI / 180), 0} * 5.0;
        s.radius = 0.5;
        return s;
    };
    const double edge = 20 + std::asin(0.1) * 180 / M_PI;
    EXPECT_TRUE(light_can_reach(spot, sphere_at(0)));
    EXPECT_TRUE(light_can_reach(spot, sphere_at(edge - 0.01)));
    EXPECT_FALSE(light_can_reach(spot, sphere_at(edge + 0.01)));
    EXPECT_FALSE(light_can_reach(spot, sphere_at(90)));
    EXPECT_FALSE(light_can_reach(spot, sphere_at(180)));
    PointLight omni = spot;
    omni.cos_outer = -2;
    EXPECT_TRUE(light_can_reach(omni, sphere_at(180)));
    Shape around = sphere_at(180);  // the light inside the shape's bound
    around.radius = 6;
    EXPECT_TRUE(light_can_reach(spot, around));
    // A plane below the light (y = -1): a cone looking sideways reaches it (rays tilted down
    // do), one looking straight up does not, one looking 100 degrees from down does (its edge
    // dips below the horizon).
    Shape floor;
    floor.kind = ShapeKind::Plane;
    floor.point = {0, -1, 0};
    floor.normal = {0, 1, 0};
    EXPECT_TRUE(light_can_reach(spot, floor));
    PointLight up = spot;
    up.direction = {0, 1, 0};
    EXPECT_FALSE(light_can_reach(up, floor));
    up.direction = normalize(Vec3{std::sin(100 * M_PI / 180), -std::cos(100 * M_PI / 180), 0});
    EXPECT_TRUE(light_can_reach(up, floor));
    floor.normal = {0, -1, 0};  // the plane's orientation does not matter
    EXPECT_TRUE(light_can_reach(up, floor));
    // A box (its mesh's vertices bound it): reached when in the cone.
    Shape box;
    box.kind = ShapeKind::Convex;
    box.convex = transform_polyhedron(make_box({1, 1, 1}), Transform::translate({5, 0, 0}));
    EXPECT_TRUE(light_can_reach(spot, box));
    box.convex = transform_polyhedron(make_box({1, 1, 1}), Transform::translate({-5, 0, 0}));
    EXPECT_FALSE(light_can_reach(spot, box));
}

namespace {

// caustic_scene lit by a spot on the glass instead of the point light, plus a second spot that
// lights the floor in view at a grazing angle and whose cone misses the sphere.
Scene spot_caustic_scene(Integrator integrator) {
    Scene s = caustic_scene(integrator);
    PointLight& on_glass = s.point_lights[0];
    on_glass.direction = normalize(Vec3{0, 0.6, 0} - on_glass.position);
    on_glass.cos_outer = std::cos(15 * M_PI / 180);
    on_glass.cos_inner = std::cos(10 * M_PI / 180);
    PointLight grazing = on_glass;
    grazing.position = {0, 0.05, 2};
    grazing.direction = normalize(Vec3{0, 0, 0} - grazing.position);
    grazing.cos_outer = std::cos(1.5 * M_PI / 180);
    grazing.cos_inner = std::cos(1 * M_PI / 180);
    grazing.intensity = Spectrum(grazing.intensity.kind(), grazing.intensity.scale() * 4);
    s.point_lights.push_back(grazing);
    return s;
}

}  // namespace

TEST(Hybrid, LightPartChoosesOnlyLightsWhoseLightItCanOwn) {
    Scene s = spot_caustic_scene(Integrator::Hybrid);
    ASSERT_TRUE(light_part_owns_light_of(s, s.point_lights[0]));
    ASSERT_FALSE(light_part_owns_light_of(s, s.point_lights[1]));
    const KernelPlan plan = plan_kernels(s);
    const PackedScene packed = pack_scene(s, plan.bins.lane_groups(), plan.bins.used_lanes());
    const std::vector<float> hybrid = light_selection_cdf(s, packed, plan.bins, true);
    ASSERT_EQ(hybrid.size(), 2u);
    EXPECT_EQ(hybrid[0], 1.0f);  // every particle from the spot on the glass
    EXPECT_EQ(hybrid[1], 1.0f);  // none from the grazing one (the path tracer's alone)
    const std::vector<float> light = light_selection_cdf(s, packed, plan.bins, false);
    EXPECT_GT(light[0], 0.0f);
    EXPECT_LT(light[0], 1.0f);  // the light integrator needs both
    // With only the grazing spot, hybrid's light part would own nothing: the plan leaves it out.
    s.point_lights.erase(s.point_lights.begin());
    EXPECT_FALSE(light_tracer_owns_light(s));
    const KernelPlan path_only = plan_kernels(s);
    ASSERT_EQ(path_only.parts.size(), 1u);
    EXPECT_EQ(path_only.parts[0].kernel_name(), "render_path");
}

TEST(Hybrid, SpotsLeftOutOfTheLightPartLoseNoLight) {
    // The grazing spot's light reaches the camera only by the path tracer's next-event
    // estimation in hybrid, and by particles in the light integrator; the caustic of the spot on
    // the glass only by particles in both. Means over 8 seeds agree.
    const auto light = support::over_seeds(spot_caustic_scene(Integrator::Light));
    const auto hybrid = support::over_seeds(spot_caustic_scene(Integrator::Hybrid));
    EXPECT_TRUE(support::same_image(light, hybrid));
    // The grazing spot adds light the check would miss if it were lost: well beyond the tolerance.
    Scene without = spot_caustic_scene(Integrator::Light);
    without.point_lights.pop_back();
    const auto alone = support::over_seeds(without);
    EXPECT_GT(light.mean - alone.mean, 8 * std::hypot(light.standard_error, alone.standard_error));
}

TEST(Hybrid, FewerLightPathsPerPassKeepTheMean) {
    // light_paths below 1 traces fewer particles per pass, spread over the work items, and
    // divides by their count: the same image in the mean, noisier per pass.
    Scene s = newton_prism_beam_only(64, 36, 4, Integrator::Hybrid);
    const auto full = support::over_seeds(s);
    s.render.light_paths_per_pixel = 0.3;
    const auto fewer = support::over_seeds(s);
    EXPECT_TRUE(support::same_image(full, fewer));
    EXPECT_GT(fewer.relative_error, full.relative_error);
}

namespace {

// Where the beam's central ray meets the screen at wavelength nm: the ray crosses the prism's
// left face and leaves by its right face (flat faces keep the beam parallel, so the spot is
// centred on this point), computed in double from Snell's law and the catalogue index.
Vec3 central_ray_on_screen(const Scene& s, double nm, const std::string& glass_name) {
    const BeamLight& beam = s.beam_lights[0];
    const auto glass = catalogue_glass(glass_name);
    const double n = glass->at(nm);
    const ConvexPolyhedron& prism = s.shapes[0].convex;
    auto plane_hit = [](Vec3 o, Vec3 d, const std::array<double, 4>& p) {
        const Vec3 nn{p[0], p[1], p[2]};
        return (p[3] - dot(nn, o)) / dot(nn, d);
    };
    // The entry face is the one the ray meets first from outside, the exit the one it leaves by.
    Vec3 o = beam.center, d = beam.direction;
    double t_in = -1e30, t_out = 1e30;
    int f_in = -1, f_out = -1;
    for (int i = 0; i < static_cast<int>(prism.planes.size()); ++i) {
        const auto& p = prism.planes[static_cast<std::size_t>(i)];
        const double dn = p[0] * d.x + p[1] * d.y + p[2] * d.z, t = plane_hit(o, d, p);
        if (dn < 0 && t > t_in) { t_in = t; f_in = i; }
        if (dn > 0 && t < t_out) { t_out = t; f_out = i; }
    }
    const auto& pin = prism.planes[static_cast<std::size_t>(f_in)];
    o = o + d * t_in;
    EXPECT_TRUE(support::refract(d, Vec3{pin[0], pin[1], pin[2]}, 1 / n, &d));
    double t_exit = 1e30;
    for (const auto& p : prism.planes) {
        const double dn = p[0] * d.x + p[1] * d.y + p[2] * d.z;
        if (dn > 0) t_exit = std::min(t_exit, plane_hit(o, d, p));
    }
    o = o + d * t_exit;
    int exit_face = -1;
    for (int i = 0; i < static_cast<int>(prism.planes.size()); ++i) {
        const auto& p = prism.planes[static_cast<std::size_t>(i)];
        if (std::abs(p[0] * o.x + p[1] * o.y + p[2] * o.z - p[3]) < 1e-9) exit_face = i;
    }
    const auto& pout = prism.planes[static_cast<std::size_t>(exit_face)];
    EXPECT_TRUE(support::refract(d, -Vec3{pout[0], pout[1], pout[2]}, n, &d));
    (void)f_out;
    // The screen: the rectangle's plane.
    const Shape& screen = s.shapes[1];
    const double t = dot(screen.point - o, screen.normal) / dot(d, screen.normal);
    return o + d * t;
}

// The pinhole camera's image position of a point, in pixels.
std::array<double, 2> project(const Scene& s, Vec3 x) {
    const Camera& c = s.camera;
    const Vec3 f = normalize(c.look_at - c.position), r = normalize(cross(f, c.up)), u = cross(r, f);
    const double hh = std::tan(c.vertical_fov_deg * M_PI / 360), hw = hh * s.film.width / s.film.height;
    const Vec3 d = x - c.position;
    const double xc = dot(d, r) / dot(d, f), yc = dot(d, u) / dot(d, f);
    return {(xc / hw + 1) / 2 * s.film.width, (1 - yc / hh) / 2 * s.film.height};
}

}  // namespace

TEST(Light, NewtonPrismPeaksLandWhereSnellsLawPutsThem) {
    // Each bin's light on the screen is centred where the analytic ray through the prism lands:
    // the centroid of the bin in the image within one pixel of its projection. The slit is made
    // a small square here: a long slit's spot on the tilted screen has its image centroid off its
    // centre's projection (perspective), by about a pixel.
    Scene s = newton_prism_beam_only();
    s.beam_lights[0].slit_width = s.beam_lights[0].slit_length = 0.005;
    s.render.spp = 8;
    s.spectral.bins = 8;
    s.spectral.jitter = false;
    const RenderResult r = render(support::device(), s);
    const std::size_t bins = 8;
    for (std::size_t b = 0; b < bins; ++b) {
        double sx = 0, sy = 0, w = 0;
        for (int y = 0; y < r.height; ++y)
            for (int x = 0; x < r.width; ++x) {
                const double v = r.spectral[(static_cast<std::size_t>(y) * r.width + x) * bins + b];
                sx += v * (x + 0.5);
                sy += v * (y + 0.5);
                w += v;
            }
        ASSERT_GT(w, 0.0) << "bin " << b;
        const auto expect = project(s, central_ray_on_screen(s, r.bins.centre(static_cast<int>(b)), "N-SF11"));
        if (getenv("SPECTRACE_NEWTON_DEBUG")) printf("bin %zu: centroid %.2f %.2f expected %.2f %.2f\n", b, sx / w, sy / w, expect[0], expect[1]);
        EXPECT_NEAR(sx / w, expect[0], 1.0) << "bin " << b << " at " << r.bins.centre(static_cast<int>(b)) << " nm";
        EXPECT_NEAR(sy / w, expect[1], 1.0) << "bin " << b << " at " << r.bins.centre(static_cast<int>(b)) << " nm";
    }
}

TEST(Light, LaserLinesGetTheirOwnLanesAndLandWhereSnellsLawPutsThem) {
    Scene s = load_scene(SPECTRACE_SOURCE_DIR "/scenes/laser-prism.json");
    s.render.spp = 4;
    const RenderResult r = render(support::device(), s);
    EXPECT_EQ(r.stats.nonfinite, 0u);
    ASSERT_EQ(r.bins.lines(), (std::vector<double>{450, 532, 650}));
    EXPECT_TRUE(r.bins.active().empty());  // no continuous emitter: no bin is traced
    const std::size_t nl = r.bins.lines().size();
    for (std::size_t l = 0; l < nl; ++l) {
        const double nm = r.bins.lines()[l];
        double sx = 0, sy = 0, w = 0;
        for (int y = 0; y < r.height; ++y)
            for (int x = 0; x < r.width; ++x) {
                const double v = r.lines[(static_cast<std::size_t>(y) * r.width + x) * nl + l];
                sx += v * (x + 0.5);
                sy += v * (y + 0.5);
                w += v;
            }
        ASSERT_GT(w, 0.0) << nm;
        const auto expect = project(s, central_ray_on_screen(s, nm, "F2"));
        EXPECT_NEAR(sx / w, expect[0], 1.0) << nm << " nm";
        EXPECT_NEAR(sy / w, expect[1], 1.0) << nm << " nm";
    }
}

TEST(Render, PaddingLanesStayFiniteWithDielectrics) {
    // 3 bins leave 13 padding lanes; they must see valid indices (no 0/0) and carry no light.
    Scene s = load_scene(SPECTRACE_SOURCE_DIR "/scenes/tir.json");
    s.film.width = 40;
    s.film.height = 24;
    s.render.spp = 2;
    s.spectral.bins = 3;
    const RenderResult r = render(support::device(), s);
    EXPECT_EQ(r.stats.nonfinite, 0u);
}

TEST(Light, SpotLightConeAgreesBetweenWhittedAndTheLightTracer) {
    // A spot light over a plane: whitted evaluates the cone on each shadow ray; the light tracer
    // samples directions inside the cone. Same image mean; and the cone darkens the image against
    // a point light of the same intensity, while the centre, inside the cone, stays as bright.
    const std::string scene = R"({
      "camera": {"position": [0, 2.2, 4.5], "look_at": [0, 0, 0], "fov": 50},
      "film": {"width": 48, "height": 32},
      "render": {"spp": 64, "seed": 3},
      "materials": {"white": {"type": "lambert", "reflectance": 0.8}},
      "shapes": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "white"}],
      "lights": [LIGHT]})";
    auto make = [&](const std::string& light) {
        std::string s = scene;
        s.replace(s.find("LIGHT"), 5, light);
        return support::scene_from_json(s);
    };
    Scene spot = make(R"({"type": "spot", "position": [0, 2.5, 0], "direction": [0, -1, 0], "angle": 30, "inner_angle": 20,
                          "spectrum": {"illuminant": "D65"}, "scale": 12})");
    Scene point = make(R"({"type": "point", "position": [0, 2.5, 0], "spectrum": {"illuminant": "D65"}, "scale": 12})");
    const RenderResult ws = render(support::device(), spot), wp = render(support::device(), point);
    EXPECT_LT(image_mean(ws), 0.8 * image_mean(wp));
    double max_s = 0, max_p = 0;
    for (std::size_t i = 1; i < ws.xyz.size(); i += 3) {
        max_s = std::max(max_s, double(ws.xyz[i]));
        max_p = std::max(max_p, double(wp.xyz[i]));
    }
    EXPECT_NEAR(max_s / max_p, 1.0, 1e-3);
    spot.render.integrator = Integrator::Light;
    const RenderResult ls = render(support::device(), spot);
    const double se = ls.stats.relative_error / std::sqrt(48.0 * 32.0);
    EXPECT_LT(std::abs(image_mean(ls) / image_mean(ws) - 1), 4 * se + 2e-3) << "se " << se;
}

TEST(Path, EmissionConeAgreesBetweenLightSamplingAndBsdfSampling) {
    // A coned area light over a floor. As a rectangle it is sampled by next-event estimation
    // (with MIS); as a mesh of two triangles it is found only by the BSDF's own sampling. Both are
    // unbiased, so the image means agree; the cone's cut-off shows as the dark outer floor.
    const std::string base = R"({
      "camera": {"position": [0, 1.5, 3], "look_at": [0, 0, 0], "fov": 60},
      "film": {"width": 32, "height": 24},
      "render": {"integrator": "path", "spp": 32, "max_depth": 4, "seed": 5},
      "materials": {"floor": {"type": "lambert", "reflectance": 0.7},
                    "lamp": {"type": "emissive", "radiance": 4, "cone": {"angle": 35, "inner_angle": 25}}},
      "shapes": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "floor"}, LAMP]})";
    auto make = [&](const std::string& lamp) {
        std::string s = base;
        s.replace(s.find("LAMP"), 4, lamp);
        return support::scene_from_json(s);
    };
    const Scene rect = make(R"({"type": "rectangle", "corner": [-0.3, 1.5, -0.3], "edge_u": [0.6, 0, 0], "edge_v": [0, 0, 0.6], "material": "lamp"})");
    const Scene mesh = make(R"({"type": "mesh", "material": "lamp", "vertices": [[-0.3, 1.5, -0.3], [0.3, 1.5, -0.3], [0.3, 1.5, 0.3], [-0.3, 1.5, 0.3]],
                               "indices": [[0, 1, 2], [0, 2, 3]]})");
    // The means over 8 seeds each, with their standard errors (BSDF-only sampling of a small
    // light is heavy-tailed: the spread over independent renders is the honest error bar).
    auto over_seeds = [](Scene s, double* error) {
        const auto st = support::over_seeds(s);
        *error = st.relative_error;
        return std::pair{st.mean, st.standard_error};
    };
    double err_a = 0, err_b = 0;
    const auto [ma, sa] = over_seeds(rect, &err_a);
    const auto [mb, sb] = over_seeds(mesh, &err_b);
    EXPECT_LT(std::abs(ma - mb), 4 * std::hypot(sa, sb) + 1e-3 * mb) << ma << " vs " << mb;
    EXPECT_LT(err_a, err_b);  // light sampling helps
}

TEST(Light, PathAndLightAgreeWithAnAreaLightAndNoSpecularChains) {
    // A Lambert floor and sphere under an emitting rectangle that the camera also sees: the path
    // tracer (next-event estimation with MIS) and the light tracer (particles from the rectangle,
    // and the rectangle's own points splatted to the camera) estimate the same image; means over 8
    // seeds each agree within four standard errors.
    const Scene base = support::scene_from_json(R"({
      "camera": {"position": [0, 1.2, 3], "look_at": [0, 0.3, 0], "fov": 50},
      "film": {"width": 32, "height": 24},
      "render": {"spp": 16, "max_depth": 6},
      "materials": {"floor": {"type": "lambert", "reflectance": 0.6},
                    "ball": {"type": "lambert", "reflectance": {"rgb": [0.7, 0.3, 0.2]}},
                    "lamp": {"type": "emissive", "radiance": {"blackbody": 5000, "scale": 6}}},
      "shapes": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "floor"},
                 {"type": "sphere", "center": [0.3, 0.35, 0], "radius": 0.35, "material": "ball"},
                 {"type": "rectangle", "corner": [-0.6, 1.6, -0.4], "edge_u": [0.5, 0, 0], "edge_v": [0, 0, 0.5], "material": "lamp"}]})");
    const auto path = support::over_seeds(base, Integrator::Path);
    const auto light = support::over_seeds(base, Integrator::Light);
    EXPECT_GT(light.mean, 0.0);
    EXPECT_TRUE(support::same_image(path, light)) << "path vs light";
}

namespace {

// An octahedron with smooth vertex normals (the normalised positions), lit by a point light:
// the shading normal is 54 degrees off the geometric one at the vertices.
Scene smooth_octahedron(Integrator integrator) {
    Scene s = support::scene_from_json(R"({
      "camera": {"position": [0.4, 0.5, 3], "look_at": [0, 0, 0], "fov": 45},
      "film": {"width": 40, "height": 30},
      "render": {"spp": 16},
      "materials": {"white": {"type": "lambert", "reflectance": 0.8}},
      "shapes": [{"type": "mesh", "material": "white",
                  "vertices": [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]],
                  "normals": [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]],
                  "indices": [[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]]}],
      "lights": [{"type": "point", "position": [2, 2.5, 2.5], "spectrum": {"illuminant": "D65"}, "scale": 10}]})");
    s.render.integrator = integrator;
    return s;
}

}  // namespace

TEST(Light, ShadingNormalsAgreeWithThePathTracer) {
    // Particles arrive with the geometric cosine in their density; the scattering integral the path
    // tracer estimates uses the shading one. Without the adjoint correction the light tracer's
    // octahedron came out 8 % brighter than the path tracer's (about 5 standard errors).
    const auto path = support::over_seeds(smooth_octahedron(Integrator::Path));
    const auto light = support::over_seeds(smooth_octahedron(Integrator::Light));
    EXPECT_TRUE(support::same_image(path, light));
}

TEST(Light, CountsSplatsThatFloatOrTheFixedPointCannotHold) {
    // A light so bright that its splats overflow: they must be counted (and kept out of the
    // image), as the camera integrators count their non-finite lanes.
    Scene s = smooth_octahedron(Integrator::Light);
    for (auto& l : s.point_lights) l.intensity = Spectrum(l.intensity.kind(), l.intensity.scale() * 1e36);
    s.render.spp = 2;
    const RenderResult r = render(support::device(), s);
    EXPECT_GT(r.stats.nonfinite, 0u);
    for (float v : r.xyz) ASSERT_TRUE(std::isfinite(v));
}

namespace {

// A glass sphere above a Lambert floor under an environment map of a dim sky with a bright patch
// high in front (a small sun), seen from a camera that looks at the floor under the sphere: the
// map's direct light (the path tracer's in hybrid) and its caustic through the sphere (the light
// part's, from particles started at the map towards the sphere).
Scene sun_caustic_scene(Integrator integrator) {
    const std::string map = support::write_environment_map("sun-caustic", 64, 32, [](int x, int y) {
        const bool sun = x >= 30 && x < 34 && y >= 4 && y < 7;
        return sun ? std::array<float, 3>{300, 290, 270} : std::array<float, 3>{0.2f, 0.25f, 0.3f};
    });
    Scene s = support::scene_from_json(fmt::format(R"({{
      "camera": {{"position": [0, 0.04, 2.5], "look_at": [0, 0, -0.3], "fov": 4}},
      "film": {{"width": 48, "height": 32}},
      "render": {{"spp": 32, "max_depth": 16, "seed": 4}},
      "background": {{"image": "{}"}},
      "materials": {{"glass": {{"type": "dielectric", "ior": 1.5}}, "floor": {{"type": "lambert", "reflectance": 0.8}}}},
      "shapes": [{{"type": "sphere", "center": [0, 0.6, -0.3], "radius": 0.5, "material": "glass"}},
                 {{"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "floor"}}]}})",
                                                   map));
    s.render.integrator = integrator;
    return s;
}

}  // namespace

TEST(Hybrid, CountsEveryPathFromAnEnvironmentMapOnce) {
    // The path tracer alone is unbiased here (it finds the caustic through the glass by chance, the
    // sun being a patch of the map, not a delta); hybrid gives the caustic to its light part and
    // drops those paths from its path part, so both agree in the mean, and hybrid's error is the
    // smaller (heavy-tailed: standard errors over 8 seeds).
    const auto path = support::over_seeds(sun_caustic_scene(Integrator::Path));
    const auto hybrid = support::over_seeds(sun_caustic_scene(Integrator::Hybrid));
    const double se = std::hypot(path.standard_error, hybrid.standard_error);
    std::printf("environment caustic: path %.5f +- %.5f, hybrid %.5f +- %.5f\n", path.mean, path.standard_error, hybrid.mean,
                hybrid.standard_error);
    EXPECT_LT(std::abs(hybrid.mean - path.mean), 4 * se + 1e-3 * path.mean);
    EXPECT_LT(hybrid.standard_error, path.standard_error);
    const KernelPlan plan = plan_kernels(sun_caustic_scene(Integrator::Hybrid));
    ASSERT_EQ(plan.parts.size(), 2u);
    EXPECT_EQ(plan.parts[1].kernel_name(), "render_light");
}

TEST(LightTracer, StartsParticlesFromAnEnvironmentMap) {
    // A Lambert sphere alone under a map, filling the view: its radiance is what the map gives it,
    // found by the path tracer from the sphere and by the light tracer from the map (particles
    // towards the sphere's bound, carrying L pi r^2 / pdf).
    const std::string map = support::write_environment_map("light-from-map", 32, 16, [](int x, int y) {
        return std::array<float, 3>{0.5f + 0.5f * float(x) / 32, 1.5f - float(y) / 16, 0.7f};
    });
    auto scene = [&](Integrator integrator) {
        Scene s = support::scene_from_json(fmt::format(R"({{
          "camera": {{"position": [0, 0, 4], "look_at": [0, 0, 0], "fov": 10}},
          "film": {{"width": 24, "height": 24}},
          "render": {{"spp": 16, "max_depth": 8, "seed": 2}},
          "background": {{"image": "{}"}},
          "materials": {{"m": {{"type": "lambert", "reflectance": 0.6}}}},
          "shapes": [{{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"}}]}})",
                                                       map));
        s.render.integrator = integrator;
        return s;
    };
    // What it cannot do is said: the map seen directly is missing.
    EXPECT_NE(unseen_light_warning(scene(Integrator::Light)).find("the map seen directly"), std::string::npos);
    const auto path = support::over_seeds(scene(Integrator::Path));
    const auto light = support::over_seeds(scene(Integrator::Light));
    EXPECT_GT(light.mean, 0.0);
    EXPECT_LT(std::abs(light.mean - path.mean), 4 * std::hypot(path.standard_error, light.standard_error) + 1e-3 * path.mean)
        << light.mean << " vs " << path.mean;
}
