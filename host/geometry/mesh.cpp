#include "geometry/mesh.h"

#include <algorithm>
#include <cerrno>
#include <map>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <tiny_obj_loader.h>

#include "geometry/polygon_triangulation.h"
#include "util/errors.h"
#include "util/checksum.h"
#include "util/input_file.h"

namespace spectrace {

namespace {

bool finite(Vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// The faces of a convex polyhedron from its vertices: each triangle of the mesh lies in one face
// plane; planes are deduplicated.
std::vector<std::array<double, 4>> planes_of(const TriangleMesh& m) {
    std::vector<std::array<double, 4>> planes;
    for (const auto& tri : m.triangles) {
        const Vec3 a = m.positions[tri[0]], b = m.positions[tri[1]], c = m.positions[tri[2]];
        const Vec3 n = normalize(cross(b - a, c - a));
        const double d = dot(n, a);
        bool known = false;
        for (const auto& p : planes)
            known |= std::abs(p[0] * n.x + p[1] * n.y + p[2] * n.z - 1) < 1e-9 && std::abs(p[3] - d) < 1e-9 * (1 + std::abs(d));
        if (!known) planes.push_back({n.x, n.y, n.z, d});
    }
    return planes;
}

}  // namespace

namespace {

// Materials are the scene's, not the OBJ's: mtllib lines are ignored (and read no other file).
class NoMaterials : public tinyobj::MaterialReader {
public:
    bool operator()(const std::string&, std::vector<tinyobj::material_t>*, std::map<std::string, int>*, std::string*,
                    std::string*) override {
        return true;
    }
};

// An index field of a face ("7", "-2", "7/3/5", "7//5"): an integer in int range, not 0.
bool valid_index_field(const std::string& field) {
    if (field.empty()) return true;  // "7//5": no texture index
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(field.c_str(), &end, 10);
    return end != field.c_str() && *end == '\0' && errno == 0 && v != 0 && v >= -2147483647LL && v <= 2147483647LL;
}

}  // namespace

// tinyobjloader reads a field it cannot parse ("nan", "inf", "1e999") as 0 and an index beyond int
// range wrapped, without a word, which would turn bad data into a silently wrong mesh: check every
// vertex, normal and face line first, and that the file is text. Returns the most corners a face
// has.
int check_obj_text(const std::string& text, const std::string& where) {
    if (text.empty()) throw InputError(fmt::format("{}: expected an OBJ file with faces; the file is empty", where));
    if (const auto nul = text.find('\0'); nul != std::string::npos)
        throw InputError(fmt::format("{}: expected a text OBJ file; byte {} is a NUL (a binary file?)", where, nul));
    std::istringstream in(text);
    std::string line;
    int vertex = 0, normal = 0, texcoord = 0, faces = 0, most_corners = 0;
    for (int number = 1; std::getline(in, line); ++number) {
        std::istringstream fields(line);
        std::string tag;
        fields >> tag;
        if (tag == "f") {
            ++faces;
            std::string corner;
            int corners = 0;
            for (; fields >> corner; ++corners) {
                std::size_t start = 0;
                for (;;) {
                    const std::size_t slash = corner.find('/', start);
                    const std::string part = corner.substr(start, slash == std::string::npos ? std::string::npos : slash - start);
                    if (!valid_index_field(part) || (start == 0 && part.empty()))
                        throw InputError(fmt::format("{}:{}: expected face indices that are non-zero integers within int range "
                                                     "(\"{}\")", where, number, corner));
                    if (slash == std::string::npos) break;
                    start = slash + 1;
                }
            }
            most_corners = std::max(most_corners, corners);
            continue;
        }
        if (tag != "v" && tag != "vn" && tag != "vt") continue;
        const int index = tag == "v" ? ++vertex : (tag == "vn" ? ++normal : ++texcoord);
        std::string field;
        for (int k = 0; k < (tag == "vt" ? 2 : 3) && fields >> field; ++k) {
            char* end = nullptr;
            const double value = std::strtod(field.c_str(), &end);
            if (end == field.c_str() || *end != '\0' || !std::isfinite(value))
                throw InputError(fmt::format("{}:{}: {} {} is not finite (\"{}\")", where, number,
                                             tag == "v" ? "vertex" : (tag == "vn" ? "normal" : "texture coordinate"), index, field));
        }
    }
    if (faces == 0) throw InputError(fmt::format("{}: expected an OBJ file with faces; it has no \"f\" lines", where));
    return most_corners;
}

namespace {

// The 1-based position index an OBJ corner ("7", "7/2", "-1//3") names, given how many positions
// precede its line (negative indices count back from there).
long corner_position(const std::string& corner, long positions_before) {
    const long index = std::strtol(corner.c_str(), nullptr, 10);  // checked by check_obj_text
    return index < 0 ? positions_before + index + 1 : index;
}

}  // namespace

std::string with_polygons_triangulated(const std::string& text, const std::string& where) {
    std::vector<Vec3> positions;
    {
        std::istringstream in(text);
        std::string line, tag;
        while (std::getline(in, line)) {
            std::istringstream fields(line);
            if (fields >> tag && tag == "v") {
                Vec3 v{0, 0, 0};
                fields >> v.x >> v.y >> v.z;
                positions.push_back(v);
            }
        }
    }
    std::string out;
    out.reserve(text.size());
    std::istringstream in(text);
    std::string line;
    long positions_before = 0;
    for (int number = 1; std::getline(in, line); ++number) {
        std::istringstream fields(line);
        std::string tag;
        fields >> tag;
        positions_before += tag == "v";
        std::vector<std::string> corners;
        for (std::string c; tag == "f" && fields >> c;) corners.push_back(c);
        if (corners.size() <= 4) {  // triangles and quads as tinyobjloader splits them
            out += line;
            out += '\n';
            continue;
        }
        std::vector<Vec3> points;
        for (const std::string& c : corners) {
            const long p = corner_position(c, positions_before);
            if (p < 1 || p > static_cast<long>(positions.size()))
                throw InputError(fmt::format("{}:{}: face refers to a missing vertex (\"{}\")", where, number, c));
            points.push_back(positions[static_cast<std::size_t>(p - 1)]);
        }
        std::string why_not;
        const auto triangles = triangulate_polygon(points, &why_not);
        if (!triangles)
            throw InputError(fmt::format("{}:{}: a face of {} corners cannot be triangulated: {}", where, number,
                                         corners.size(), why_not));
        for (const auto& t : *triangles) out += fmt::format("f {} {} {}\n", corners[t[0]], corners[t[1]], corners[t[2]]);
    }
    return out;
}

namespace {

// A face corner's indices name vertices, normals and texture coordinates the file has.
void check_corner(const tinyobj::index_t& ix, std::size_t positions, std::size_t normals, std::size_t uvs,
                  const std::string& where, std::size_t face) {
    if (ix.vertex_index < 0 || static_cast<std::size_t>(ix.vertex_index) >= positions)
        throw InputError(fmt::format("{}: face {} refers to a missing vertex", where, face));
    if (ix.normal_index >= 0 && static_cast<std::size_t>(ix.normal_index) >= normals)
        throw InputError(fmt::format("{}: face {} refers to a missing normal (vn {} of {})", where, face, ix.normal_index + 1, normals));
    if (ix.texcoord_index >= 0 && static_cast<std::size_t>(ix.texcoord_index) >= uvs)
        throw InputError(fmt::format("{}: face {} refers to a missing texture coordinate (vt {} of {})", where, face,
                                     ix.texcoord_index + 1, uvs));
}

// A corner's normal as the file has it; (0, 0, 0) where it names none.
Vec3 corner_normal(const tinyobj::attrib_t& attrib, const tinyobj::index_t& ix, const std::string& where, std::size_t face) {
    Vec3 n{0, 0, 0};
    if (ix.normal_index >= 0) {
        const auto* p = &attrib.normals[3 * static_cast<std::size_t>(ix.normal_index)];
        n = {p[0], p[1], p[2]};
    }
    if (!finite(n)) throw InputError(fmt::format("{}: a normal of face {} is not finite", where, face));
    return n;
}

// A corner's texture coordinates as (u, 1 - v): OBJ's v grows up (mesh.h); the image's top left
// where it names none.
std::array<double, 2> corner_uv(const tinyobj::attrib_t& attrib, const tinyobj::index_t& ix) {
    if (ix.texcoord_index < 0) return {0, 0};
    const auto* t = &attrib.texcoords[2 * static_cast<std::size_t>(ix.texcoord_index)];
    return {t[0], 1.0 - t[1]};
}

}  // namespace

TriangleMesh load_obj(const std::string& path, const std::string& scene_file, const std::string& json_path) {
    const std::string text = read_input_file(path, "OBJ file", kMaxMeshBytes, fmt::format("{}: {}: ", scene_file, json_path));
    const std::string where = fmt::format("{}: {}: {}", scene_file, json_path, path);
    // Most meshes have no face of more than four corners and go to tinyobjloader as they are.
    const bool large_faces = check_obj_text(text, where) > 4;
    const std::string triangulated = large_faces ? with_polygons_triangulated(text, where) : std::string();
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warn, err;
    std::istringstream stream(large_faces ? triangulated : text);
    NoMaterials no_materials;
    if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &stream, &no_materials, true))
        throw InputError(fmt::format("{}: expected a readable OBJ file: {}", where, err));
    TriangleMesh mesh;
    mesh.file = path;
    mesh.file_digest = checksum64_hex({text});
    for (std::size_t i = 0; i + 2 < attrib.vertices.size(); i += 3) {
        const Vec3 v{attrib.vertices[i], attrib.vertices[i + 1], attrib.vertices[i + 2]};
        if (!finite(v)) throw InputError(fmt::format("{}: vertex {} is not finite ({}, {}, {})", where, i / 3 + 1, v.x, v.y, v.z));
        mesh.positions.push_back(v);
    }
    // OBJ indexes positions, normals and texture coordinates separately: each corner gets a
    // vertex of its own when the file has normals or texture coordinates.
    const bool with_normals = !attrib.normals.empty(), with_uvs = !attrib.texcoords.empty();
    const std::size_t normal_count = attrib.normals.size() / 3, uv_count = attrib.texcoords.size() / 2;
    std::vector<Vec3> positions, normals;
    for (const auto& shape : shapes) {
        const auto& idx = shape.mesh.indices;
        for (std::size_t f = 0; f + 2 < idx.size(); f += 3) {
            std::array<int, 3> tri{};
            for (int k = 0; k < 3; ++k) {
                const auto& ix = idx[f + static_cast<std::size_t>(k)];
                check_corner(ix, mesh.positions.size(), normal_count, uv_count, where, f / 3 + 1);
                if (with_normals || with_uvs) {
                    positions.push_back(mesh.positions[static_cast<std::size_t>(ix.vertex_index)]);
                    if (with_normals) normals.push_back(corner_normal(attrib, ix, where, f / 3 + 1));
                    if (with_uvs) mesh.uvs.push_back(corner_uv(attrib, ix));
                    tri[static_cast<std::size_t>(k)] = static_cast<int>(positions.size() - 1);
                } else {
                    tri[static_cast<std::size_t>(k)] = ix.vertex_index;
                }
            }
            mesh.triangles.push_back(tri);
        }
    }
    if (with_normals || with_uvs) mesh.positions = positions;
    if (with_normals) {
        // Faces without a normal fall back to their geometric normal.
        for (const auto& tri : mesh.triangles) {
            const Vec3 g = cross(positions[tri[1]] - positions[tri[0]], positions[tri[2]] - positions[tri[0]]);
            for (int k : tri)
                if (length(normals[k]) == 0) normals[k] = g;
        }
        mesh.normals.clear();
        for (const Vec3& n : normals) mesh.normals.push_back(length(n) > 0 ? normalize(n) : Vec3{0, 0, 1});
    }
    drop_degenerate_triangles(mesh);
    return mesh;
}

void drop_degenerate_triangles(TriangleMesh& mesh) {
    std::vector<std::array<int, 3>> kept;
    for (const auto& t : mesh.triangles) {
        const Vec3 a = mesh.positions[t[0]], b = mesh.positions[t[1]], c = mesh.positions[t[2]];
        const double area2 = length(cross(b - a, c - a));
        const double scale = std::max({length(b - a), length(c - a), length(c - b)});
        if (area2 > 1e-12 * scale * scale) kept.push_back(t);
        else ++mesh.skipped_degenerate;
    }
    mesh.triangles = std::move(kept);
}

void transform_mesh(TriangleMesh& mesh, const Transform& t) {
    for (Vec3& p : mesh.positions) p = t.point(p);
    for (Vec3& n : mesh.normals) n = t.normal(n);
    if (t.determinant() < 0)  // a mirroring transform flips the winding
        for (auto& tri : mesh.triangles) std::swap(tri[1], tri[2]);
}

ConvexPolyhedron make_prism(double apex_deg, double side, double length) {
    const double half = apex_deg * M_PI / 360.0;
    const double w = side * std::sin(half), h = side * std::cos(half), z = length / 2;
    ConvexPolyhedron p;
    auto& m = p.mesh;
    // Front cross-section (z = -z) then back (z = +z): base left, base right, apex.
    m.positions = {{-w, 0, -z}, {w, 0, -z}, {0, h, -z}, {-w, 0, z}, {w, 0, z}, {0, h, z}};
    m.triangles = {{0, 2, 1}, {3, 4, 5},             // the two end caps (outward: -z, +z)
                   {0, 1, 4}, {0, 4, 3},             // base (outward: -y)
                   {1, 2, 5}, {1, 5, 4},             // right face
                   {2, 0, 3}, {2, 3, 5}};            // left face
    p.planes = planes_of(m);
    return p;
}

ConvexPolyhedron make_box(Vec3 s) {
    ConvexPolyhedron p;
    auto& m = p.mesh;
    const double x = s.x / 2, y = s.y / 2, z = s.z / 2;
    m.positions = {{-x, -y, -z}, {x, -y, -z}, {x, y, -z}, {-x, y, -z}, {-x, -y, z}, {x, -y, z}, {x, y, z}, {-x, y, z}};
    m.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                   {3, 7, 6}, {3, 6, 2}, {0, 4, 7}, {0, 7, 3}, {1, 2, 6}, {1, 6, 5}};
    p.planes = planes_of(m);
    return p;
}

ConvexPolyhedron transform_polyhedron(const ConvexPolyhedron& in, const Transform& t) {
    ConvexPolyhedron p;
    p.mesh = in.mesh;
    transform_mesh(p.mesh, t);
    p.planes = planes_of(p.mesh);
    return p;
}

}  // namespace spectrace
