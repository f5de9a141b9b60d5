#include "scene/shape_reader.h"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "scene/scene_files.h"

namespace spectrace {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Transform read_rotation(const JsonReader& r) {
    r.expect_object({"axis", "angle"});
    return Transform::rotate(r.at("axis").direction(), r.at("angle").number());
}

// {"scale": s | [sx, sy, sz], "rotate": {axis, angle} | [{axis, angle}, ...], "translate": [x, y, z]}:
// scale first, then the rotations in order, then the translation.
Transform read_transform(const JsonReader& r) {
    r.expect_object({"scale", "rotate", "translate"});
    Transform t;
    if (auto s = r.find("scale")) {
        Vec3 v;
        if (s->value().is_number()) {
            const double k = s->number();
            v = {k, k, k};
        } else {
            v = s->vec3();
        }
        if (v.x == 0 || v.y == 0 || v.z == 0) s->fail("non-zero scale factors");
        t = Transform::scale(v);
    }
    if (auto rot = r.find("rotate")) {
        if (rot->value().is_array())
            for (std::size_t i = 0; i < rot->array_size(); ++i) t = then(t, read_rotation(rot->at(i)));
        else
            t = then(t, read_rotation(*rot));
    }
    if (auto tr = r.find("translate")) t = then(t, Transform::translate(tr->vec3()));
    return t;
}

TriangleMesh read_inline_mesh(const JsonReader& r) {
    TriangleMesh m;
    const JsonReader v = r.at("vertices");
    for (std::size_t i = 0; i < v.array_size(); ++i) m.positions.push_back(v.at(i).vec3());
    if (auto n = r.find("normals")) {
        if (n->array_size() != m.positions.size()) n->fail(fmt::format("{} normals, one per vertex", m.positions.size()));
        for (std::size_t i = 0; i < n->array_size(); ++i) m.normals.push_back(normalize(n->at(i).direction()));
    }
    const JsonReader idx = r.at("indices");
    for (std::size_t i = 0; i < idx.array_size(); ++i) {
        const JsonReader t = idx.at(i);
        if (t.array_size() != 3) t.fail("a triangle [i, j, k]");
        std::array<int, 3> tri{};
        for (std::size_t k = 0; k < 3; ++k)
            tri[k] = t.at(k).integer_in(0, static_cast<long long>(m.positions.size()) - 1);
        m.triangles.push_back(tri);
    }
    drop_degenerate_triangles(m);
    return m;
}

}  // namespace

Shape read_shape(const JsonReader& r, const std::map<std::string, int>& materials, const std::string& folder,
                 bool sandbox) {
    Shape s;
    const std::string type = r.at("type").string();
    const Transform t = r.has("transform") ? read_transform(r.at("transform")) : Transform{};
    if (type == "sphere") {
        r.expect_object({"type", "material", "center", "radius", "transform"});
        s.kind = ShapeKind::Sphere;
        s.centre = t.point(r.at("center").vec3());
        double k = 1;
        if (!t.is_similarity(&k))
            r.at("transform").fail("a transform without non-uniform scale (a sphere stays a sphere)");
        s.radius = r.at("radius").number_in(0, kInf, true) * k;
    } else if (type == "plane") {
        r.expect_object({"type", "material", "point", "normal", "transform"});
        s.kind = ShapeKind::Plane;
        s.point = t.point(r.at("point").vec3());
        s.normal = t.normal(normalize(r.at("normal").direction()));
    } else if (type == "rectangle") {
        r.expect_object({"type", "material", "corner", "edge_u", "edge_v", "transform"});
        s.kind = ShapeKind::Rectangle;
        s.point = t.point(r.at("corner").vec3());
        s.edge_u = t.vector(r.at("edge_u").direction());
        s.edge_v = t.vector(r.at("edge_v").direction());
        const Vec3 n = cross(s.edge_u, s.edge_v);
        if (!(length(n) > 1e-12 * length(s.edge_u) * length(s.edge_v)))
            r.at("edge_v").fail("an edge not parallel to edge_u");
        s.normal = normalize(n);
    } else if (type == "prism") {
        r.expect_object({"type", "material", "apex", "side", "length", "transform"});
        s.kind = ShapeKind::Convex;
        const double apex = r.at("apex").number_in(0, 180, true, true);
        s.convex = transform_polyhedron(make_prism(apex, r.at("side").number_in(0, kInf, true),
                                                   r.at("length").number_in(0, kInf, true)), t);
    } else if (type == "box") {
        r.expect_object({"type", "material", "size", "transform"});
        s.kind = ShapeKind::Convex;
        const Vec3 size = r.at("size").vec3();
        if (!(size.x > 0 && size.y > 0 && size.z > 0)) r.at("size").fail("three positive sizes");
        s.convex = transform_polyhedron(make_box(size), t);
    } else if (type == "mesh") {
        r.expect_object({"type", "material", "vertices", "normals", "indices", "file", "transform"});
        s.kind = ShapeKind::Mesh;
        if (r.has("file") == r.has("vertices")) r.fail("a mesh with either \"file\" (OBJ) or \"vertices\" and \"indices\"");
        if (auto f = r.find("file")) {
            s.mesh = load_obj(scene_file_path(*f, folder, sandbox), f->file(), f->path());
        } else {
            s.mesh = read_inline_mesh(r);
        }
        if (s.mesh.triangles.empty()) r.fail("a mesh with at least one triangle of non-zero area");
        transform_mesh(s.mesh, t);
    } else {
        r.at("type").fail("\"sphere\", \"plane\", \"rectangle\", \"prism\", \"box\" or \"mesh\"");
    }
    s.material = r.at("material").name_in(materials, "a material in /materials");
    return s;
}

}  // namespace spectrace
