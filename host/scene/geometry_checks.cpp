#include "scene/geometry_checks.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace spectrace {

namespace {

double magnitude(Vec3 v) { return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}); }

// The largest coordinate or size of a shape, and its positive sizes' smallest.
double largest(const Shape& s) {
    double m = 0;
    switch (s.kind) {
    case ShapeKind::Sphere: m = std::max(magnitude(s.centre), s.radius); break;
    case ShapeKind::Plane: m = magnitude(s.point); break;
    case ShapeKind::Rectangle: m = std::max({magnitude(s.point), magnitude(s.edge_u), magnitude(s.edge_v)}); break;
    case ShapeKind::Convex:
        for (const Vec3& v : s.convex.mesh.positions) m = std::max(m, magnitude(v));
        break;
    case ShapeKind::Mesh:
        for (const Vec3& v : s.mesh.positions) m = std::max(m, magnitude(v));
        break;
    }
    return m;
}

// Apart by less than float32 can tell (the kernels' geometry is float32): 2^-20 of the scale, a
// few float ulps (spheres one double ulp apart, or one float ulp, are the same surface there).
bool near(double a, double b, double scale) { return std::abs(a - b) <= 0x1p-20 * std::max(1.0, scale); }
bool near(Vec3 a, Vec3 b, double scale) { return near(a.x, b.x, scale) && near(a.y, b.y, scale) && near(a.z, b.z, scale); }

// The same surface, whatever the order of its faces or the sign of a plane's normal.
bool same_surface(const Shape& a, const Shape& b) {
    if (a.kind != b.kind) return false;
    const double k = std::max(largest(a), largest(b));
    switch (a.kind) {
    case ShapeKind::Sphere: return near(a.centre, b.centre, k) && near(a.radius, b.radius, k);
    case ShapeKind::Plane:
        return (near(a.normal, b.normal, 1) || near(a.normal, b.normal * -1.0, 1)) &&
               near(dot(a.normal, b.point - a.point), 0.0, k);
    case ShapeKind::Rectangle:
        return near(a.point, b.point, k) && near(a.edge_u, b.edge_u, k) && near(a.edge_v, b.edge_v, k);
    case ShapeKind::Convex: {
        if (a.convex.planes.size() != b.convex.planes.size()) return false;
        for (const auto& p : a.convex.planes) {
            const bool found = std::any_of(b.convex.planes.begin(), b.convex.planes.end(), [&](const auto& q) {
                return near(p[0], q[0], 1) && near(p[1], q[1], 1) && near(p[2], q[2], 1) && near(p[3], q[3], k);
            });
            if (!found) return false;
        }
        return true;
    }
    case ShapeKind::Mesh: return false;  // meshes are compared by nobody: too costly, and rare
    }
    return false;
}

// Whether point p lies in the convex polyhedron (its boundary included, within float32's reach).
bool inside(const ConvexPolyhedron& c, Vec3 p, double scale) {
    return std::all_of(c.planes.begin(), c.planes.end(), [&](const auto& q) {
        return q[0] * p.x + q[1] * p.y + q[2] * p.z - q[3] <= 0x1p-20 * std::max(1.0, scale);
    });
}

// Two convex polyhedra that share part of a face: a face plane of one is a face plane of the other
// turned round, and a vertex on it of one lies in the other (two glass boxes side by side).
bool share_a_face(const Shape& a, const Shape& b) {
    if (a.kind != ShapeKind::Convex || b.kind != ShapeKind::Convex) return false;
    const double k = std::max(largest(a), largest(b));
    for (const auto& p : a.convex.planes)
        for (const auto& q : b.convex.planes) {
            if (!(near(p[0], -q[0], 1) && near(p[1], -q[1], 1) && near(p[2], -q[2], 1) && near(p[3], -q[3], k))) continue;
            auto on_plane = [&](Vec3 v) { return near(p[0] * v.x + p[1] * v.y + p[2] * v.z, p[3], k); };
            for (const Vec3& v : a.convex.mesh.positions)
                if (on_plane(v) && inside(b.convex, v, k)) return true;
            for (const Vec3& v : b.convex.mesh.positions)
                if (on_plane(v) && inside(a.convex, v, k)) return true;
        }
    return false;
}

// The first pair of triangles of a mesh with the same three corners (as float32 sees them), or -1.
std::array<long, 2> duplicate_triangles(const TriangleMesh& m) {
    std::vector<std::pair<std::array<float, 9>, long>> keys;
    keys.reserve(m.triangles.size());
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
        std::array<std::array<float, 3>, 3> corners;
        for (int k = 0; k < 3; ++k) {
            const Vec3 v = m.positions[static_cast<std::size_t>(m.triangles[t][static_cast<std::size_t>(k)])];
            corners[static_cast<std::size_t>(k)] = {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)};
        }
        std::sort(corners.begin(), corners.end());
        std::array<float, 9> key;
        for (int k = 0; k < 9; ++k) key[static_cast<std::size_t>(k)] = corners[static_cast<std::size_t>(k / 3)][static_cast<std::size_t>(k % 3)];
        keys.push_back({key, static_cast<long>(t)});
    }
    std::sort(keys.begin(), keys.end());
    for (std::size_t i = 1; i < keys.size(); ++i)
        if (keys[i].first == keys[i - 1].first) return {std::min(keys[i - 1].second, keys[i].second), std::max(keys[i - 1].second, keys[i].second)};
    return {-1, -1};
}

// Distance from p to the sphere's surface.
double distance_to_surface(const Shape& s, Vec3 p) { return std::abs(length(p - s.centre) - s.radius); }

}  // namespace

void check_geometry(Scene& scene, const JsonReader& shapes) {
    for (std::size_t i = 0; i < scene.shapes.size(); ++i) {
        const Shape& s = scene.shapes[i];
        const double m = largest(s);
        if (!(m <= kMaxSceneMagnitude))
            shapes.at(i).fail(fmt::format("coordinates and sizes of at most {:g} in magnitude (float32 geometry: their "
                                          "squares overflow beyond about 1e19); this shape reaches {:g}",
                                          kMaxSceneMagnitude, m));
        if (s.kind == ShapeKind::Sphere) {
            const double d = distance_to_surface(s, scene.camera.position);
            if (s.radius > kMaxSphereRadiusOverDistance * d)
                scene.warnings.push_back(fmt::format(
                    "{}: {}: a sphere of radius {:g} whose surface is {:g} from the camera: float32 intersection "
                    "loses a surface more than {:g} times farther from its centre than from the camera; use a plane",
                    scene.source, shapes.at(i).path(), s.radius, d, kMaxSphereRadiusOverDistance));
        }
        if (!scene.materials[static_cast<std::size_t>(s.material)].is<DielectricMaterial>()) continue;
        const char* one_surface = "(model a shared interface as one surface whose material names both media: \"inside\" and "
                                  "\"outside\")";
        for (std::size_t j = 0; j < i; ++j) {
            if (!scene.materials[static_cast<std::size_t>(scene.shapes[j].material)].is<DielectricMaterial>()) continue;
            if (same_surface(s, scene.shapes[j]))
                shapes.at(i).fail(fmt::format("a dielectric surface apart from every other; it coincides with /shapes/{} {}", j,
                                              one_surface));
            if (share_a_face(s, scene.shapes[j]))
                shapes.at(i).fail(fmt::format("a dielectric surface apart from every other; it shares a face with /shapes/{} {}",
                                              j, one_surface));
        }
        if (s.kind == ShapeKind::Mesh)
            if (const auto d = duplicate_triangles(s.mesh); d[0] >= 0)
                shapes.at(i).fail(fmt::format("a dielectric mesh whose triangles are apart; triangles {} and {} are the same "
                                              "surface", d[0], d[1]));
    }
}

}  // namespace spectrace
