// Meshes, the BVH, convex shapes and their degenerate inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "geometry/bvh.h"
#include "geometry/mesh.h"
#include "probe_scene.h"
#include "render/renderer.h"
#include "scene/scene_loader.h"
#include "test_support.h"
#include "util/errors.h"

using namespace spectrace;

namespace {

std::string expect_input_error(const std::string& json, const std::string& name = "geo.json") {
    try {
        parse_scene(json, name);
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "no error for " << json;
    return "";
}

std::string scene_with_shape(const std::string& shape, const std::string& material = R"({"type": "lambert"})") {
    return fmt::format(R"({{"camera": {{"position": [0, 0, 5], "look_at": [0, 0, 0]}},
        "materials": {{"m": {}}}, "shapes": [{}]}})", material, shape);
}

// Double-precision Moller-Trumbore, for the brute-force reference.
double ray_triangle(Vec3 o, Vec3 d, Vec3 a, Vec3 b, Vec3 c) {
    const Vec3 e1 = b - a, e2 = c - a, p = cross(d, e2);
    const double det = dot(e1, p);
    if (std::abs(det) < 1e-300) return -1;
    const Vec3 s = o - a;
    const double u = dot(s, p) / det;
    if (u < 0 || u > 1) return -1;
    const Vec3 q = cross(s, e1);
    const double v = dot(d, q) / det;
    if (v < 0 || u + v > 1) return -1;
    const double t = dot(e2, q) / det;
    return t > 0 ? t : -1;
}

}  // namespace

TEST(Bvh, BoundsContainTheirTrianglesAndEveryTriangleIsInOneLeaf) {
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> u(-10, 10), small(-0.5, 0.5);
    BvhInput in;
    for (int i = 0; i < 5000; ++i) {
        const Vec3 c{u(rng), u(rng), u(rng)};
        in.triangles.push_back({c + Vec3{small(rng), small(rng), small(rng)}, c + Vec3{small(rng), small(rng), small(rng)},
                                c + Vec3{small(rng), small(rng), small(rng)}});
    }
    const Bvh bvh = build_bvh(in);
    std::vector<int> seen(in.triangles.size(), 0);
    std::function<void(int, const BvhNode*)> walk = [&](int n, const BvhNode* parent) {
        const BvhNode& node = bvh.nodes[static_cast<std::size_t>(n)];
        if (parent)
            for (int k = 0; k < 3; ++k) {
                EXPECT_GE(node.lo[k], parent->lo[k]);
                EXPECT_LE(node.hi[k], parent->hi[k]);
            }
        if (node.count == 0) {
            walk(static_cast<int>(node.left_first), &node);
            walk(static_cast<int>(node.left_first) + 1, &node);
            return;
        }
        EXPECT_LE(node.count, 4u);
        for (st_u32 i = node.left_first; i < node.left_first + node.count; ++i) {
            const int t = bvh.order[i];
            ++seen[static_cast<std::size_t>(t)];
            for (const Vec3& v : in.triangles[static_cast<std::size_t>(t)]) {
                EXPECT_GE(v.x, node.lo[0]);
                EXPECT_LE(v.x, node.hi[0]);
                EXPECT_GE(v.y, node.lo[1]);
                EXPECT_LE(v.y, node.hi[1]);
                EXPECT_GE(v.z, node.lo[2]);
                EXPECT_LE(v.z, node.hi[2]);
            }
        }
    };
    walk(0, nullptr);
    for (int s : seen) ASSERT_EQ(s, 1);
    EXPECT_LT(bvh.depth, 40);
}

TEST(Bvh, NoTreeIsDeeperThanItsDepthLimit) {
    // The builder stops at its depth limit (which keeps the collapsed wide tree within the kernels'
    // stack, test_wide_bvh.cpp): with the limit at 6 levels, a soup that needs about 12 keeps
    // every triangle in the leaves of level 6.
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(-10, 10);
    BvhInput in;
    for (int i = 0; i < 4000; ++i) {
        const Vec3 c{u(rng), u(rng), u(rng)};
        in.triangles.push_back({c, c + Vec3{0.1, 0, 0}, c + Vec3{0, 0.1, 0}});
    }
    EXPECT_GT(build_bvh(in).depth, 6);
    EXPECT_LE(build_bvh(in).depth, kBvhMaxDepth);
    const Bvh bvh = build_bvh(in, 4, 6);
    EXPECT_EQ(bvh.depth, 6);
    std::vector<int> seen(in.triangles.size(), 0);
    for (const BvhNode& n : bvh.nodes)
        for (st_u32 k = n.left_first; n.count > 0 && k < n.left_first + n.count; ++k) ++seen[static_cast<std::size_t>(bvh.order[k])];
    for (int s : seen) ASSERT_EQ(s, 1);
}

TEST(Bvh, KernelTraversalFindsTheNearestTriangleLikeBruteForce) {
    // A random triangle soup as an inline mesh; rays from random points; the kernel's nearest hit
    // against a double-precision brute-force search.
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-2, 2), small(-0.4, 0.4);
    nlohmann::json vertices = nlohmann::json::array(), indices = nlohmann::json::array();
    std::vector<std::array<Vec3, 3>> tris;
    for (int i = 0; i < 3000; ++i) {
        const Vec3 c{u(rng), u(rng), u(rng)};
        std::array<Vec3, 3> t;
        for (auto& v : t) {
            v = c + Vec3{small(rng), small(rng), small(rng)};
            vertices.push_back({v.x, v.y, v.z});
        }
        tris.push_back(t);
        indices.push_back({3 * i, 3 * i + 1, 3 * i + 2});
    }
    const std::string shape = fmt::format(R"({{"type": "mesh", "material": "m", "vertices": {}, "indices": {}}})",
                                          vertices.dump(), indices.dump());
    const Scene scene = support::scene_from_json(scene_with_shape(shape));
    support::ProbeScene probe(scene, support::centre_wavelengths(380, 780));
    std::vector<float> o, d;
    std::vector<double> want;
    std::uniform_real_distribution<double> dir(-1, 1);
    for (int i = 0; i < 256; ++i) {
        const Vec3 origin{u(rng) * 2, u(rng) * 2, u(rng) * 2};
        const Vec3 dv = normalize(Vec3{u(rng), u(rng), u(rng)} - origin);  // towards the soup
        // The reference uses the float32 inputs the kernel sees.
        const Vec3 of{float(origin.x), float(origin.y), float(origin.z)}, df{float(dv.x), float(dv.y), float(dv.z)};
        support::push_ray(o, d, of, df);
        double best = -1;
        const Vec3 dn = normalize(df);
        for (const auto& t : tris) {
            const Vec3 a{float(t[0].x), float(t[0].y), float(t[0].z)}, b{float(t[1].x), float(t[1].y), float(t[1].z)},
                c{float(t[2].x), float(t[2].y), float(t[2].z)};
            const double h = ray_triangle(of, dn, a, b, c);
            if (h > 0 && (best < 0 || h < best)) best = h;
        }
        want.push_back(best);
    }
    cl::Kernel k = probe.kernel("probe_intersect");
    int a = probe.bind_scene(k);
    k.setArg(a++, probe.input(o));
    k.setArg(a++, probe.input(d));
    const cl::Buffer out = probe.output(256);
    k.setArg(a++, out);
    const auto got = probe.run(k, 256, out, 256);
    int hits = 0, agree = 0;
    for (int i = 0; i < 256; ++i) {
        hits += want[i] > 0;
        // Rays through an edge may land on either neighbour: compare distances, not indices.
        if ((want[i] < 0 && got[i] < 0) || (want[i] > 0 && std::abs(got[i] - want[i]) <= 1e-4 * std::max(1.0, want[i])))
            ++agree;
    }
    EXPECT_GT(hits, 100);
    EXPECT_GE(agree, 255) << "of 256";  // allow one grazing edge case
}

TEST(Geometry, MeshPrismAndAnalyticPrismGiveTheSameImage) {
    Scene analytic = load_scene(SPECTRACE_SOURCE_DIR "/scenes/prism-view.json");
    analytic.film.width = 96;
    analytic.film.height = 54;
    analytic.render.spp = 2;
    // The same prism as a triangle mesh: the analytic shape's own (world-space) faces.
    Scene mesh = analytic;
    Shape& s = mesh.shapes[0];
    ASSERT_EQ(s.kind, ShapeKind::Convex);
    s.kind = ShapeKind::Mesh;
    s.mesh = s.convex.mesh;
    const RenderResult a = render(support::device(), analytic);
    const RenderResult b = render(support::device(), mesh);
    ASSERT_EQ(a.xyz.size(), b.xyz.size());
    std::size_t close = 0;
    double peak = 0;
    for (std::size_t i = 0; i < a.xyz.size(); ++i) peak = std::max(peak, double(a.xyz[i]));
    for (std::size_t i = 0; i < a.xyz.size(); ++i) close += std::abs(a.xyz[i] - b.xyz[i]) <= 1e-3 * peak;
    // Only pixels on the prism's silhouette edges may differ (float rounding of two exact surfaces).
    EXPECT_GE(double(close) / a.xyz.size(), 0.995);
    EXPECT_GT(b.stats.lane_splits, 0u);
}

TEST(Geometry, ObjFilesLoadWithNormalsAndDegenerateTrianglesAreCountedAndSkipped) {
    const std::string dir = support::temp_folder("obj");
    {
        std::ofstream f(dir + "/tet.obj");
        f << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv 2 0 0\n"
             "vn 0 0 -1\nvn 0 -1 0\nvn -1 0 0\nvn 1 1 1\n"
             "f 1//1 3//1 2//1\nf 1//2 2//2 4//2\nf 1//3 4//3 3//3\nf 2//4 3//4 4//4\n"
             "f 1 2 5\n";  // the last is degenerate: three collinear points
    }
    const Scene s = parse_scene(scene_with_shape(R"({"type": "mesh", "material": "m", "file": "tet.obj"})"), dir + "/scene.json");
    ASSERT_EQ(s.shapes.size(), 1u);
    EXPECT_EQ(s.shapes[0].mesh.triangles.size(), 4u);
    EXPECT_EQ(s.shapes[0].mesh.skipped_degenerate, 1);
    EXPECT_EQ(s.shapes[0].mesh.normals.size(), s.shapes[0].mesh.positions.size());
}

TEST(Geometry, BadMeshInputIsAClearError) {
    const std::string dir = support::temp_folder("obj_bad");
    {
        std::ofstream f(dir + "/nan.obj");
        f << "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n";
    }
    std::string e = expect_input_error(scene_with_shape(R"({"type": "mesh", "material": "m", "file": "missing.obj"})"), dir + "/s.json");
    EXPECT_NE(e.find("/shapes/0/file"), std::string::npos) << e;
    EXPECT_NE(e.find("missing.obj"), std::string::npos) << e;
    e = expect_input_error(scene_with_shape(R"({"type": "mesh", "material": "m", "file": "nan.obj"})"), dir + "/s.json");
    EXPECT_NE(e.find("vertex 2 is not finite"), std::string::npos) << e;
    e = expect_input_error(scene_with_shape(R"({"type": "mesh", "material": "m", "vertices": [[0,0,0],[1,0,0],[2,0,0]], "indices": [[0,1,2]]})"));
    EXPECT_NE(e.find("at least one triangle of non-zero area"), std::string::npos) << e;
    e = expect_input_error(scene_with_shape(R"({"type": "mesh", "material": "m", "vertices": [[0,0,0],[1,0,0],[0,1,0]], "indices": [[0,1,3]]})"));
    EXPECT_NE(e.find("/shapes/0/indices/0/2"), std::string::npos) << e;
    e = expect_input_error(scene_with_shape(R"({"type": "sphere", "material": "m", "center": [0,0,0], "radius": 1,
                                                "transform": {"scale": [1, 2, 1]}})"));
    EXPECT_NE(e.find("/shapes/0/transform"), std::string::npos) << e;
}

TEST(Geometry, IndexThatLeavesThePhysicalRangeIsAnErrorNamingTheWavelength) {
    // A Cauchy fit that dips below 1 inside the range, and a Sellmeier resonance at 420 nm.
    std::string e = expect_input_error(scene_with_shape(R"({"type": "sphere", "material": "m", "center": [0,0,0], "radius": 1})",
                                                        R"({"type": "dielectric", "ior": {"cauchy": [1.0, -0.02]}})"));
    EXPECT_NE(e.find("/materials/m/ior"), std::string::npos) << e;
    EXPECT_NE(e.find("< 1 at 380 nm"), std::string::npos) << e;
    e = expect_input_error(scene_with_shape(R"({"type": "sphere", "material": "m", "center": [0,0,0], "radius": 1})",
                                            R"({"type": "dielectric", "ior": {"sellmeier": {"form": "B", "B": [1.0], "C": [0.42]}}})"));
    EXPECT_NE(e.find("n^2"), std::string::npos) << e;
    EXPECT_NE(e.find("nm (below a Sellmeier resonance)"), std::string::npos) << e;
    // N-SF11's nearest pole is at 249.6 nm: fine over 380-780, an error over 360-830? No: still
    // n^2 > 1 there. The index must also be a number.
    e = expect_input_error(scene_with_shape(R"({"type": "sphere", "material": "m", "center": [0,0,0], "radius": 1})",
                                            R"({"type": "dielectric", "ior": {"catalogue": "unobtainium"}})"));
    EXPECT_NE(e.find("N-BK7"), std::string::npos) << e;
}

TEST(Geometry, ConvexShapesHaveOutwardPlanes) {
    const ConvexPolyhedron p = make_prism(60, 2, 1);
    EXPECT_EQ(p.planes.size(), 5u);
    const ConvexPolyhedron b = make_box({1, 2, 3});
    EXPECT_EQ(b.planes.size(), 6u);
    // Every vertex lies inside or on every plane; the centroid strictly inside.
    for (const auto* poly : {&p, &b}) {
        Vec3 c{0, 0, 0};
        for (const Vec3& v : poly->mesh.positions) c = c + v * (1.0 / poly->mesh.positions.size());
        for (const auto& pl : poly->planes) {
            const Vec3 n{pl[0], pl[1], pl[2]};
            EXPECT_LT(dot(n, c), pl[3]);
            for (const Vec3& v : poly->mesh.positions) EXPECT_LE(dot(n, v), pl[3] + 1e-12);
        }
    }
    // The prism's apex angle: the two faces meeting at the apex make 180 - 60 degrees.
    const Vec3 left{-std::cos(M_PI / 6), std::sin(M_PI / 6), 0}, right{std::cos(M_PI / 6), std::sin(M_PI / 6), 0};
    int found = 0;
    for (const auto& pl : p.planes) found += (std::abs(pl[0] - left.x) < 1e-12 && std::abs(pl[1] - left.y) < 1e-12) ||
                                             (std::abs(pl[0] - right.x) < 1e-12 && std::abs(pl[1] - right.y) < 1e-12);
    EXPECT_EQ(found, 2);
}
