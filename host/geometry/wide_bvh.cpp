#include "geometry/wide_bvh.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace spectrace {

namespace {

constexpr std::uint32_t kLeafTriangles = 8;

struct Collapser {
    const Bvh& bvh;
    const std::vector<StTriangle>& triangles;
    std::vector<std::uint32_t> first, size;  // per binary node: its subtree's first slot and triangles
    std::vector<int> height;                  // interior levels below a node when it stays binary
    WideBvh out;

    const BvhNode& node(int n) const { return bvh.nodes[static_cast<std::size_t>(n)]; }
    bool becomes_leaf(int n) const { return node(n).count > 0 || size[static_cast<std::size_t>(n)] <= kLeafTriangles; }

    void measure(int n) {
        const BvhNode& b = node(n);
        const auto i = static_cast<std::size_t>(n);
        if (b.count > 0) {
            first[i] = b.left_first;
            size[i] = b.count;
            return;
        }
        const int l = static_cast<int>(b.left_first);
        measure(l);
        measure(l + 1);
        first[i] = first[static_cast<std::size_t>(l)];
        size[i] = size[static_cast<std::size_t>(l)] + size[static_cast<std::size_t>(l) + 1];
        if (!becomes_leaf(n)) height[i] = 1 + std::max(height[static_cast<std::size_t>(l)], height[static_cast<std::size_t>(l) + 1]);
    }

    double area(int n) const {
        const BvhNode& b = node(n);
        const double dx = double(b.hi[0]) - b.lo[0], dy = double(b.hi[1]) - b.lo[1], dz = double(b.hi[2]) - b.lo[2];
        return dx * dy + dy * dz + dz * dx;
    }

    // Blocks of binary node n's triangles; the leaf's reference.
    std::uint32_t leaf(int n) {
        const auto block = static_cast<std::uint32_t>(out.blocks.size());
        const std::uint32_t begin = first[static_cast<std::size_t>(n)], end = begin + size[static_cast<std::size_t>(n)];
        for (std::uint32_t k = begin; k < end; k += ST_BVH_WIDTH) {
            StTriangleBlock b{};
            b.first = k;
            b.count = std::min<std::uint32_t>(ST_BVH_WIDTH, end - k);
            b.more = k + ST_BVH_WIDTH < end ? 1u : 0u;
            for (std::uint32_t j = 0; j < b.count; ++j) {
                const StTriangle& t = triangles[k + j];
                for (int a = 0; a < 3; ++a) {
                    b.v[a][j] = t.v0[a];
                    b.v[3 + a][j] = t.v1[a];
                    b.v[6 + a][j] = t.v2[a];
                }
            }
            out.blocks.push_back(b);
        }
        return ST_BVH_LEAF | block;
    }

    // A wide node over binary node n's children and, while it has room and the stack allows,
    // their children, largest box first. `budget`: stack entries the subtree may add. Returns the
    // node's index; *need: the entries its traversal adds at most.
    std::uint32_t wide(const std::vector<int>& start, int budget, int* need) {
        std::vector<int> kids = start;
        auto tallest = [&](const std::vector<int>& set) {
            int h = 0;
            for (int k : set)
                if (!becomes_leaf(k)) h = std::max(h, height[static_cast<std::size_t>(k)]);
            return h;
        };
        while (kids.size() < ST_BVH_WIDTH) {
            int best = -1;
            for (std::size_t i = 0; i < kids.size(); ++i)
                if (!becomes_leaf(kids[i]) && (best < 0 || area(kids[i]) > area(kids[static_cast<std::size_t>(best)])))
                    best = static_cast<int>(i);
            if (best < 0) break;
            std::vector<int> opened = kids;
            const int l = static_cast<int>(node(kids[static_cast<std::size_t>(best)]).left_first);
            opened[static_cast<std::size_t>(best)] = l;
            opened.push_back(l + 1);
            // Each child must still be traversable with two children a node below it.
            if (budget - static_cast<int>(opened.size() - 1) < tallest(opened)) break;
            kids = opened;
        }
        const auto index = static_cast<std::uint32_t>(out.nodes.size());
        out.nodes.emplace_back();
        StWideNode w{};
        const int rest = budget - static_cast<int>(kids.size() - 1);
        int deepest = 0;
        for (int i = 0; i < ST_BVH_WIDTH; ++i) {
            if (i >= static_cast<int>(kids.size())) {
                for (int a = 0; a < 3; ++a) w.lo[a][i] = w.hi[a][i] = INFINITY;  // entered by no ray
                w.child[i] = ST_BVH_EMPTY;
                continue;
            }
            const int k = kids[static_cast<std::size_t>(i)];
            for (int a = 0; a < 3; ++a) {
                w.lo[a][i] = node(k).lo[a];
                w.hi[a][i] = node(k).hi[a];
            }
            int below = 0;
            w.child[i] = becomes_leaf(k) ? leaf(k) : wide({static_cast<int>(node(k).left_first), static_cast<int>(node(k).left_first) + 1}, rest, &below);
            deepest = std::max(deepest, below);
        }
        w.count = static_cast<std::uint32_t>(kids.size());
        out.nodes[index] = w;
        *need = static_cast<int>(kids.size() - 1) + deepest;
        return index;
    }
};

}  // namespace

WideBvh collapse_bvh(const Bvh& bvh, const std::vector<StTriangle>& triangles, int stack) {
    if (bvh.nodes.empty()) return {};
    const std::size_t n = bvh.nodes.size();
    Collapser c{bvh, triangles, std::vector<std::uint32_t>(n), std::vector<std::uint32_t>(n), std::vector<int>(n, 0), {}};
    c.measure(0);
    if (c.height[0] > stack - 1)
        throw std::runtime_error("BVH deeper than the kernels' traversal stack");  // build_bvh's depth limit prevents it
    // The root is a wide node even when the whole mesh is one leaf: traversal starts at node 0.
    const std::vector<int> start = c.becomes_leaf(0) ? std::vector<int>{0}
                                                     : std::vector<int>{static_cast<int>(bvh.nodes[0].left_first),
                                                                        static_cast<int>(bvh.nodes[0].left_first) + 1};
    int need = 0;
    c.wide(start, stack - 1, &need);
    c.out.stack_need = 1 + need;
    return std::move(c.out);
}

}  // namespace spectrace
