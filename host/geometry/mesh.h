// Triangle meshes on the host: inline arrays, OBJ files (tinyobjloader), and the vertices and
// faces of the analytic convex shapes (prism, box), which tests turn into meshes for comparison.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "geometry/transform.h"
#include "util/vec3.h"

namespace spectrace {

struct TriangleMesh {
    std::vector<Vec3> positions;
    std::vector<Vec3> normals;  // empty, or one per position
    // Texture coordinates (kernels/texture.cl): empty, or one per position. OBJ's vt has v growing
    // up from the image's bottom row; stored as (u, 1 - v), so that v = 0 is the top row as
    // everywhere else.
    std::vector<std::array<double, 2>> uvs;
    std::vector<std::array<int, 3>> triangles;
    int skipped_degenerate = 0;  // zero-area triangles removed on load (counted, reported)
    std::string file;            // the OBJ file it was read from ("" for inline meshes)
    std::string file_digest;     // checksum of the OBJ file's bytes as read (util/checksum.h)
};

// Loads an OBJ file (all its shapes, triangulated). Throws InputError naming the file for a
// missing or unreadable file, and for NaN or infinite vertex data.
TriangleMesh load_obj(const std::string& path, const std::string& scene_file, const std::string& json_path);

// The OBJ text with every face of more than four corners replaced by triangles (lines "f a b c"
// reusing its corners' fields; host/geometry/polygon_triangulation.h), in linear time for convex
// and star-shaped faces. Faces with no area are left out; others that cannot be cut are an
// InputError naming `where` and the line. Expects text whose fields load_obj has checked.
std::string with_polygons_triangulated(const std::string& text, const std::string& where);

// Removes zero-area triangles (counted in skipped_degenerate).
void drop_degenerate_triangles(TriangleMesh& mesh);

void transform_mesh(TriangleMesh& mesh, const Transform& t);

// A convex polyhedron: its outward face planes n.x = d, and its vertices and triangulated faces.
struct ConvexPolyhedron {
    std::vector<std::array<double, 4>> planes;  // (nx, ny, nz, d), n unit and outward
    TriangleMesh mesh;
};

// The triangular prism of the scene format: an isosceles cross-section in the x-y plane with its
// base on y = 0 centred at x = 0 and its apex at (0, side cos(A/2)), the two faces that meet at
// the apex `side` long, extruded over z in [-length/2, length/2].
ConvexPolyhedron make_prism(double apex_deg, double side, double length);
// An axis-aligned box of the given size centred at the origin.
ConvexPolyhedron make_box(Vec3 size);
// The polyhedron after a transform (planes recomputed from the transformed faces).
ConvexPolyhedron transform_polyhedron(const ConvexPolyhedron& p, const Transform& t);

}  // namespace spectrace
