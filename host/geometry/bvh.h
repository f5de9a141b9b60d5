// A bounding volume hierarchy over triangles, built on the host with the surface area heuristic
// (binned, 16 bins per axis, Wald 2007) and flattened into the kernel's layout (StBvhNode).
#pragma once

#include <array>
#include <vector>

#include "shared/layout.h"
#include "util/vec3.h"

namespace spectrace {

struct BvhInput {
    std::vector<std::array<Vec3, 3>> triangles;
};

struct Bvh {
    std::vector<StBvhNode> nodes;   // node 0 is the root; children of an interior node are adjacent
    std::vector<int> order;         // triangle index of each leaf slot, leaf by leaf
    int depth = 0;
};

// Leaves hold at most `max_leaf` triangles, except at level `max_depth` (the root is level 1),
// which keeps whatever is left in one leaf: the kernels' traversal stack holds ST_BVH_STACK levels.
Bvh build_bvh(const BvhInput& input, int max_leaf = 4, int max_depth = ST_BVH_STACK);

}  // namespace spectrace
