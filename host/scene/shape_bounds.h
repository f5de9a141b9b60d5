// Where a shape can be, for the host's decisions about which light reaches what: a bounding
// sphere for the bounded shapes, the half-space test for planes, and the one question asked of
// them so far: can a spot light's cone meet the shape?
#pragma once

#include <optional>
#include <vector>

#include "scene/scene.h"

namespace spectrace {

struct BoundingSphere {
    Vec3 centre;
    double radius = 0;
};

// About the points' centroid (not the smallest sphere, but tight enough for a convex shape and
// the same on every platform).
BoundingSphere bounding_sphere(const std::vector<Vec3>& points);

// A sphere around the shape; none for a plane (unbounded).
std::optional<BoundingSphere> bounding_sphere(const Shape& shape);

// Whether some direction in the light's emission (its cone, or every direction for a point
// light) meets the shape, ignoring everything in between: false only where no ray from the
// light can reach the shape at all.
bool light_can_reach(const PointLight& light, const Shape& shape);

// Whether some camera ray may meet the shape: its bounding sphere is not wholly outside the view
// frustum (ignoring everything in between; always true for a plane). A camera path's first bend
// happens at a shape the camera sees, since straight passes through sheets do not bend it.
bool camera_may_see(const Scene& scene, const Shape& shape);

// Where the light tracer's particles from the environment map go (kernels/light.cl): each crosses
// a disk across its direction through `target`'s centre, of its radius, and starts `start` out
// from that centre, past every bounded shape (a plane in the way still blocks it). `light`
// aims at every bounded shape; `hybrid`'s light part owns only the map's light that meets a
// mirror or dielectric first, so it aims at those. None without a map, for the other
// integrators, and where there is nothing to aim at.
struct EnvironmentParticles {
    BoundingSphere target;
    double start = 0;
};
std::optional<EnvironmentParticles> environment_particles(const Scene& scene);

}  // namespace spectrace
