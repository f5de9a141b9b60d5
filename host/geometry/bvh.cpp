#include "geometry/bvh.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace spectrace {

namespace {

struct Box {
    Vec3 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
            std::numeric_limits<double>::infinity()};
    Vec3 hi{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
            -std::numeric_limits<double>::infinity()};
    void grow(Vec3 p) {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    void grow(const Box& b) {
        if (b.lo.x > b.hi.x) return;
        grow(b.lo);
        grow(b.hi);
    }
    double area() const {
        if (lo.x > hi.x) return 0;
        const Vec3 d = hi - lo;
        return 2 * (d.x * d.y + d.y * d.z + d.z * d.x);
    }
};

double axis(Vec3 v, int a) { return a == 0 ? v.x : (a == 1 ? v.y : v.z); }

struct Builder {
    std::vector<Box> boxes;
    std::vector<Vec3> centres;
    std::vector<int> index;
    std::vector<BvhNode> nodes;
    int max_leaf;
    int max_depth;
    int depth = 0;

    void store(BvhNode& n, const Box& b) {
        // Round the bounds outwards so float32 boxes still contain the double-precision ones.
        const Vec3 lo = b.lo, hi = b.hi;
        n.lo[0] = std::nextafter(static_cast<float>(lo.x), -INFINITY);
        n.lo[1] = std::nextafter(static_cast<float>(lo.y), -INFINITY);
        n.lo[2] = std::nextafter(static_cast<float>(lo.z), -INFINITY);
        n.hi[0] = std::nextafter(static_cast<float>(hi.x), INFINITY);
        n.hi[1] = std::nextafter(static_cast<float>(hi.y), INFINITY);
        n.hi[2] = std::nextafter(static_cast<float>(hi.z), INFINITY);
    }

    void build(int node, int first, int count, int level) {
        depth = std::max(depth, level);
        Box bounds, cbounds;
        for (int i = first; i < first + count; ++i) {
            bounds.grow(boxes[static_cast<std::size_t>(index[static_cast<std::size_t>(i)])]);
            cbounds.grow(centres[static_cast<std::size_t>(index[static_cast<std::size_t>(i)])]);
        }
        store(nodes[static_cast<std::size_t>(node)], bounds);
        auto make_leaf = [&] {
            nodes[static_cast<std::size_t>(node)].left_first = static_cast<std::uint32_t>(first);
            nodes[static_cast<std::size_t>(node)].count = static_cast<std::uint32_t>(count);
        };
        // The depth limit bounds the traversal stack (geometry/wide_bvh.cpp).
        if (count <= max_leaf || level >= max_depth) return make_leaf();

        constexpr int kBins = 16;
        double best_cost = std::numeric_limits<double>::infinity();
        int best_axis = -1, best_split = 0;
        for (int a = 0; a < 3; ++a) {
            const double lo = axis(cbounds.lo, a), hi = axis(cbounds.hi, a);
            if (!(hi > lo)) continue;
            Box bin_box[kBins];
            int bin_count[kBins] = {};
            const double k = kBins / (hi - lo);
            for (int i = first; i < first + count; ++i) {
                const int t = index[static_cast<std::size_t>(i)];
                const int b = std::min(kBins - 1, static_cast<int>((axis(centres[static_cast<std::size_t>(t)], a) - lo) * k));
                bin_box[b].grow(boxes[static_cast<std::size_t>(t)]);
                ++bin_count[b];
            }
            double right_area[kBins];
            int right_count[kBins];
            Box acc;
            int n = 0;
            for (int b = kBins - 1; b > 0; --b) {
                acc.grow(bin_box[b]);
                n += bin_count[b];
                right_area[b] = acc.area();
                right_count[b] = n;
            }
            acc = Box{};
            n = 0;
            for (int b = 0; b < kBins - 1; ++b) {
                acc.grow(bin_box[b]);
                n += bin_count[b];
                const double cost = acc.area() * n + right_area[b + 1] * right_count[b + 1];
                if (n > 0 && right_count[b + 1] > 0 && cost < best_cost) {
                    best_cost = cost;
                    best_axis = a;
                    best_split = b;
                }
            }
        }
        // Leaf when splitting does not pay (SAH with traversal cost 1, intersection cost 1).
        if (best_axis < 0 || (count <= 2 * max_leaf && best_cost / bounds.area() >= count)) return make_leaf();

        const double lo = axis(cbounds.lo, best_axis), k = kBins / (axis(cbounds.hi, best_axis) - lo);
        auto* begin = index.data() + first;
        auto* mid = std::partition(begin, begin + count, [&](int t) {
            return std::min(kBins - 1, static_cast<int>((axis(centres[static_cast<std::size_t>(t)], best_axis) - lo) * k)) <= best_split;
        });
        const int left_count = static_cast<int>(mid - begin);
        const int left = static_cast<int>(nodes.size());
        nodes.emplace_back();
        nodes.emplace_back();
        nodes[static_cast<std::size_t>(node)].left_first = static_cast<std::uint32_t>(left);
        nodes[static_cast<std::size_t>(node)].count = 0;
        build(left, first, left_count, level + 1);
        build(left + 1, first + left_count, count - left_count, level + 1);
    }
};

}  // namespace

Bvh build_bvh(const BvhInput& input, int max_leaf, int max_depth) {
    Builder b;
    b.max_leaf = max_leaf;
    b.max_depth = max_depth;
    const std::size_t n = input.triangles.size();
    b.boxes.resize(n);
    b.centres.resize(n);
    b.index.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        for (const Vec3& v : input.triangles[i]) b.boxes[i].grow(v);
        b.centres[i] = (b.boxes[i].lo + b.boxes[i].hi) * 0.5;
        b.index[i] = static_cast<int>(i);
    }
    Bvh out;
    if (n == 0) return out;
    b.nodes.reserve(2 * n);
    b.nodes.emplace_back();
    b.build(0, 0, static_cast<int>(n), 1);
    out.nodes = std::move(b.nodes);
    out.order = std::move(b.index);
    out.depth = b.depth;
    return out;
}

}  // namespace spectrace
