#include "render/packed_scene.h"

#include <cmath>

namespace spectrace {

namespace {

void store(float* dst, Vec3 v, double w = 0) {
    dst[0] = static_cast<float>(v.x);
    dst[1] = static_cast<float>(v.y);
    dst[2] = static_cast<float>(v.z);
    dst[3] = static_cast<float>(w);
}

st_u32 add_spectrum(PackedScene& p, const Spectrum& s) {
    p.spectra.push_back(s);
    return static_cast<st_u32>(p.spectra.size() - 1);
}

void pack_camera(const Scene& scene, StFrame& f) {
    const Camera& c = scene.camera;
    const Vec3 forward = normalize(c.look_at - c.position);
    const Vec3 right = normalize(cross(forward, c.up));
    const Vec3 up = cross(right, forward);
    const double half_h = std::tan(c.vertical_fov_deg * M_PI / 360.0);
    const double half_w = half_h * scene.film.width / scene.film.height;
    store(f.origin, c.position);
    store(f.top_left, forward - right * half_w + up * half_h);
    store(f.horizontal, right * (2 * half_w));
    store(f.vertical, up * (-2 * half_h));
}

}  // namespace

PackedScene pack_scene(const Scene& scene, int spp, int lane_groups) {
    PackedScene p;
    StFrame& f = p.frame;
    pack_camera(scene, f);
    f.width = static_cast<st_u32>(scene.film.width);
    f.height = static_cast<st_u32>(scene.film.height);
    f.max_depth = static_cast<st_u32>(scene.render.max_depth);
    f.seed = scene.render.seed;
    f.samples_planned = static_cast<st_u32>(spp);
    f.lane_groups = static_cast<st_u32>(lane_groups);

    for (const Material& m : scene.materials) {
        StMaterial d{};
        switch (m.kind) {
        case MaterialKind::Phong:
            d.kind = ST_MATERIAL_PHONG;
            d.spectrum_a = add_spectrum(p, m.ka);
            d.spectrum_b = add_spectrum(p, m.kd);
            break;
        case MaterialKind::Lambert:
            d.kind = ST_MATERIAL_LAMBERT;
            d.spectrum_a = add_spectrum(p, m.kd);
            d.spectrum_b = ST_NO_SPECTRUM;
            break;
        case MaterialKind::Mirror:
            d.kind = ST_MATERIAL_MIRROR;
            d.spectrum_a = add_spectrum(p, m.kd);
            d.spectrum_b = ST_NO_SPECTRUM;
            break;
        }
        d.ks = static_cast<float>(m.ks);
        d.exponent = static_cast<float>(m.exponent);
        p.materials.push_back(d);
    }
    for (const Shape& s : scene.shapes) {
        StShape d{};
        d.material = static_cast<st_u32>(s.material);
        switch (s.kind) {
        case ShapeKind::Sphere:
            d.kind = ST_SHAPE_SPHERE;
            store(d.a, s.centre, s.radius);
            break;
        case ShapeKind::Plane:
            d.kind = ST_SHAPE_PLANE;
            store(d.a, s.point);
            store(d.n, s.normal);
            break;
        case ShapeKind::Rectangle:
            d.kind = ST_SHAPE_RECTANGLE;
            store(d.a, s.point);
            store(d.u, s.edge_u, 1.0 / dot(s.edge_u, s.edge_u));
            store(d.v, s.edge_v, 1.0 / dot(s.edge_v, s.edge_v));
            store(d.n, s.normal);
            break;
        }
        p.shapes.push_back(d);
    }
    for (const PointLight& l : scene.point_lights) {
        StPointLight d{};
        store(d.position, l.position, 1);
        d.spectrum = add_spectrum(p, l.intensity);
        p.point_lights.push_back(d);
    }
    f.ambient_spectrum = scene.ambient ? add_spectrum(p, *scene.ambient) : ST_NO_SPECTRUM;
    f.background_spectrum = scene.background ? add_spectrum(p, *scene.background) : ST_NO_SPECTRUM;
    f.shape_count = static_cast<st_u32>(p.shapes.size());
    f.material_count = static_cast<st_u32>(p.materials.size());
    f.point_light_count = static_cast<st_u32>(p.point_lights.size());
    f.spectrum_count = static_cast<st_u32>(p.spectra.size());
    return p;
}

void PackedScene::tabulate_spectra(const float* wavelengths, int used_lanes, int lanes, std::vector<float>& table) const {
    table.assign(std::max<std::size_t>(1, spectra.size()) * static_cast<std::size_t>(lanes), 0.f);
    for (std::size_t row = 0; row < spectra.size(); ++row)
        for (int l = 0; l < used_lanes; ++l)
            table[row * static_cast<std::size_t>(lanes) + static_cast<std::size_t>(l)] =
                static_cast<float>(spectra[row].at(wavelengths[l]));
}

}  // namespace spectrace
