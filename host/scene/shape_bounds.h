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

}  // namespace spectrace
