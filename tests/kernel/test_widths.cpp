// Geometry and the interactions along a ray are written once over the ray width (kernels/width/)
// and compiled for one ray and for a packet of 16. The two forms must agree lane for lane: the
// same surface met, at the same distance, with the same point, normals, offset origin, mirror and
// refracted directions and texture coordinates, and nothing found closer by the occlusion test. The widths differ only in
// rounding (built-in dot and normalize against their lane forms), so values agree to 1e-4. One
// ray's blocks of eight shapes agree with its shapes tested alone exactly. Coherent packets (16
// rays from about one point in nearly one direction, as after a dispersive split) walk a mesh's
// tree through its interval filter (kernels/width/mesh.cl, children_in_interval), which must
// enter every child a ray of theirs enters.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>

#include <nlohmann/json.hpp>

#include "probe_scene.h"
#include "scene/scene_loader.h"
#include "test_support.h"

using namespace spectrace;

namespace {

constexpr int kRays = 512;
constexpr int kFloats = 22;  // per ray and width (kernels/probes.cl, probe_widths)

struct Comparison {
    int hits = 0, same_surface = 0, disagreeing_values = 0, blocked = 0;
};

// A packet's rays: from within `spread` of `origin` towards `target`, in directions within `turn`
// of one another per axis, whose components are at least 0.05 and 1.3 turn each (nudged so), so
// that every ray's direction has the same signs.
void push_coherent_packet(std::vector<float>& o, std::vector<float>& d, Vec3 origin, Vec3 target, double spread,
                          double turn, std::mt19937& rng) {
    std::uniform_real_distribution<double> u(-1, 1);
    Vec3 dir = normalize(target - origin);
    for (double* c : {&dir.x, &dir.y, &dir.z}) *c = std::copysign(std::max({0.05, 1.3 * turn, std::abs(*c)}), *c);
    for (int l = 0; l < 16; ++l)
        support::push_ray(o, d, origin + Vec3{u(rng), u(rng), u(rng)} * spread, dir + Vec3{u(rng), u(rng), u(rng)} * turn);
}

Comparison compare_widths(const char* scene_file, unsigned seed, bool coherent = false) {
    const Scene scene = load_scene(std::string(SPECTRACE_SOURCE_DIR "/scenes/") + scene_file);
    support::ProbeScene probe(scene, support::centre_wavelengths(380, 780));
    // Rays from around the camera into the half-space it looks into, and from anywhere in the
    // scene in every direction (inside glass too).
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<float> o, d;
    const Vec3 cam = scene.camera.position, ahead = normalize(scene.camera.look_at - scene.camera.position);
    const double reach = length(scene.camera.look_at - scene.camera.position);
    for (int i = 0; i < kRays; i += coherent ? 16 : 1) {
        Vec3 origin = cam + Vec3{u(rng), u(rng), u(rng)} * 0.05 * reach, dir = ahead + Vec3{u(rng), u(rng), u(rng)} * 0.4;
        if (i % 2 || (coherent && i % 32)) {
            origin = scene.camera.look_at + Vec3{u(rng), u(rng), u(rng)} * 0.5 * reach;
            dir = Vec3{u(rng), u(rng), u(rng)};
        }
        if (coherent)  // towards the scene's centre of interest, from near the camera or around it
            push_coherent_packet(o, d, origin, scene.camera.look_at + Vec3{u(rng), u(rng), u(rng)} * 0.1 * reach,
                                 (i % 64 < 32 ? 1e-4 : 1e-2) * reach, i % 128 < 64 ? 0.01 : 0.15, rng);
        else
            support::push_ray(o, d, origin, dir);
    }
    cl::Kernel k = probe.kernel("probe_widths");
    int a = probe.bind_scene(k);
    k.setArg(a++, probe.input(o));
    k.setArg(a++, probe.input(d));
    const cl::Buffer out = probe.output(kRays * 2 * kFloats);
    k.setArg(a++, out);
    const auto got = probe.run(k, kRays / 16, out, kRays * 2 * kFloats);
    Comparison c;
    for (int i = 0; i < kRays; ++i) {
        const float* packet = got.data() + i * 2 * kFloats;
        const float* one = packet + kFloats;
        if (packet[0] < 0 && one[0] < 0) {
            ++c.same_surface;
            continue;
        }
        c.hits += one[0] > 0;
        // Rays through an edge may meet either neighbour: compare the rest only where both met one surface.
        if (packet[1] != one[1] || packet[0] < 0 || one[0] < 0) continue;
        ++c.same_surface;
        const double scale = std::max({1.0, std::abs(double(one[2])), std::abs(double(one[3])), std::abs(double(one[4]))});
        bool close = std::abs(packet[0] - one[0]) <= 1e-4 * std::max(1.0, double(one[0]));
        for (int j = 2; j < 5; ++j) close &= std::abs(packet[j] - one[j]) <= 1e-4 * scale;  // point
        for (int j = 5; j < 11; ++j) close &= std::abs(packet[j] - one[j]) <= 1e-4;          // normals
        for (int j = 11; j < 14; ++j) close &= std::abs(packet[j] - one[j]) <= 1e-4 * scale; // offset origin
        for (int j = 14; j < 19; ++j) close &= std::abs(packet[j] - one[j]) <= 1e-3;         // directions
        for (int j = 20; j < 22; ++j) {  // texture coordinates (a sphere's u may wrap at its seam)
            const double du = std::abs(packet[j] - one[j]);
            close &= du <= 1e-4 * scale || std::abs(du - 1) <= 1e-4;
        }
        // The offset origin lies off the surface, above it, in both forms.
        close &= (packet[11] - packet[2]) * packet[5] + (packet[12] - packet[3]) * packet[6] + (packet[13] - packet[4]) * packet[7] > 0;
        c.disagreeing_values += !close;
        c.blocked += packet[19] != 0 || one[19] != 0;
    }
    return c;
}

void expect_widths_agree(const char* scene_file, unsigned seed, bool coherent = false) {
    const Comparison c = compare_widths(scene_file, seed, coherent);
    EXPECT_GT(c.hits, kRays / 4) << scene_file;
    EXPECT_GE(c.same_surface, kRays - 3) << scene_file << ": rays meeting different surfaces (edges aside)";
    EXPECT_EQ(c.disagreeing_values, 0) << scene_file;
    EXPECT_EQ(c.blocked, 0) << scene_file << ": the occlusion test found something nearer than the nearest hit";
}

}  // namespace

TEST(RayWidths, SpheresAndPlanesAgreeLaneForLane) { expect_widths_agree("dispersion-spheres.json", 1); }
TEST(RayWidths, ConvexPrismAgreesLaneForLane) { expect_widths_agree("prism-view.json", 2); }
TEST(RayWidths, RectanglesAndSlabsAgreeLaneForLane) { expect_widths_agree("rear-projection.json", 3); }
TEST(RayWidths, MeshWithVertexNormalsAgreesLaneForLane) { expect_widths_agree("caustic.json", 4); }
TEST(RayWidths, FacetedMeshAgreesLaneForLane) { expect_widths_agree("diamond.json", 5); }
TEST(RayWidths, CoherentPacketsAgreeLaneForLaneOnAMesh) {
    expect_widths_agree("diamond.json", 6, true);
    expect_widths_agree("caustic.json", 7, true);
}
TEST(RayWidths, TexturedBoardAgreesLaneForLane) { expect_widths_agree("glass-chessboard.json", 6); }

namespace {

// One ray against eight shapes at once (kernels/width/shape_blocks.cl) against each shape alone:
// the same nearest shape at the same float distance, on rays from the camera and from inside. The
// scene gets `copies` more of each of its spheres, planes and rectangles, moved and turned, so
// that every kind fills blocks (a kind with few shapes is tested alone).
void expect_blocks_match_shapes(const char* scene_file, unsigned seed, int copies) {
    nlohmann::json j = nlohmann::json::parse(std::ifstream(std::string(SPECTRACE_SOURCE_DIR "/scenes/") + scene_file));
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    const nlohmann::json originals = j["shapes"];
    for (int c = 0; c < copies; ++c)
        for (nlohmann::json s : originals) {
            const std::string type = s["type"];
            if (type == "sphere") {
                for (auto& x : s["center"]) x = double(x) + 2 * u(rng);
            } else if (type == "plane") {
                s["normal"] = {u(rng), 1.0, u(rng)};
                s["point"] = {u(rng), -3 + u(rng), u(rng)};
            } else if (type == "rectangle") {
                for (auto& x : s["corner"]) x = double(x) + u(rng);
            } else {
                continue;
            }
            j["shapes"].push_back(s);
        }
    const Scene scene = support::scene_from_json(j.dump());
    support::ProbeScene probe(scene, support::centre_wavelengths(380, 780));
    EXPECT_GE(probe.packed().shape_blocks.size(), 1u);
    std::vector<float> o, d;
    const Vec3 cam = scene.camera.position, ahead = normalize(scene.camera.look_at - scene.camera.position);
    const double reach = length(scene.camera.look_at - scene.camera.position);
    for (int i = 0; i < kRays; ++i) {
        const Vec3 origin = i % 2 ? scene.camera.look_at + Vec3{u(rng), u(rng), u(rng)} * 0.5 * reach : cam;
        const Vec3 dir = i % 2 ? Vec3{u(rng), u(rng), u(rng)} : ahead + Vec3{u(rng), u(rng), u(rng)} * 0.5;
        support::push_ray(o, d, origin, dir);
    }
    cl::Kernel k = probe.kernel("probe_shape_blocks");
    int a = probe.bind_scene(k);
    k.setArg(a++, probe.input(o));
    k.setArg(a++, probe.input(d));
    const cl::Buffer out = probe.output(kRays * 4);
    k.setArg(a++, out);
    const auto got = probe.run(k, kRays, out, kRays * 4);
    int hits = 0;
    for (int i = 0; i < kRays; ++i) {
        const float* r = got.data() + 4 * i;
        EXPECT_EQ(r[0], r[2]) << scene_file << " ray " << i;
        EXPECT_EQ(r[1], r[3]) << scene_file << " ray " << i;
        hits += r[2] > 0;
    }
    EXPECT_GT(hits, kRays / 2) << scene_file;
}

}  // namespace

TEST(ShapeBlocks, SpheresAndPlanesMatchTheOneShapeTests) { expect_blocks_match_shapes("dispersion-spheres.json", 6, 4); }
TEST(ShapeBlocks, RectanglesAndSpheresMatchTheOneShapeTests) { expect_blocks_match_shapes("cornell-spectral.json", 7, 0); }
TEST(ShapeBlocks, RectanglesBesideAPrismMatchTheOneShapeTests) { expect_blocks_match_shapes("rear-projection.json", 8, 6); }
