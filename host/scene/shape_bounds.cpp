#include "scene/shape_bounds.h"

#include <algorithm>
#include <cmath>

#include "scene/camera_frame.h"

namespace spectrace {

BoundingSphere bounding_sphere(const std::vector<Vec3>& points) {
    BoundingSphere b;
    b.centre = Vec3{0, 0, 0};
    if (points.empty()) return b;
    for (const Vec3& v : points) b.centre = b.centre + v * (1.0 / static_cast<double>(points.size()));
    for (const Vec3& v : points) b.radius = std::max(b.radius, length(v - b.centre));
    return b;
}

std::optional<BoundingSphere> bounding_sphere(const Shape& s) {
    switch (s.kind) {
    case ShapeKind::Sphere: return BoundingSphere{s.centre, s.radius};
    case ShapeKind::Plane: return std::nullopt;
    case ShapeKind::Rectangle:
        return bounding_sphere({s.point, s.point + s.edge_u, s.point + s.edge_v, s.point + s.edge_u + s.edge_v});
    case ShapeKind::Convex: return bounding_sphere(s.convex.mesh.positions);
    case ShapeKind::Mesh: return bounding_sphere(s.mesh.positions);
    }
    return std::nullopt;
}

namespace {

// A sphere around spheres: about their bounding box's centre.
BoundingSphere enclosing(const std::vector<BoundingSphere>& spheres) {
    Vec3 lo = spheres[0].centre, hi = lo;
    for (const auto& s : spheres) {
        const Vec3 r{s.radius, s.radius, s.radius};
        const Vec3 a = s.centre - r, c = s.centre + r;
        lo = {std::min(lo.x, a.x), std::min(lo.y, a.y), std::min(lo.z, a.z)};
        hi = {std::max(hi.x, c.x), std::max(hi.y, c.y), std::max(hi.z, c.z)};
    }
    BoundingSphere b{(lo + hi) * 0.5, 0};
    for (const auto& s : spheres) b.radius = std::max(b.radius, length(s.centre - b.centre) + s.radius);
    return b;
}

}  // namespace

std::optional<EnvironmentParticles> environment_particles(const Scene& scene) {
    const Integrator i = scene.render.integrator;
    if (!scene.environment || !scene.background || scene.background->is_zero() || (i != Integrator::Light && !splits_path_space(i)))
        return std::nullopt;
    std::vector<BoundingSphere> all, aimed;
    for (const Shape& s : scene.shapes) {
        const auto b = bounding_sphere(s);
        if (!b) continue;
        all.push_back(*b);
        const Material& m = scene.materials[static_cast<std::size_t>(s.material)];
        if (i == Integrator::Light || m.is<MirrorMaterial>() || m.is<DielectricMaterial>()) aimed.push_back(*b);
    }
    if (aimed.empty()) return std::nullopt;
    EnvironmentParticles p{enclosing(aimed), 0};
    const BoundingSphere everything = enclosing(all);
    // Past every bounded shape, with room for rounding.
    p.start = 1.01 * (length(everything.centre - p.target.centre) + everything.radius) + 1e-6 * (1 + length(p.target.centre));
    return p;
}

bool light_can_reach(const PointLight& light, const Shape& shape) {
    if (light.cos_outer < -1) return true;  // a point light shines everywhere
    const double cone = std::acos(std::clamp(light.cos_outer, -1.0, 1.0));
    const Vec3 axis = normalize(light.direction);
    // A small allowance keeps shapes exactly on the cone's edge (and float-rounded bounds) in.
    constexpr double kSlack = 1e-6;
    const auto sphere = bounding_sphere(shape);
    if (!sphere) {
        // A plane: the rays that reach it are those heading to its side away from the light, a
        // hemisphere of directions about -n' (n' the normal on the light's side); the cone meets
        // that hemisphere where its axis is within cone + 90 degrees of -n'.
        const double side = dot(light.position - shape.point, shape.normal);
        if (side == 0) return true;
        const Vec3 towards = side > 0 ? -shape.normal : shape.normal;
        return std::acos(std::clamp(dot(axis, towards), -1.0, 1.0)) < cone + M_PI / 2 + kSlack;
    }
    const Vec3 to_centre = sphere->centre - light.position;
    const double distance = length(to_centre);
    if (distance <= sphere->radius) return true;  // the light is inside the bound
    const double off_axis = std::acos(std::clamp(dot(axis, to_centre) / distance, -1.0, 1.0));
    const double half_width = std::asin(std::min(1.0, sphere->radius / distance));
    return off_axis - half_width < cone + kSlack;
}

bool camera_may_see(const Scene& scene, const Shape& shape) {
    const auto sphere = bounding_sphere(shape);
    if (!sphere) return true;
    const CameraFrame c = camera_frame(scene);
    const double tan_v = c.half_height, tan_h = c.half_width;
    const Vec3 d = sphere->centre - scene.camera.position;
    const double x = dot(d, c.right), y = dot(d, c.up), z = dot(d, c.forward), r = sphere->radius;
    if (z < -r) return false;  // wholly behind the camera
    // Outside a side plane of the frustum: the sphere's centre more than r beyond it.
    if (std::abs(x) - z * tan_h > r * std::sqrt(1 + tan_h * tan_h)) return false;
    if (std::abs(y) - z * tan_v > r * std::sqrt(1 + tan_v * tan_v)) return false;
    return true;
}

}  // namespace spectrace
