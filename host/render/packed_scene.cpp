#include "render/packed_scene.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>

#include "geometry/bvh.h"
#include "geometry/wide_bvh.h"
#include "render/features.h"
#include "render/kernel_plan.h"
#include "scene/camera_frame.h"
#include "scene/shape_bounds.h"
#include "spectral/cie.h"
#include "spectral/emitter_table.h"

namespace spectrace {

namespace {

void store(float* dst, Vec3 v, double w = 0) {
    dst[0] = static_cast<float>(v.x);
    dst[1] = static_cast<float>(v.y);
    dst[2] = static_cast<float>(v.z);
    dst[3] = static_cast<float>(w);
}

st_u32 add_spectrum(PackedScene& p, const Spectrum& s, bool emission = false) {
    p.spectra.push_back(s);
    p.emission.push_back(emission);
    return static_cast<st_u32>(p.spectra.size() - 1);
}

// The row of (wavelength - 360) / 470 nm, the argument of upsampled texels' sigmoids
// (kernels/texels.cl), made on first use.
st_u32 sigmoid_t_row(PackedScene& p) {
    if (p.frame.sigmoid_t_row == ST_NO_SPECTRUM)
        p.frame.sigmoid_t_row = add_spectrum(p, Spectrum(FunctionSpectrum{[](double nm) {
                                                                             return (nm - cie::kTableMinNm) / (cie::kTableMaxNm - cie::kTableMinNm);
                                                                         },
                                                                         "sigmoid wavelength"}));
    return p.frame.sigmoid_t_row;
}

// A reflectance's row: a spectrum's in the table, or the texture it names (ST_TEXTURE_ROW).
st_u32 add_surface_spectrum(PackedScene& p, const SurfaceSpectrum& s) {
    if (!s.textured()) return add_spectrum(p, s.spectrum);
    sigmoid_t_row(p);
    return ST_TEXTURE_ROW | static_cast<st_u32>(s.texture);
}

// The texture buffer (kernels/shared/layout.h): a StTexture per use, then each image's texels once.
void pack_textures(const std::vector<Texture>& textures, PackedScene& p) {
    if (textures.empty()) return;
    p.textures.assign(textures.size() * ST_TEXTURE_RECORD_FLOATS, 0.f);
    std::vector<std::pair<const TextureImage*, st_u32>> placed;  // each image's first texel
    for (std::size_t i = 0; i < textures.size(); ++i) {
        const TextureImage* image = textures[i].image.get();
        auto at = std::find_if(placed.begin(), placed.end(), [&](const auto& e) { return e.first == image; });
        if (at == placed.end()) {
            placed.emplace_back(image, static_cast<st_u32>(p.textures.size()));
            at = placed.end() - 1;
            for (std::size_t t = 0; t < image->coefficients.size(); t += 3)
                p.textures.insert(p.textures.end(), {image->coefficients[t], image->coefficients[t + 1], image->coefficients[t + 2], 1.f});
        }
        StTexture record{};
        record.first = at->second;
        record.width = static_cast<st_u32>(image->width);
        record.height = static_cast<st_u32>(image->height);
        record.scale[0] = static_cast<float>(textures[i].scale[0]);
        record.scale[1] = static_cast<float>(textures[i].scale[1]);
        std::memcpy(p.textures.data() + i * ST_TEXTURE_RECORD_FLOATS, &record, sizeof record);
    }
    p.frame.texture_count = static_cast<st_u32>(textures.size());
}

// Every mesh's triangles in one list under one BVH, in leaf order.
void pack_triangles(const Scene& scene, PackedScene& p) {
    struct Source {
        const TriangleMesh* mesh;
        std::array<int, 3> tri;
        st_u32 material;
    };
    std::vector<Source> sources;
    BvhInput input;
    for (const Shape& s : scene.shapes) {
        if (s.kind != ShapeKind::Mesh) continue;
        p.skipped_triangles += s.mesh.skipped_degenerate;
        for (const auto& t : s.mesh.triangles) {
            sources.push_back({&s.mesh, t, static_cast<st_u32>(s.material)});
            input.triangles.push_back({s.mesh.positions[t[0]], s.mesh.positions[t[1]], s.mesh.positions[t[2]]});
        }
    }
    if (sources.empty()) return;
    const Bvh bvh = build_bvh(input);
    for (int i : bvh.order) {
        const Source& src = sources[static_cast<std::size_t>(i)];
        StTriangle t{};
        const auto& v = input.triangles[static_cast<std::size_t>(i)];
        for (int k = 0; k < 3; ++k) {
            t.v0[k] = static_cast<float>(k == 0 ? v[0].x : (k == 1 ? v[0].y : v[0].z));
            t.v1[k] = static_cast<float>(k == 0 ? v[1].x : (k == 1 ? v[1].y : v[1].z));
            t.v2[k] = static_cast<float>(k == 0 ? v[2].x : (k == 1 ? v[2].y : v[2].z));
        }
        t.material = src.material;
        t.normals = t.uvs = ST_NO_NORMALS;
        if (!src.mesh->normals.empty()) {
            t.normals = static_cast<st_u32>(p.attributes.size() / 4);
            for (int k : src.tri) {
                const Vec3 n = src.mesh->normals[static_cast<std::size_t>(k)];
                p.attributes.insert(p.attributes.end(), {static_cast<float>(n.x), static_cast<float>(n.y), static_cast<float>(n.z), 0.f});
            }
        }
        if (!src.mesh->uvs.empty()) {
            t.uvs = static_cast<st_u32>(p.attributes.size() / 4);
            for (int k : src.tri) {
                const auto& uv = src.mesh->uvs[static_cast<std::size_t>(k)];
                p.attributes.insert(p.attributes.end(), {static_cast<float>(uv[0]), static_cast<float>(uv[1])});
            }
            p.attributes.insert(p.attributes.end(), {0.f, 0.f});
        }
        p.triangles.push_back(t);
    }
    WideBvh wide = collapse_bvh(bvh, p.triangles);
    p.bvh_nodes = std::move(wide.nodes);
    p.triangle_blocks = std::move(wide.blocks);
}

// The spheres, planes and rectangles by kind, in shape order, eight to a block (StShapeBlock),
// for kinds of which the scene has at least kMinShapesToBlock. Below that a block's eight-lane test
// costs what testing the few alone does, or more: measured on one core each, side by side, 4
// spheres in a block cost phong-spheres 3 % (2 in a block: 17 %), 6 rectangles in one save
// cornell-spectral 13 %, 24 spheres save 20 % (docs/performance.md, "Wide intersection").
constexpr std::size_t kMinShapesToBlock = 5;

void pack_shape_blocks(PackedScene& p) {
    for (const st_u32 kind : {ST_SHAPE_SPHERE, ST_SHAPE_PLANE, ST_SHAPE_RECTANGLE}) {
        const auto of_kind = static_cast<std::size_t>(
            std::count_if(p.shapes.begin(), p.shapes.end(), [&](const StShape& s) { return s.kind == kind; }));
        if (of_kind < kMinShapesToBlock) continue;
        for (std::size_t i = 0; i < p.shapes.size(); ++i) {
            StShape& s = p.shapes[i];
            if (s.kind != kind) continue;
            if (p.shape_blocks.empty() || p.shape_blocks.back().kind != kind || p.shape_blocks.back().count == 8) {
                p.shape_blocks.emplace_back();
                p.shape_blocks.back().kind = kind;
            }
            StShapeBlock& b = p.shape_blocks.back();
            const std::uint32_t k = b.count++;
            b.shape[k] = static_cast<st_u32>(i);
            s.in_block = 1;
            const float* rows[] = {s.a, s.a + 1, s.a + 2, kind == ST_SHAPE_SPHERE ? s.a + 3 : s.n, s.n + 1, s.n + 2,
                                   s.u, s.u + 1, s.u + 2, s.u + 3, s.v, s.v + 1, s.v + 2, s.v + 3};
            const int used = kind == ST_SHAPE_SPHERE ? 4 : kind == ST_SHAPE_PLANE ? 6 : ST_SHAPE_BLOCK_ROWS;
            for (int r = 0; r < used; ++r) b.row[r][k] = *rows[r];
        }
    }
}

void pack_camera(const Scene& scene, StFrame& f) {
    const CameraFrame c = camera_frame(scene);
    store(f.origin, scene.camera.position);
    store(f.top_left, c.forward - c.right * c.half_width + c.up * c.half_height);
    store(f.horizontal, c.right * (2 * c.half_width));
    store(f.vertical, c.up * (-2 * c.half_height));
}

// Overloaded lambdas for std::visit.
template <class... Ts>
struct Overloaded : Ts... {
    using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

// A thin-film coating's rows and thickness (kernels/shared/layout.h), where a material has one.
void pack_coating(const std::optional<Coating>& c, PackedScene& p, StMaterial& d) {
    if (!c) return;
    const IorModel ior = c->ior;
    d.spectrum_e = add_spectrum(p, Spectrum(FunctionSpectrum{[ior](double nm) { return ior.at(nm); }, "film " + ior.name}));
    if (p.wavenumber_row == ST_NO_SPECTRUM)
        p.wavenumber_row = add_spectrum(p, Spectrum(FunctionSpectrum{[](double nm) { return 2 * M_PI / nm; }, "2 pi / wavelength"}));
    d.spectrum_f = p.wavenumber_row;
    d.ks = static_cast<float>(c->y0);
    d.exponent = static_cast<float>(c->nm0);
    d.param_c = static_cast<float>(c->y1);
    d.param_d = static_cast<float>(c->nm1);
}

// One material in the kernel's layout (kernels/shared/layout.h says which field holds what for
// each kind; kernels/materials.cl reads them back by name). Dielectrics refer to their media's
// index and attenuation rows, made on first use by `medium_rows`.
template <class MediumRows>
StMaterial pack_material(const Material& m, const Scene& scene, PackedScene& p, MediumRows& medium_rows,
                         const std::vector<st_u32>& ior_row, const std::vector<st_u32>& att_row) {
    StMaterial d{};
    d.spectrum_a = d.spectrum_b = d.spectrum_c = d.spectrum_d = d.spectrum_e = d.spectrum_f = ST_NO_SPECTRUM;
    d.exponent = 1;
    auto pack_lobe = [&](st_u32 kind, const LobeMaterial& x) {
        d.kind = kind;
        d.spectrum_a = add_surface_spectrum(p, x.diffuse);
        d.ks = static_cast<float>(x.lobe);
        d.exponent = static_cast<float>(x.exponent);
    };
    std::visit(Overloaded{
                   [&](const PhongMaterial& x) {
                       d.kind = ST_MATERIAL_PHONG;
                       d.spectrum_a = add_surface_spectrum(p, x.ka);
                       d.spectrum_b = add_surface_spectrum(p, x.kd);
                       d.ks = static_cast<float>(x.ks);
                       d.exponent = static_cast<float>(x.exponent);
                   },
                   [&](const LambertMaterial& x) {
                       d.kind = ST_MATERIAL_LAMBERT;
                       d.spectrum_a = add_surface_spectrum(p, x.reflectance);
                       if (x.emission) d.spectrum_b = add_spectrum(p, *x.emission, true);
                   },
                   [&](const MirrorMaterial& x) {
                       d.kind = ST_MATERIAL_MIRROR;
                       d.spectrum_a = add_surface_spectrum(p, x.reflectance);
                       if (!x.conductor) return;
                       d.flags = ST_MATERIAL_CONDUCTOR;
                       d.spectrum_b = add_spectrum(p, x.conductor->eta);
                       d.spectrum_c = add_spectrum(p, x.conductor->k);
                       medium_rows(x.conductor->outside);
                       d.spectrum_d = ior_row[static_cast<std::size_t>(x.conductor->outside)];
                       pack_coating(x.conductor->coating, p, d);
                   },
                   [&](const GlossyMaterial& x) { pack_lobe(ST_MATERIAL_GLOSSY, x); },
                   [&](const RetroreflectiveMaterial& x) { pack_lobe(ST_MATERIAL_RETROREFLECTIVE, x); },
                   [&](const ThinSheetMaterial& x) {
                       d.kind = ST_MATERIAL_THIN_SHEET;
                       d.spectrum_a = add_surface_spectrum(p, x.reflectance);
                       d.spectrum_b = add_surface_spectrum(p, x.diffuse_transmittance);
                       if (x.specular_transmittance) d.spectrum_c = add_surface_spectrum(p, *x.specular_transmittance);
                   },
                   [&](const EmissiveMaterial& x) {
                       d.kind = ST_MATERIAL_EMISSIVE;
                       d.spectrum_a = add_spectrum(p, x.radiance, true);
                       d.ks = static_cast<float>(x.cos_outer);
                       d.exponent = static_cast<float>(x.cos_inner);
                   },
                   [&](const CheckerMaterial& x) {
                       d.kind = ST_MATERIAL_CHECKER;
                       d.spectrum_a = add_spectrum(p, x.even);
                       d.spectrum_b = add_spectrum(p, x.odd);
                       d.ks = static_cast<float>(1.0 / x.cell_size);
                   },
                   [&](const PolariserMaterial& x) {
                       d.kind = ST_MATERIAL_POLARISER;
                       d.spectrum_a = add_spectrum(p, x.transmittance);
                       d.spectrum_b = add_spectrum(p, x.blocked);
                       d.ks = static_cast<float>(x.axis.x);
                       d.exponent = static_cast<float>(x.axis.y);
                       d.param_c = static_cast<float>(x.axis.z);
                   },
                   [&](const DielectricMaterial& x) {
                       d.kind = ST_MATERIAL_DIELECTRIC;
                       medium_rows(x.inside);
                       medium_rows(x.outside);
                       d.spectrum_a = ior_row[static_cast<std::size_t>(x.inside)];
                       d.spectrum_b = ior_row[static_cast<std::size_t>(x.outside)];
                       d.spectrum_c = att_row[static_cast<std::size_t>(x.inside)];
                       d.spectrum_d = att_row[static_cast<std::size_t>(x.outside)];
                       d.flags = is_dispersive(scene, m) ? ST_MATERIAL_DISPERSIVE : 0u;
                       pack_coating(x.coating, p, d);
                   },
               },
               m.model);
    if (uses_texture(m)) d.flags |= ST_MATERIAL_TEXTURED;
    return d;
}

// One analytic shape in the kernel's layout (a convex shape's face planes go to p.planes);
// nullopt for a mesh, whose triangles go under the BVH (pack_triangles).
std::optional<StShape> pack_shape(const Shape& s, PackedScene& p) {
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
    case ShapeKind::Convex: {
        d.kind = ST_SHAPE_CONVEX;
        d.plane_first = static_cast<st_u32>(p.planes.size());
        d.plane_count = static_cast<st_u32>(s.convex.planes.size());
        for (const auto& pl : s.convex.planes)
            p.planes.push_back(StPlane{{static_cast<float>(pl[0]), static_cast<float>(pl[1]), static_cast<float>(pl[2])},
                                       static_cast<float>(pl[3])});
        // Bounding sphere about the vertex centroid, padded for float rounding.
        const BoundingSphere b = bounding_sphere(s.convex.mesh.positions);
        store(d.a, b.centre, b.radius * (1 + 1e-5) + 1e-6 * length(b.centre));
        break;
    }
    case ShapeKind::Mesh:
        return std::nullopt;  // triangles go under the BVH (pack_triangles)
    }
    return d;
}

// Emitting rectangles and spheres, for the path tracer's next-event estimation.
void pack_emitters(PackedScene& p) {
    p.shape_emitter.assign(p.shapes.size(), 0);
    for (std::size_t i = 0; i < p.shapes.size(); ++i) {
        const StShape& s = p.shapes[i];
        const StMaterial& m = p.materials[s.material];
        st_u32 row = ST_NO_SPECTRUM;
        if (m.kind == ST_MATERIAL_EMISSIVE) row = m.spectrum_a;
        if (m.kind == ST_MATERIAL_LAMBERT && m.spectrum_b != ST_NO_SPECTRUM) row = m.spectrum_b;
        if (row == ST_NO_SPECTRUM || (s.kind != ST_SHAPE_RECTANGLE && s.kind != ST_SHAPE_SPHERE)) continue;
        StEmitter e{};
        e.shape = static_cast<st_u32>(i);
        e.radiance = row;
        if (s.kind == ST_SHAPE_SPHERE) {
            e.area = static_cast<float>(4 * M_PI * double(s.a[3]) * s.a[3]);
        } else {
            const Vec3 u{s.u[0], s.u[1], s.u[2]}, v{s.v[0], s.v[1], s.v[2]};
            e.area = static_cast<float>(length(cross(u, v)));
        }
        p.emitters.push_back(e);
        p.shape_emitter[i] = static_cast<st_u32>(p.emitters.size());
    }
}

// Point and spot lights, and beams, with their spectra.
void pack_lights(const Scene& scene, PackedScene& p) {
    for (const PointLight& l : scene.point_lights) {
        StPointLight d{};
        store(d.position, l.position, 1);
        store(d.direction, l.direction, l.cos_outer);
        d.cos_inner = static_cast<float>(l.cos_inner);
        d.spectrum = add_spectrum(p, l.intensity, true);
        p.point_lights.push_back(d);
    }
    for (const BeamLight& l : scene.beam_lights) {
        StBeamLight d{};
        store(d.center, l.center, l.radius);
        store(d.direction, l.direction);
        store(d.slit, l.slit_axis, 0.5 * l.slit_length);
        d.slit_half_width = static_cast<float>(0.5 * l.slit_width);
        d.spectrum = add_spectrum(p, l.irradiance, true);
        for (int i = 0; i < 3; ++i) d.stokes[i] = static_cast<float>(l.stokes[static_cast<std::size_t>(i)]);
        store(d.frame, beam_polarisation_frame(l.direction));
        p.beam_lights.push_back(d);
    }
}

// Importance sampling of the map's directions (layout.h, ST_ENVIRONMENT_ROW_CDF): each texel by
// its luminance times the solid angle its row covers; the rows' CDF, then each row's own.
void pack_environment_cdfs(const EnvironmentMap& map, float* row_cdf, float* texel_cdf) {
    const auto w = static_cast<std::size_t>(map.width), h = static_cast<std::size_t>(map.height);
    std::vector<double> weight(w * h), row_sum(h, 0.0);
    for (std::size_t t = 0; t < w * h; ++t) {
        const double y = cie::linear_rec709_to_xyz({map.rgb[3 * t], map.rgb[3 * t + 1], map.rgb[3 * t + 2]})[1];
        weight[t] = std::max(0.0, y) * environment_row_weight(map, static_cast<int>(t / w));
        row_sum[t / w] += weight[t];
    }
    double total = 0;
    for (double r : row_sum) total += r;
    double running = 0;
    for (std::size_t y = 0; y < h; ++y) {
        row_cdf[y] = static_cast<float>(running / total);
        running += row_sum[y];
        double in_row = 0;
        float* cdf = texel_cdf + y * (w + 1);
        for (std::size_t x = 0; x < w; ++x) {
            cdf[x] = row_sum[y] > 0 ? static_cast<float>(in_row / row_sum[y]) : static_cast<float>(x) / static_cast<float>(w);
            in_row += weight[y * w + x];
        }
        cdf[w] = 1.f;
    }
    row_cdf[h] = 1.f;
}

// The environment map's texels as RGB emitters, the two rows their spectra need per lane, and
// the sampling CDFs.
void pack_environment(const EnvironmentMap& map, PackedScene& p) {
    StFrame& f = p.frame;
    f.environment_width = static_cast<st_u32>(map.width);
    f.environment_height = static_cast<st_u32>(map.height);
    const double turn = map.rotation_deg * M_PI / 180;
    f.environment_rotation[0] = static_cast<float>(std::cos(turn));
    f.environment_rotation[1] = static_cast<float>(std::sin(turn));
    sigmoid_t_row(p);
    f.environment_white_row = add_spectrum(p, Spectrum::from_rgb({1, 1, 1}, true), true);
    const auto w = static_cast<std::uint32_t>(map.width), h = static_cast<std::uint32_t>(map.height);
    p.environment.assign(ST_ENVIRONMENT_FLOATS(w, h), 0.f);
    for (std::size_t t = 0; t < map.rgb.size() / 3; ++t) {
        const EmitterCoefficients e = emitter_coefficients({map.rgb[3 * t], map.rgb[3 * t + 1], map.rgb[3 * t + 2]});
        p.environment[4 * t] = e.c0;
        p.environment[4 * t + 1] = e.c1;
        p.environment[4 * t + 2] = e.c2;
        p.environment[4 * t + 3] = e.scale;
    }
    pack_environment_cdfs(map, p.environment.data() + ST_ENVIRONMENT_ROW_CDF(w, h), p.environment.data() + ST_ENVIRONMENT_TEXEL_CDF(w, h));
}

}  // namespace

// Photon merging pairs a photon's lanes with a visible point's: both must be the same wavelengths.
int wavelength_sets(const Scene& scene) { return scene.spectral.jitter && !photon_merging_runs(scene) ? ST_WAVELENGTH_SETS : 1; }

std::uint32_t light_paths_per_pass(const Scene& scene) {
    const double pixels = static_cast<double>(scene.film.width) * static_cast<double>(scene.film.height);
    return static_cast<std::uint32_t>(std::clamp<double>(std::llround(scene.render.light_paths_per_pixel * pixels), 1.0, pixels));
}

PackedScene pack_scene(const Scene& scene, int lane_groups, int used_lanes) {
    PackedScene p;
    StFrame& f = p.frame;
    pack_camera(scene, f);
    f.width = static_cast<st_u32>(scene.film.width);
    f.height = static_cast<st_u32>(scene.film.height);
    f.max_depth = static_cast<st_u32>(scene.render.max_depth);
    f.max_diffuse_depth = static_cast<st_u32>(scene.render.max_diffuse_depth);
    f.seed = scene.render.seed;
    f.lane_groups = static_cast<st_u32>(lane_groups);
    f.used_lanes = static_cast<st_u32>(used_lanes);
    f.sigmoid_t_row = ST_NO_SPECTRUM;

    // One index row and one attenuation row per medium that a dielectric uses.
    std::vector<st_u32> ior_row(scene.media.size(), ST_NO_SPECTRUM), att_row(scene.media.size(), ST_NO_SPECTRUM);
    auto medium_rows = [&](int i) {
        const auto k = static_cast<std::size_t>(i);
        if (ior_row[k] == ST_NO_SPECTRUM) {
            const IorModel ior = scene.media[k].ior;
            ior_row[k] = add_spectrum(p, Spectrum(FunctionSpectrum{[ior](double nm) { return ior.at(nm); }, ior.name}));
            if (const auto& a = scene.media[k].attenuation) {
                // Per metre -> per scene unit.
                const Spectrum per_metre = *a;
                const double k_unit = scene.metres_per_unit;
                att_row[k] = add_spectrum(p, Spectrum(FunctionSpectrum{[per_metre, k_unit](double nm) {
                                                                           return per_metre.at(nm) * k_unit;
                                                                       },
                                                                       "attenuation"}));
            }
        }
    };
    if (scene.media[static_cast<std::size_t>(scene.scene_medium)].attenuation) medium_rows(scene.scene_medium);
    f.scene_medium_attenuation = att_row[static_cast<std::size_t>(scene.scene_medium)];

    for (const Material& m : scene.materials) p.materials.push_back(pack_material(m, scene, p, medium_rows, ior_row, att_row));
    for (const Shape& s : scene.shapes)
        if (const std::optional<StShape> d = pack_shape(s, p)) p.shapes.push_back(*d);
    pack_emitters(p);
    f.emitter_count = static_cast<st_u32>(p.emitters.size());
    pack_triangles(scene, p);
    f.bvh_node_count = static_cast<st_u32>(p.bvh_nodes.size());
    f.prune_throughput = static_cast<float>(scene.render.min_branch_weight);
    pack_lights(scene, p);
    f.beam_light_count = static_cast<st_u32>(p.beam_lights.size());
    f.ambient_spectrum = scene.ambient ? add_spectrum(p, *scene.ambient, true) : ST_NO_SPECTRUM;
    f.background_spectrum = scene.background ? add_spectrum(p, *scene.background, true) : ST_NO_SPECTRUM;
    if (scene.environment && !scene.background->is_zero()) pack_environment(*scene.environment, p);
    if (const auto e = environment_particles(scene)) {
        store(f.environment_target, e->target.centre, e->target.radius);
        f.environment_start = static_cast<float>(e->start);
    }
    pack_textures(scene.textures, p);
    f.shape_count = static_cast<st_u32>(p.shapes.size());
    pack_shape_blocks(p);
    f.shape_block_count = static_cast<st_u32>(p.shape_blocks.size());
    f.point_light_count = static_cast<st_u32>(p.point_lights.size());
    f.spectrum_rows = static_cast<st_u32>(std::max<std::size_t>(1, p.spectra.size()));
    f.wavelength_sets = 1;
    return p;
}

std::vector<float> light_selection_cdf(const Scene& scene, const PackedScene& packed, const WavelengthLanes& bins,
                                       bool hybrid) {
    std::vector<double> power;
    auto band = [&](const Spectrum& s) {
        double sum = 0;
        for (int b : bins.active())
            for (int k = 0; k < 8; ++k) sum += s.at(bins.lower(b) + (k + 0.5) * bins.width() / 8) * bins.width() / 8;
        return sum;
    };
    for (const auto& l : scene.point_lights)
        power.push_back(hybrid && !light_part_owns_light_of(scene, l)
                            ? 0.0
                            : (l.cos_outer < -1 ? 4 * M_PI : 2 * M_PI * (1 - l.cos_outer)) * band(l.intensity));
    for (const auto& l : scene.beam_lights) power.push_back(l.area() * band(l.irradiance));
    if (!hybrid)  // both sides of every emitting rectangle and sphere: 2 pi A Le
        for (const auto& e : packed.emitters) power.push_back(2 * M_PI * e.area * band(packed.spectra[e.radiance]));
    // The environment map, last: its mean radiance over the sphere of directions, through the
    // target's cross-section (shape_bounds.h).
    if (const double r = packed.frame.environment_target[3]; r > 0) power.push_back(4 * M_PI * M_PI * r * r * band(*scene.background));
    double total = 0;
    for (double p : power) total += p;
    std::vector<float> cdf;
    double acc = 0;
    for (double p : power) {
        acc += total > 0 ? p / total : 1.0 / static_cast<double>(power.size());
        cdf.push_back(static_cast<float>(acc));
    }
    if (!cdf.empty()) cdf.back() = 1.0f;
    return cdf;
}

void PackedScene::tabulate_spectra(const WavelengthLanes& bins, const float* wavelengths, std::vector<float>& table) const {
    const std::size_t lanes = static_cast<std::size_t>(bins.lanes());
    const std::size_t used = static_cast<std::size_t>(bins.used_lanes());
    table.assign(std::max<std::size_t>(1, spectra.size()) * lanes, 0.f);
    std::vector<double> nm(wavelengths, wavelengths + used), weight(used), v(used);
    // Radiance is linear in what the lights emit, so a lane's importance weight is folded into
    // the emission rows.
    for (std::size_t l = 0; l < used; ++l) weight[l] = bins.lane_weight(static_cast<int>(l), nm[l]);
    for (std::size_t row = 0; row < spectra.size(); ++row) {
        spectra[row].at(nm, v);
        if (emission[row])
            for (std::size_t l = 0; l < used; ++l) {
                // A line lane's emission is its line's, found by the line's own wavelength (a
                // double): the float lane wavelength of 656.3 nm is not 656.3.
                if (bins.is_line_lane(static_cast<int>(l))) v[l] = spectra[row].line_value(bins.lane_line_nm(static_cast<int>(l)));
                v[l] *= weight[l];
            }
        for (std::size_t l = 0; l < used; ++l) table[row * lanes + l] = static_cast<float>(v[l]);
    }
    // Padding lanes carry no light (emission 0) but must still see valid materials and indices
    // (an index of 0 would make 0/0 there): they repeat the last used lane.
    for (std::size_t row = 0; row < spectra.size(); ++row)
        if (!emission[row] && used > 0)
            for (std::size_t l = used; l < lanes; ++l) table[row * lanes + l] = table[row * lanes + used - 1];
}

}  // namespace spectrace
