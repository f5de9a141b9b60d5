#include "geometry/polygon_triangulation.h"

#include <cmath>

#include <fmt/format.h>

namespace spectrace {

namespace {

struct Point2 {
    double x, y;
};

double turn(Point2 a, Point2 b, Point2 c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); }

// Newell's normal: the polygon's area vector, whatever its shape.
Vec3 newell_normal(const std::vector<Vec3>& p) {
    Vec3 n{0, 0, 0};
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec3 a = p[i], b = p[(i + 1) % p.size()];
        n = n + Vec3{(a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y)};
    }
    return n;
}

// The corners projected on the plane of the largest component of the normal, turned so that the
// polygon runs counter-clockwise there.
std::vector<Point2> projected(const std::vector<Vec3>& p, Vec3 n) {
    const double ax = std::fabs(n.x), ay = std::fabs(n.y), az = std::fabs(n.z);
    const int drop = ax >= ay && ax >= az ? 0 : ay >= az ? 1 : 2;
    const double sign = (drop == 0 ? n.x : drop == 1 ? n.y : n.z) > 0 ? 1 : -1;
    std::vector<Point2> q;
    q.reserve(p.size());
    for (const Vec3& v : p) {
        if (drop == 0) q.push_back({v.y, sign * v.z});
        else if (drop == 1) q.push_back({v.z, sign * v.x});
        else q.push_back({v.x, sign * v.y});
    }
    return q;
}

bool inside_triangle(Point2 p, Point2 a, Point2 b, Point2 c) {
    return turn(a, b, p) >= 0 && turn(b, c, p) >= 0 && turn(c, a, p) >= 0;
}

std::vector<std::array<int, 3>> fan(int n) {
    std::vector<std::array<int, 3>> t;
    for (int i = 1; i + 1 < n; ++i) t.push_back({0, i, i + 1});
    return t;
}

// Every fan triangle turns the polygon's way: the rays from corner 0 sweep monotonically, so the
// triangles are disjoint sectors whose areas add up to the polygon's.
bool fan_covers(const std::vector<Point2>& q) {
    for (std::size_t i = 1; i + 1 < q.size(); ++i)
        if (!(turn(q[0], q[i], q[i + 1]) > 0)) return false;
    return true;
}

std::optional<std::vector<std::array<int, 3>>> ear_clip(const std::vector<Point2>& q, std::string* why_not) {
    const int n = static_cast<int>(q.size());
    std::vector<int> prev(n), next(n);
    for (int i = 0; i < n; ++i) prev[i] = (i + n - 1) % n, next[i] = (i + 1) % n;
    const auto reflex = [&](int i) { return turn(q[prev[i]], q[i], q[next[i]]) <= 0; };
    const auto is_ear = [&](int i) {
        if (reflex(i)) return false;
        const Point2 a = q[prev[i]], b = q[i], c = q[next[i]];
        for (int j = next[next[i]]; j != prev[i]; j = next[j])
            if (reflex(j) && inside_triangle(q[j], a, b, c)) return false;
        return true;
    };
    std::vector<std::array<int, 3>> t;
    int left = n, i = 0, since_cut = 0;
    while (left > 3) {
        if (is_ear(i)) {
            t.push_back({prev[i], i, next[i]});
            next[prev[i]] = next[i], prev[next[i]] = prev[i];
            i = prev[i];
            --left, since_cut = 0;
        } else {
            i = next[i];
            if (++since_cut > left) {
                if (why_not) *why_not = "it is not a simple polygon (its edges cross): no ear can be cut";
                return std::nullopt;
            }
        }
    }
    t.push_back({prev[i], i, next[i]});
    return t;
}

}  // namespace

std::optional<std::vector<std::array<int, 3>>> triangulate_polygon(const std::vector<Vec3>& corners, std::string* why_not) {
    const int n = static_cast<int>(corners.size());
    if (n == 3) return std::vector<std::array<int, 3>>{{0, 1, 2}};
    if (n == 4) {
        const Vec3 d02 = corners[2] - corners[0], d13 = corners[3] - corners[1];
        if (dot(d02, d02) < dot(d13, d13)) return std::vector<std::array<int, 3>>{{0, 1, 2}, {0, 2, 3}};
        return std::vector<std::array<int, 3>>{{0, 1, 3}, {1, 2, 3}};
    }
    const Vec3 normal = newell_normal(corners);
    if (!(length(normal) > 0)) return std::vector<std::array<int, 3>>{};  // nothing to draw
    const std::vector<Point2> q = projected(corners, normal);
    if (fan_covers(q)) return fan(n);
    if (n > kMaxEarClippedCorners) {
        if (why_not)
            *why_not = fmt::format("it has {} corners and is neither convex nor star-shaped from its first corner; "
                                   "spectrace cuts such polygons up to {} corners (split it into smaller faces)",
                                   n, kMaxEarClippedCorners);
        return std::nullopt;
    }
    return ear_clip(q, why_not);
}

}  // namespace spectrace
