// The 8-wide BVH (geometry/wide_bvh.h, kernels/width/mesh.cl): the collapsed tree holds every
// triangle once, in boxes that contain it, within the traversal stack; and its traversal, at both
// ray widths, finds exactly what a search of every leaf block finds (the same arithmetic, so the
// same float distances), with the shadow-ray test stopping at the first blocker.
#include <gtest/gtest.h>

#include <functional>
#include <random>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "geometry/bvh.h"
#include "geometry/wide_bvh.h"
#include "probe_scene.h"
#include "scene/scene_loader.h"
#include "test_support.h"

using namespace spectrace;

namespace {

// A soup of `n` triangles of sizes from 0.01 to 1 scattered over [-2, 2]^3.
std::vector<std::array<Vec3, 3>> soup(int n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-2, 2), unit(-1, 1), size(-2, 0);
    std::vector<std::array<Vec3, 3>> tris;
    for (int i = 0; i < n; ++i) {
        const Vec3 c{u(rng), u(rng), u(rng)};
        const double s = std::pow(10.0, size(rng)) * 0.5;
        tris.push_back({c + Vec3{unit(rng), unit(rng), unit(rng)} * s, c + Vec3{unit(rng), unit(rng), unit(rng)} * s,
                        c + Vec3{unit(rng), unit(rng), unit(rng)} * s});
    }
    return tris;
}

std::vector<StTriangle> kernel_triangles(const std::vector<std::array<Vec3, 3>>& tris, const Bvh& bvh) {
    std::vector<StTriangle> out;
    for (int i : bvh.order) {
        StTriangle t{};
        const auto& v = tris[static_cast<std::size_t>(i)];
        for (int k = 0; k < 3; ++k) {
            t.v0[k] = float(k == 0 ? v[0].x : k == 1 ? v[0].y : v[0].z);
            t.v1[k] = float(k == 0 ? v[1].x : k == 1 ? v[1].y : v[1].z);
            t.v2[k] = float(k == 0 ? v[2].x : k == 1 ? v[2].y : v[2].z);
        }
        out.push_back(t);
    }
    return out;
}

// Walks the wide tree: every triangle in exactly one block, inside every box above it; returns
// the most stack entries a traversal can hold (the root, then per node its children but one).
void expect_wide_tree_sound(const WideBvh& w, const std::vector<StTriangle>& tris, int stack) {
    std::vector<int> seen(tris.size(), 0);
    std::function<int(std::uint32_t, const float*, const float*)> walk = [&](std::uint32_t node, const float* lo,
                                                                                const float* hi) -> int {
        const StWideNode& n = w.nodes.at(node);
        EXPECT_GE(n.count, 1u);
        EXPECT_LE(n.count, std::uint32_t(ST_BVH_WIDTH));
        int deepest = 0;
        for (std::uint32_t i = 0; i < ST_BVH_WIDTH; ++i) {
            if (i >= n.count) {
                EXPECT_EQ(n.child[i], ST_BVH_EMPTY);
                continue;
            }
            const float clo[3] = {n.lo[0][i], n.lo[1][i], n.lo[2][i]}, chi[3] = {n.hi[0][i], n.hi[1][i], n.hi[2][i]};
            for (int a = 0; a < 3 && lo; ++a) {
                EXPECT_GE(clo[a], lo[a]);
                EXPECT_LE(chi[a], hi[a]);
            }
            if (!(n.child[i] & ST_BVH_LEAF)) {
                deepest = std::max(deepest, walk(n.child[i], clo, chi));
                continue;
            }
            for (std::uint32_t b = n.child[i] & ~ST_BVH_LEAF;; ++b) {
                const StTriangleBlock& blk = w.blocks.at(b);
                EXPECT_GE(blk.count, 1u);
                EXPECT_LE(blk.count, std::uint32_t(ST_BVH_WIDTH));
                for (std::uint32_t k = 0; k < blk.count; ++k) {
                    const StTriangle& t = tris.at(blk.first + k);
                    ++seen[blk.first + k];
                    for (int a = 0; a < 3; ++a) {
                        EXPECT_EQ(blk.v[a][k], t.v0[a]);
                        EXPECT_EQ(blk.v[3 + a][k], t.v1[a]);
                        EXPECT_EQ(blk.v[6 + a][k], t.v2[a]);
                        for (float x : {t.v0[a], t.v1[a], t.v2[a]}) {
                            EXPECT_GE(x, clo[a]);
                            EXPECT_LE(x, chi[a]);
                        }
                    }
                }
                if (!blk.more) break;
            }
        }
        return static_cast<int>(n.count) - 1 + deepest;
    };
    const int need = 1 + walk(0, nullptr, nullptr);
    for (int s : seen) ASSERT_EQ(s, 1);
    EXPECT_EQ(need, w.stack_need);
    EXPECT_LE(need, stack);
}

}  // namespace

TEST(WideBvh, HoldsEveryTriangleOnceInsideItsBoxesWithinTheStack) {
    const auto tris = soup(5000, 4);
    BvhInput in{tris};
    const Bvh bvh = build_bvh(in);
    const auto kt = kernel_triangles(tris, bvh);
    const WideBvh w = collapse_bvh(bvh, kt);
    expect_wide_tree_sound(w, kt, ST_BVH_STACK);
    // Wide: far fewer nodes than the binary tree, blocks mostly full.
    EXPECT_LT(w.nodes.size() * 6, bvh.nodes.size());
    EXPECT_GT(double(kt.size()) / double(w.blocks.size()), 4.0);
}

TEST(WideBvh, ADeepTreeIsCollapsedToFitASmallStack) {
    // A tree cut at 8 levels, collapsed for a stack of 9 entries: nodes get fewer children where
    // eight would overflow it, and the leaves the depth limit left large span several blocks.
    BvhInput in{soup(4000, 9)};
    const Bvh bvh = build_bvh(in, 4, 8);
    const auto kt = kernel_triangles(in.triangles, bvh);
    const WideBvh w = collapse_bvh(bvh, kt, 9);
    expect_wide_tree_sound(w, kt, 9);
    bool chained = false;
    for (const StTriangleBlock& b : w.blocks) chained |= b.more != 0;
    EXPECT_TRUE(chained);
    // With the kernels' stack the same tree gets wider nodes.
    EXPECT_LT(collapse_bvh(bvh, kt).nodes.size(), w.nodes.size());
}

TEST(WideBvh, TraversalAtBothWidthsFindsWhatASearchOfEveryBlockFinds) {
    const auto tris = soup(3000, 11);
    nlohmann::json vertices = nlohmann::json::array(), indices = nlohmann::json::array();
    for (std::size_t i = 0; i < tris.size(); ++i) {
        for (const Vec3& v : tris[i]) vertices.push_back({v.x, v.y, v.z});
        indices.push_back({3 * i, 3 * i + 1, 3 * i + 2});
    }
    const Scene scene = support::scene_from_json(fmt::format(
        R"({{"camera": {{"position": [0, 0, 5], "look_at": [0, 0, 0]}}, "materials": {{"m": {{"type": "lambert"}}}},
            "shapes": [{{"type": "mesh", "material": "m", "vertices": {}, "indices": {}}}]}})",
        vertices.dump(), indices.dump()));
    support::ProbeScene probe(scene, support::centre_wavelengths(380, 780));
    // Rays from outside and inside the soup; some along the axes (a zero direction component).
    constexpr int kRays = 1024;
    std::mt19937 rng(12);
    std::uniform_real_distribution<double> u(-3, 3);
    std::vector<float> o, d;
    for (int i = 0; i < kRays; ++i) {
        Vec3 origin{u(rng), u(rng), u(rng)}, dir = Vec3{u(rng), u(rng), u(rng)} * 0.3 - origin;
        if (i % 8 == 0) dir = Vec3{0, 0, origin.z > 0 ? -1.0 : 1.0};
        support::push_ray(o, d, origin, dir);
    }
    cl::Kernel k = probe.kernel("probe_mesh_traversal");
    int a = probe.bind_scene(k);
    k.setArg(a++, probe.input(o));
    k.setArg(a++, probe.input(d));
    k.setArg(a++, static_cast<cl_uint>(probe.packed().triangle_blocks.size()));
    const cl::Buffer out = probe.output(kRays * 8);
    k.setArg(a++, out);
    const auto got = probe.run(k, kRays / 16, out, kRays * 8);
    int hits = 0, ties = 0;
    for (int i = 0; i < kRays; ++i) {
        const float* r = got.data() + 8 * i;
        // The same distance, bit for bit, from the packet, the single ray and the search.
        ASSERT_EQ(r[0], r[4]) << "ray " << i << ": packet against the search of every block";
        ASSERT_EQ(r[2], r[4]) << "ray " << i << ": one ray against the search of every block";
        if (r[4] < 0) continue;
        ++hits;
        // Two triangles at exactly the same distance (a shared edge) may be met in either order.
        ties += r[1] != r[5] || r[3] != r[5];
        EXPECT_EQ(r[6], 1.f) << "ray " << i << ": width 1 shadow test (1: blocked at 1.0001 t, +2: before 0.9999 t)";
        EXPECT_EQ(r[7], 1.f) << "ray " << i << ": width 16 shadow test";
    }
    EXPECT_GT(hits, kRays / 3);
    EXPECT_LE(ties, 2);
}
