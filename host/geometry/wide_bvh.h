// The kernels' mesh tree: the binary SAH tree (geometry/bvh.h) collapsed to ST_BVH_WIDTH children
// a node, its leaves' triangles stored as blocks of up to ST_BVH_WIDTH (StWideNode and
// StTriangleBlock, kernels/shared/layout.h), so that one ray meets eight boxes or eight triangles
// in one vector test (kernels/width/mesh.cl).
#pragma once

#include <vector>

#include "geometry/bvh.h"
#include "shared/layout.h"

namespace spectrace {

struct WideBvh {
    std::vector<StWideNode> nodes;  // node 0 is the root
    std::vector<StTriangleBlock> blocks;
    int stack_need = 0;             // the most traversal stack entries any path needs
};

// `triangles`: the kernels' triangle buffer, in the order of bvh.order (leaf by leaf). A subtree
// of at most ST_BVH_WIDTH triangles becomes one leaf block. Children are opened largest box first
// while a node has room and while the traversal stack (`stack` entries) still holds every path.
WideBvh collapse_bvh(const Bvh& bvh, const std::vector<StTriangle>& triangles, int stack = ST_BVH_STACK);

}  // namespace spectrace
