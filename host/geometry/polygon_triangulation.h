// Triangulating one polygon face of an OBJ file. tinyobjloader's own ear clipping is quadratic
// (a 100,000-corner face took 26 s), so spectrace triangulates polygons itself: in linear time
// wherever a fan from the first corner covers the polygon (every convex polygon, and any polygon
// star-shaped from that corner), by ear clipping otherwise (up to kMaxEarClippedCorners).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "util/vec3.h"

namespace spectrace {

// Ear clipping tests each candidate ear against the polygon's reflex corners: quadratic at worst.
constexpr int kMaxEarClippedCorners = 5000;

// Triangles as indices into `corners` (a simple planar polygon, in order), turning the polygon's
// way; none for a polygon with no area (skipped, as degenerate triangles are). A quadrilateral is
// split along its shorter diagonal (as tinyobjloader does). Nothing, and *why_not says why, for a
// polygon that needs ear clipping and has more than kMaxEarClippedCorners corners, or one where
// no ear can be cut (its edges cross; a crossing
// polygon whose ears can be cut is cut as if it were simple, as OBJ readers do).
std::optional<std::vector<std::array<int, 3>>> triangulate_polygon(const std::vector<Vec3>& corners, std::string* why_not);

}  // namespace spectrace
