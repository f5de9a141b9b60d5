// OBJ polygons cut into triangles: convex and star-shaped faces by a fan from the first corner
// (linear time), others by ear clipping; every triangle turns the face's way and their areas add
// up to the face's.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "geometry/mesh.h"
#include "geometry/polygon_triangulation.h"
#include "test_support.h"
#include "util/errors.h"

using namespace spectrace;

namespace {

double signed_area_z(Vec3 a, Vec3 b, Vec3 c) { return 0.5 * cross(b - a, c - a).z; }

double polygon_area_z(const std::vector<Vec3>& p) {
    double a = 0;
    for (std::size_t i = 0; i < p.size(); ++i) a += 0.5 * cross(p[i], p[(i + 1) % p.size()]).z;
    return a;
}

// Triangulates and checks: n - 2 triangles, each turning the polygon's way, areas adding up.
void expect_exact_cover(const std::vector<Vec3>& p, const char* what) {
    std::string why;
    const auto t = triangulate_polygon(p, &why);
    ASSERT_TRUE(t) << what << ": " << why;
    EXPECT_EQ(t->size(), p.size() - 2) << what;
    double sum = 0;
    for (const auto& tri : *t) {
        const double a = signed_area_z(p[tri[0]], p[tri[1]], p[tri[2]]);
        EXPECT_GT(a, 0) << what;
        sum += a;
    }
    EXPECT_NEAR(sum, polygon_area_z(p), 1e-9 * std::fabs(polygon_area_z(p))) << what;
}

std::vector<Vec3> circle(int n, double r = 1) {
    std::vector<Vec3> p;
    for (int i = 0; i < n; ++i) p.push_back({r * std::cos(2 * M_PI * i / n), r * std::sin(2 * M_PI * i / n), 0});
    return p;
}

// A comb: teeth up from a base, far from star-shaped from any one corner.
std::vector<Vec3> comb(int teeth) {
    std::vector<Vec3> p{{double(2 * teeth), 0, 0}, {double(2 * teeth), 1, 0}};
    for (int i = teeth - 1; i >= 0; --i) {
        p.push_back({2.0 * i + 1.5, 1, 0});
        p.push_back({2.0 * i + 1.5, 3, 0});
        p.push_back({2.0 * i + 0.5, 3, 0});
        p.push_back({2.0 * i + 0.5, 1, 0});
    }
    p.push_back({0, 1, 0});
    p.push_back({0, 0, 0});
    return p;
}

}  // namespace

TEST(PolygonTriangulation, ConvexAndStarShapedFacesAreFans) {
    expect_exact_cover(circle(7), "heptagon");
    expect_exact_cover(circle(1000), "1000-gon");
    // The disc with a thin wedge cut out, from its centre (the reported face): reflex at the
    // first corner, star-shaped from it.
    std::vector<Vec3> pacman{{0, 0, 0}};
    for (const Vec3& v : circle(20000)) pacman.push_back(v);
    expect_exact_cover(pacman, "wedge-cut disc");
}

TEST(PolygonTriangulation, OtherFacesAreCutByEars) {
    expect_exact_cover(comb(3), "comb of 3");
    expect_exact_cover(comb(200), "comb of 200");
    // The same in another plane and turned the other way round.
    std::vector<Vec3> p = comb(5);
    std::vector<Vec3> q;
    for (auto it = p.rbegin(); it != p.rend(); ++it) q.push_back({it->x, 0.3 * it->x + 2, it->y});
    std::string why;
    const auto t = triangulate_polygon(q, &why);
    ASSERT_TRUE(t) << why;
    EXPECT_EQ(t->size(), q.size() - 2);
}

TEST(PolygonTriangulation, FacesThatCannotBeCutSayWhy) {
    std::string why;
    const auto flat = triangulate_polygon({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}}, &why);
    ASSERT_TRUE(flat) << "a face with no area is skipped, not an error";
    EXPECT_TRUE(flat->empty());
    // Ear clipping is bounded: a large comb is refused, naming the limit.
    EXPECT_FALSE(triangulate_polygon(comb(kMaxEarClippedCorners / 4 + 1), &why));
    EXPECT_NE(why.find("split it into smaller faces"), std::string::npos) << why;
}

TEST(PolygonTriangulation, ObjTextKeepsTrianglesAndQuadsAndCutsLargerFaces) {
    const std::string obj = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 1.5 0\nf 1 2 3\nf 1 2 3 4\nf -5/1/1 -4//2 -3 -1 -2\n";
    const std::string out = with_polygons_triangulated(obj, "x.obj");
    EXPECT_NE(out.find("f 1 2 3\nf 1 2 3 4\n"), std::string::npos) << out;
    EXPECT_NE(out.find("f -5/1/1 -4//2 -3\nf -5/1/1 -3 -1\nf -5/1/1 -1 -2\n"), std::string::npos) << out;
    try {
        with_polygons_triangulated("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4 9\n", "x.obj");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("x.obj:5"), std::string::npos) << e.what();
    }
}
