// The stability suite (docs/numerics.md): stiff and extreme cases, each checked against its
// expected result, never only "no crash", and in every case no NaN or Inf in any output.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "render/renderer.h"
#include "scene/scene_loader.h"
#include "spectral/cie.h"
#include "test_support.h"

using namespace spectrace;

namespace {

// Every render of the suite: no lane was NaN or Inf, no branch was dropped, every pixel finite.
void expect_clean(const RenderResult& r, const std::string& what) {
    EXPECT_EQ(r.stats.nonfinite, 0u) << what;
    EXPECT_EQ(r.stats.dropped_branches, 0u) << what;
    for (float v : r.xyz) ASSERT_TRUE(std::isfinite(v)) << what;
    for (float v : r.spectral) ASSERT_TRUE(std::isfinite(v)) << what;
}

// A slab of index n (the camera looks through it at normal incidence) in front of a white emitter.
Scene slab(const std::string& ior, const std::string& integrator, int spp) {
    return support::scene_from_json(fmt::format(R"({{
      "camera": {{"position": [0, 0, 5], "look_at": [0, 0, 0], "fov": 0.5}},
      "film": {{"width": 16, "height": 16}},
      "spectral": {{"range": [500, 600], "bins": 16, "sampling": "centres"}},
      "render": {{"integrator": "{}", "spp": {}, "max_depth": 256, "min_branch_weight": 0, "seed": 4}},
      "materials": {{"glass": {{"type": "dielectric", "ior": {}}}, "wall": {{"type": "emissive", "radiance": 1}}}},
      "shapes": [{{"type": "box", "size": [4, 4, 1], "material": "glass"}},
                 {{"type": "rectangle", "corner": [-5, -5, -3], "edge_u": [10, 0, 0], "edge_v": [0, 10, 0], "material": "wall"}}]}})",
                                                integrator, spp, ior));
}

}  // namespace

TEST(Stability, IndexOneMakesAnObjectVanish) {
    // Glass spheres of index 1 over the checkerboard: no reflection, no bend; the image is the
    // board's, but for the ray offsets (2^-17 of the hit's coordinates) that may flip a cell edge.
    // The board is lit by an ambient term alone: whitted's shadow rays take glass as opaque.
    Scene with = load_scene(SPECTRACE_SOURCE_DIR "/scenes/dispersion-spheres.json");
    with.film.width = 64;
    with.film.height = 36;
    with.render.spp = 2;
    with.point_lights.clear();
    with.ambient = Spectrum::constant(1);
    Scene without = with;
    const std::size_t board = with.shapes.size() - 1;  // the checkerboard comes last
    ASSERT_TRUE(with.materials[static_cast<std::size_t>(with.shapes[board].material)].is<CheckerMaterial>());
    with.media.push_back(Medium{"nothing", IorModel{}, std::nullopt});  // constant index 1
    Material glass;
    glass.name = "index one";
    glass.model = DielectricMaterial{static_cast<int>(with.media.size() - 1), with.scene_medium};
    with.materials.push_back(glass);
    for (std::size_t i = 0; i < board; ++i) with.shapes[i].material = static_cast<int>(with.materials.size() - 1);
    without.shapes = {without.shapes[board]};
    const RenderResult a = render(support::device(), with), b = render(support::device(), without);
    expect_clean(a, "index one");
    std::size_t same = 0;
    for (std::size_t i = 0; i < a.xyz.size(); ++i) same += std::abs(a.xyz[i] - b.xyz[i]) <= 1e-5f * (1 + std::abs(b.xyz[i]));
    EXPECT_GE(double(same), 0.995 * double(a.xyz.size())) << same << " of " << a.xyz.size();
    EXPECT_NEAR(support::image_mean_luminance(a.xyz) / support::image_mean_luminance(b.xyz), 1.0, 1e-3);
}

TEST(Stability, SlabsOfIndexNearOneAndOfIndexFour) {
    // With all internal reflections T = (1 - R) / (1 + R), R = ((n - 1) / (n + 1))^2: 1 - 5e-9 at
    // n = 1.0001 (the interface nearly vanishes: no cancellation may turn it into noise), 0.4706 at
    // n = 4 (R = 0.36: many internal reflections), by whitted (exact) and path (Fresnel sampled).
    for (const double n : {1.0001, 4.0}) {
        const double r0 = std::pow((n - 1) / (n + 1), 2), expect = (1 - r0) / (1 + r0);
        const RenderResult w = render(support::device(), slab(fmt::format("{}", n), "whitted", 1));
        expect_clean(w, "whitted");
        EXPECT_NEAR(support::pixel_mean(w).mean, expect, 2e-5) << "n " << n;
        const RenderResult p = render(support::device(), slab(fmt::format("{}", n), "path", 64));
        expect_clean(p, "path");
        const support::MeanAndError m = support::pixel_mean(p);
        EXPECT_LT(std::abs(m.mean - expect), 4 * m.standard_error + 1e-5) << "n " << n << ": " << m.mean << " +- " << m.standard_error;
    }
}

TEST(Stability, LightGuidedByTotalReflectionForThousandsOfBounces) {
    // A rod 0.02 wide and 200 long (PMMA-like, n = 1.5) guides a white emitter's light to the face
    // the camera sees: inside, every ray meets the side walls beyond the critical angle, about 1300
    // times. All of it arrives but the two end faces' reflections: T = (1 - R) / (1 + R) with R
    // 0.04 to 0.0401 over the camera's angles. With a depth limit of 100 none of it arrives: the
    // limit is honoured, and nothing turns NaN on the way.
    auto rod = [](int depth) {
        return support::scene_from_json(fmt::format(R"({{
          "camera": {{"position": [0, 0, 0.06], "look_at": [0, 0, 0], "fov": 14}},
          "film": {{"width": 12, "height": 12}},
          "spectral": {{"range": [500, 600], "bins": 16, "sampling": "centres"}},
          "render": {{"spp": 1, "max_depth": {}, "min_branch_weight": 0}},
          "materials": {{"glass": {{"type": "dielectric", "ior": 1.5}}, "wall": {{"type": "emissive", "radiance": 1}}}},
          "shapes": [{{"type": "box", "size": [0.02, 0.02, 200], "material": "glass", "transform": {{"translate": [0, 0, -100]}}}},
                     {{"type": "rectangle", "corner": [-1, -1, -200.01], "edge_u": [2, 0, 0], "edge_v": [0, 2, 0], "material": "wall"}}]}})",
                                                    depth));
    };
    const RenderResult deep = render(support::device(), rod(5000));
    expect_clean(deep, "rod");
    const double r0 = 0.04;
    EXPECT_NEAR(support::pixel_mean(deep).mean, (1 - r0) / (1 + r0), 2e-3);
    EXPECT_GT(deep.stats.rays, 12u * 12u * 1000u);  // the thousand bounces happened
    const RenderResult shallow = render(support::device(), rod(100));
    expect_clean(shallow, "rod, depth 100");
    EXPECT_LT(support::pixel_mean(shallow).mean, 1e-3);  // only the near face's reflection of nothing
}

TEST(Stability, AGlassSphereInAWhiteFurnaceIsInvisible) {
    // Energy is accounted for: a non-absorbing sphere in a uniform environment of radiance 1
    // returns exactly what enters it, so every pixel sees 1, through all its internal reflections.
    const Scene s = support::scene_from_json(R"({
      "camera": {"position": [0, 0, 4], "look_at": [0, 0, 0], "fov": 30},
      "film": {"width": 24, "height": 24},
      "spectral": {"range": [400, 700], "bins": 16},
      "render": {"integrator": "path", "spp": 16, "max_depth": 1000, "seed": 2},
      "background": 1,
      "materials": {"glass": {"type": "dielectric", "ior": {"catalogue": "N-SF11"}}},
      "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "glass"}]})");
    const RenderResult r = render(support::device(), s);
    expect_clean(r, "furnace");
    const support::MeanAndError m = support::pixel_mean(r);
    EXPECT_LT(std::abs(m.mean - 1), 4 * m.standard_error + 1e-5) << m.mean << " +- " << m.standard_error;
}

TEST(Stability, CoatedSpheresInAWhiteFurnaceAreInvisible) {
    // A lossless film only moves light between reflection and transmission: a soap bubble (air
    // inside, a water film 100-900 nm thick) and a coated flint sphere vanish in a uniform
    // environment, also where the path tracer chooses between the two by the lanes' mean
    // reflectance while each lane's own swings across the spectrum.
    // A uniform film, whose lanes' reflectances differ alike at every pixel, keeps a wrong weight
    // from averaging out over the frame.
    for (const char* material : {R"({"type": "dielectric", "ior": 1, "coating": {"ior": {"catalogue": "water"}, "thickness": {"from": [-1, 900], "to": [1, 100]}}})",
                                 R"({"type": "dielectric", "ior": 1, "coating": {"ior": 1.6, "thickness": 320}})",
                                 R"({"type": "dielectric", "ior": {"catalogue": "N-SF11"}, "coating": {"ior": 1.38, "thickness": 250}})"}) {
        const Scene s = support::scene_from_json(fmt::format(R"({{
          "camera": {{"position": [0, 0, 4], "look_at": [0, 0, 0], "fov": 30}},
          "film": {{"width": 24, "height": 24}},
          "spectral": {{"range": [400, 700], "bins": 16}},
          "render": {{"integrator": "path", "spp": 16, "max_depth": 1000, "seed": 2}},
          "background": 1,
          "materials": {{"film": {}}},
          "shapes": [{{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "film"}}]}})",
                                                             material));
        const RenderResult r = render(support::device(), s);
        expect_clean(r, "coated furnace");
        const support::MeanAndError m = support::pixel_mean(r);
        EXPECT_LT(std::abs(m.mean - 1), 4 * m.standard_error + 1e-5) << material << ": " << m.mean << " +- " << m.standard_error;
        // And no fireflies: every weight is F / p or (1 - F) / (1 - p) with p the lanes' mean F
        // (measured spreads 1.6e-4 and 5.1e-4; a weight of F over its own lane's F gave 1.2e3).
        EXPECT_LT(m.standard_error, 5e-3) << material;
    }
}

TEST(Stability, SliverAndZeroAreaTrianglesRenderAsThePlaneTheyTile) {
    // A square of two triangles, with a zero-area triangle and a sliver 1e-7 wide along its
    // diagonal: the zero-area one is skipped and counted, the sliver changes nothing.
    auto square = [](const std::string& extra_vertices, const std::string& extra_faces) {
        return support::scene_from_json(R"({
          "camera": {"position": [0.2, 0.3, 3], "look_at": [0, 0, 0], "fov": 40},
          "film": {"width": 32, "height": 32}, "render": {"spp": 2},
          "materials": {"w": {"type": "lambert", "reflectance": 0.7}},
          "shapes": [{"type": "mesh", "material": "w",
                      "vertices": [[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0])" + extra_vertices + R"(],
                      "indices": [[0, 1, 2], [0, 2, 3])" + extra_faces + R"(]}],
          "lights": [{"type": "point", "position": [0.5, 0.5, 2], "spectrum": {"illuminant": "D65"}, "scale": 4}]})");
    };
    const RenderResult plain = render(support::device(), square("", ""));
    const RenderResult odd = render(support::device(), square(", [0, 0, 0], [1e-7, -1e-7, 0]", ", [0, 2, 4], [0, 5, 2]"));
    expect_clean(odd, "slivers");
    EXPECT_EQ(odd.stats.skipped_triangles, 1);
    EXPECT_NEAR(support::image_mean_luminance(odd.xyz) / support::image_mean_luminance(plain.xyz), 1.0, 1e-4);
}

TEST(Stability, EmittersFromTinyToTheFloatLimitScaleTheImageExactly) {
    // Radiance is linear in the emission: 1e-6, 1e6 and 1e20 (the largest the format allows) times
    // a light give that many times the image, to float rounding, and nothing overflows.
    auto lit = [](double scale) {
        Scene s = support::scene_from_json(R"({
          "camera": {"position": [0, 0, 3], "look_at": [0, 0, 0]}, "film": {"width": 24, "height": 16},
          "render": {"spp": 2},
          "materials": {"w": {"type": "lambert", "reflectance": 0.8}},
          "shapes": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 1], "material": "w"}],
          "lights": [{"type": "point", "position": [0, 1, 2], "spectrum": {"illuminant": "D65"}}]})");
        s.point_lights[0].intensity = Spectrum(s.point_lights[0].intensity.kind(), scale);
        return render(support::device(), s);
    };
    const double unit = support::image_mean_luminance(lit(1).xyz);
    for (const double scale : {1e-6, 1e6, 1e20}) {
        const RenderResult r = lit(scale);
        expect_clean(r, fmt::format("scale {}", scale));
        EXPECT_NEAR(support::image_mean_luminance(r.xyz) / (unit * scale), 1.0, 1e-5) << scale;
    }
}

TEST(Stability, BlackMaterialsAreBlackNotNaN) {
    // Nothing to sample (every part's weight zero): scattering picks nothing, divides by nothing.
    for (const char* integrator : {"whitted", "path", "light"}) {
        const Scene s = support::scene_from_json(fmt::format(R"({{
          "camera": {{"position": [0, 0, 3], "look_at": [0, 0, 0]}}, "film": {{"width": 16, "height": 12}},
          "render": {{"integrator": "{}", "spp": 4}},
          "materials": {{"black": {{"type": "lambert", "reflectance": 0}}, "dull": {{"type": "glossy", "diffuse": 0, "specular": 0}},
                         "sheet": {{"type": "mixed_transmission", "reflectance": 0, "diffuse_transmittance": 0, "specular_transmittance": 0}}}},
          "shapes": [{{"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 1], "material": "black"}},
                     {{"type": "sphere", "center": [-0.6, 0, 0.4], "radius": 0.3, "material": "dull"}},
                     {{"type": "rectangle", "corner": [0.2, -0.3, 0.5], "edge_u": [0.6, 0, 0], "edge_v": [0, 0.6, 0], "material": "sheet"}}],
          "lights": [{{"type": "point", "position": [0, 1, 2], "spectrum": {{"illuminant": "D65"}}}}]}})",
                                                             integrator));
        const RenderResult r = render(support::device(), s);
        expect_clean(r, integrator);
        EXPECT_EQ(*std::max_element(r.xyz.begin(), r.xyz.end()), 0.0f) << integrator;
    }
}

TEST(Stability, ALaserLineOnABinEdgeLandsInOneBinWithItsExactColour) {
    // 425 nm is the edge between two of the twelve 25 nm bins over 400-700 nm: the line lands in one
    // of them (with its whole energy), and its colour is the CMFs at 425 nm, not a bin's average.
    const Scene s = support::scene_from_json(R"({
      "camera": {"position": [0, 0, 3], "look_at": [0, 0, 0]}, "film": {"width": 8, "height": 8},
      "spectral": {"range": [400, 700], "bins": 12},
      "render": {"spp": 1},
      "materials": {"w": {"type": "lambert", "reflectance": 1}},
      "shapes": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 1], "material": "w"}],
      "lights": [{"type": "point", "position": [0, 0, 2], "spectrum": {"lines": [[425, 1]]}}]})");
    const RenderResult r = render(support::device(), s);
    expect_clean(r, "line on an edge");
    ASSERT_EQ(r.bins.lines().size(), 1u);
    const std::size_t bins = 12;
    int lit_bins = 0;
    for (std::size_t b = 0; b < bins; ++b) lit_bins += r.spectral[b] > 0;  // pixel 0
    EXPECT_EQ(lit_bins, 0);  // the line is not spread over a bin: it has a value of its own
    EXPECT_GT(r.lines[0], 0.f);
    // x/y of the pixel: the chromaticity of 425 nm from the CIE 1931 1 nm table.
    const auto cmf = cie::cmf_at(425);
    const double X = r.xyz[0], Y = r.xyz[1], Z = r.xyz[2], sum = cmf[0] + cmf[1] + cmf[2];
    EXPECT_NEAR(X / (X + Y + Z), cmf[0] / sum, 1e-5);
    EXPECT_NEAR(Y / (X + Y + Z), cmf[1] / sum, 1e-5);
    EXPECT_NEAR(cmf[1] / sum, 0.0058, 3e-4);  // CIE 1931 at 425 nm: x-bar 0.2148, y-bar 0.0073, z-bar 1.0391
}

TEST(Stability, Float32AgreesWithFp64OnEveryDeterministicScene) {
    // whitted, light and hybrid renders are deterministic for their seed; only rounding differs
    // between the float32 and the fp64 kernel. The bound (docs/numerics.md): image means within
    // 1e-3, and half the pixels within 1e-3 relative; a few pixels may flip at silhouettes, cell
    // edges and caustic boundaries, where one ulp decides between two surfaces.
    if (!support::device().entry().fp64) GTEST_SKIP() << "no fp64";
    for (const char* name : {"phong-spheres", "lambert-d65", "tir", "dispersion-spheres", "prism-view", "newton-prism",
                             "laser-prism", "retroreflector"}) {
        Scene s = load_scene(std::string(SPECTRACE_SOURCE_DIR "/scenes/") + name + ".json");
        if (s.render.integrator == Integrator::Path) continue;
        s.film.width = 48;
        s.film.height = 27;
        s.render.spp = 2;
        RenderControls fp64;
        fp64.fp64 = true;
        const RenderResult a = render(support::device(), s), b = render(support::device(), s, fp64);
        expect_clean(a, name);
        expect_clean(b, name);
        EXPECT_NEAR(support::image_mean_luminance(a.xyz) / support::image_mean_luminance(b.xyz), 1.0, 1e-3) << name;
        std::vector<double> d;
        for (std::size_t i = 1; i < a.xyz.size(); i += 3) d.push_back(std::abs(a.xyz[i] - b.xyz[i]) / (std::abs(b.xyz[i]) + 1e-6));
        std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
        EXPECT_LT(d[d.size() / 2], 1e-3) << name;
    }
}

TEST(Stability, MisWeightsStayFiniteForDistantEmitters) {
    // The camera inside a Lambert sphere of radius 4.3e9 with a small area light near it: next-
    // event estimation from the far wall has an emitter density near 1e19, whose square overflows
    // float (the power heuristic gave inf / inf = NaN: found by the fuzz test; fails before the fix).
    const Scene s = support::scene_from_json(R"({
      "camera": {"position": [0, 1, 3], "look_at": [0, 1, 0]},
      "film": {"width": 16, "height": 12},
      "render": {"integrator": "path", "spp": 4, "max_depth": 4},
      "materials": {"w": {"type": "lambert", "reflectance": 0.5}, "lamp": {"type": "emissive", "radiance": 1}},
      "shapes": [{"type": "sphere", "center": [-0.45, 0.4, -0.35], "radius": 4294967299, "material": "w"},
                 {"type": "rectangle", "corner": [-0.3, 1.99, -0.3], "edge_u": [0.6, 0, 0], "edge_v": [0, 0, 0.6], "material": "lamp"}],
      "lights": []})");
    const RenderResult r = render(support::device(), s);
    expect_clean(r, "a sphere of radius 4.3e9 around the camera");
    EXPECT_GT(support::image_mean_luminance(r.xyz), 0.0);
}
