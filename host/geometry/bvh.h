// A bounding volume hierarchy over triangles, built on the host with the surface area heuristic
// (binned, 16 bins per axis, Wald 2007). The kernels get it collapsed to 8 children a node
// (geometry/wide_bvh.h).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "util/vec3.h"

namespace spectrace {

struct BvhInput {
    std::vector<std::array<Vec3, 3>> triangles;
};

// A node of the binary tree. Interior (count == 0): children are nodes left_first and
// left_first + 1. Leaf: slots [left_first, left_first + count) of Bvh::order. Bounds are
// rounded outwards to float.
struct BvhNode {
    float lo[3];
    std::uint32_t left_first;
    float hi[3];
    std::uint32_t count;
};

// The binary tree's depth limit: the wide tree collapsed from it then fits the kernels' stack.
constexpr int kBvhMaxDepth = 64;

struct Bvh {
    std::vector<BvhNode> nodes;   // node 0 is the root; children of an interior node are adjacent
    std::vector<int> order;         // triangle index of each leaf slot, leaf by leaf
    int depth = 0;
};

// Leaves hold at most `max_leaf` triangles, except at level `max_depth` (the root is level 1),
// which keeps whatever is left in one leaf.
Bvh build_bvh(const BvhInput& input, int max_leaf = 4, int max_depth = kBvhMaxDepth);

}  // namespace spectrace
