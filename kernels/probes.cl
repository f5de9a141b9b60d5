/* Kernels that expose single device functions to the tests, so physics is checked where it runs
 * (in the kernel, in its precision), not only in a host re-implementation. Built with every
 * feature on. One work-item per probe. The kernels that look at a scene take the render kernels'
 * arguments first (ST_RENDER_PARAMS), bound by the same host code, then their own. */
#define ST_PROBES /* both ray widths, to compare them */
#include "shading.cl"
#include "optics.cl"
#include "transport.cl"

#define ST_PROBE_SCENE const SceneRefs sc = ST_SCENE_REFS(frame->lane_groups * ST_LANE_WIDTH)

/* shade_local at given points of given shapes, viewer direction v (towards the viewer); lane
 * group 0 (16 floats) per probe. */
__kernel void probe_shade_local(ST_RENDER_PARAMS, __global const float* points, __global const float* views,
                                __global const uint* shape_ids, __global float* out) {
    ST_PROBE_SCENE;
    const uint i = get_global_id(0);
    const real3 p = load_real3(points + 4 * i);
    const real3 v = normalize(load_real3(views + 4 * i));
    Hit hit = no_hit(0);
    take_shape_hit(&sc, shape_ids[i], 0, -1, true, &hit);
    Surface s;
    s.p = p;
    s.scale = REAL(0.0);
    s.nf = geometric_normal(&sc, &hit, p, true);
    if (dot(s.nf, v) < 0) s.nf = -s.nf;
    s.n = s.nf;
    s.front = true;
    s.mat = materials + shapes[shape_ids[i]].material;
#ifdef ST_HAS_TEXTURES
    surface_uv(&sc, &hit, p, true, &s.u, &s.v);
#endif
    uint rays = 0;
    const lanes_t r = shade_local(&sc, s.mat, 0, &s, v, true, &rays);
    vstore16(convert_float16(r), i, out);
}

/* The geometric normal at given points of given shapes (4 floats per probe). */
__kernel void probe_shape_normal(ST_RENDER_PARAMS, __global const float* points, __global const uint* shape_ids,
                                 __global float* out) {
    ST_PROBE_SCENE;
    const uint i = get_global_id(0);
    Hit hit = no_hit(0);
    take_shape_hit(&sc, shape_ids[i], 0, -1, true, &hit);
    const real3 n = geometric_normal(&sc, &hit, load_real3(points + 4 * i), true);
    vstore4((float4)((float)n.x, (float)n.y, (float)n.z, 0.f), i, out);
}

/* The nearest hit of rays (origin, direction per probe) with the scene: t, or -1 for a miss. */
__kernel void probe_intersect(ST_RENDER_PARAMS, __global const float* origins, __global const float* directions,
                              __global float* t_out) {
    ST_PROBE_SCENE;
    const uint i = get_global_id(0);
    Ray ray = {load_real3(origins + 4 * i), normalize(load_real3(directions + 4 * i))};
    Hit h;
    intersect_scene(&sc, &ray, INFINITY, true, &h);
    t_out[i] = hit_something(&h) ? (float)h.t : -1.0f;
}

/* Fresnel reflectance and cos^2 theta_t for (cos_i, eta) pairs: out = (R, cos_t^2) per probe. */
__kernel void probe_fresnel(__global const float* cos_i, __global const float* eta, __global float* out) {
    const uint i = get_global_id(0);
    const lanes_t e = (lanes_t)((real)eta[i]);
    const lanes_t r = fresnel_dielectric((lanes_t)((real)cos_i[i]), e);
    const lanes_t c2 = cos_t_squared((lanes_t)((real)cos_i[i]), e);
    out[2 * i] = (float)r.s0;
    out[2 * i + 1] = (float)c2.s0;
}

/* sin_turn, cos_turn and pow_positive (kernels/common.cl) for (u, x, e) triples, as one value
 * (real) and across the lanes (lanes_t: the vector built-ins): out = (sin, cos, x^e) of each, six
 * values per probe. */
__kernel void probe_maths(__global const float* in, __global float* out) {
    const uint i = get_global_id(0);
    const real u = (real)in[3 * i], x = (real)in[3 * i + 1], e = (real)in[3 * i + 2];
    const lanes_t ul = (lanes_t)(u), xl = (lanes_t)(x);
    __global float* o = out + 6 * i;
    o[0] = (float)sin_turn(u);
    o[1] = (float)cos_turn(u);
    o[2] = (float)pow_positive(x, e);
    o[3] = (float)sin_turn(ul).s5;
    o[4] = (float)cos_turn(ul).s5;
    o[5] = (float)pow_positive(xl, (lanes_t)(e)).s5;
}

/* Conductor reflectance for (cos_i, n, k) triples: out = R per probe. */
__kernel void probe_fresnel_conductor(__global const float* cos_i, __global const float* n, __global const float* k,
                                      __global float* out) {
    const uint i = get_global_id(0);
    out[i] = (float)fresnel_conductor((lanes_t)((real)cos_i[i]), (lanes_t)((real)n[i]), (lanes_t)((real)k[i])).s0;
}

/* Thin-film reflectance for (cos_i, n1, n2, n3, k3, 2 pi d / lambda) per probe: out = R. */
__kernel void probe_film(__global const float* in, __global float* out) {
    const uint i = get_global_id(0);
    __global const float* p = in + 6 * i;
    const lanes_t r = film_reflectance((lanes_t)((real)p[0]), (lanes_t)((real)p[1]), (lanes_t)((real)p[2]),
                                       (lanes_t)((real)p[3]), (lanes_t)((real)p[4]), (lanes_t)((real)p[5]));
    out[i] = (float)r.s0;
}

/* The film's transmitted s-p phase, atan2 of film_transmission_phase (inputs as probe_film's, k3 unused). */
__kernel void probe_film_transmission_phase(__global const float* in, __global float* out) {
    const uint i = get_global_id(0);
    __global const float* p = in + 6 * i;
    const clanes_t u = film_transmission_phase((lanes_t)((real)p[0]), (lanes_t)((real)p[1]), (lanes_t)((real)p[2]),
                                               (lanes_t)((real)p[3]), (lanes_t)((real)p[5]));
    out[i] = (float)atan2(u.im.s0, u.re.s0);
}

/* Spectrum row `row` of the table at lane group 0 (16 floats). */
__kernel void probe_spectrum_row(ST_RENDER_PARAMS, const uint row, __global float* out) {
    const uint lanes = frame->lane_groups * ST_LANE_WIDTH;
    vstore16(convert_float16(spectrum_lanes(spectra, lanes, row, 0)), 0, out);
}

/* Follows the transmitted branch only, for wavelength lane `lane`, through at most 16 dielectric
 * interfaces, and returns per probe (final direction xyz, status): status 0 the ray left the scene,
 * 1 it met total internal reflection (and stops there), 2 it hit a non-dielectric. */
__kernel void probe_transmitted(ST_RENDER_PARAMS, __global const float* origins, __global const float* directions,
                                const uint lane, __global float* out) {
    ST_PROBE_SCENE;
    const uint i = get_global_id(0);
    Ray ray = {load_real3(origins + 4 * i), normalize(load_real3(directions + 4 * i))};
    float status = 0;
    for (int k = 0; k < 16; ++k) {
        Hit hit;
        intersect_scene(&sc, &ray, INFINITY, true, &hit);
        if (!hit_something(&hit)) break;
        Surface s;
        surface_at(&sc, &ray, &hit, true, &s);
        if (s.mat->kind != ST_MATERIAL_DIELECTRIC) {
            status = 2;
            break;
        }
        /* The renderer's own interface: its indices, angles and refraction. */
        const Interface it = dielectric_interface(&sc, s.mat, &s, &ray, 0);
        const real c2 = lane_of(it.c2, lane);
        if (c2 <= 0) {
            status = 1;
            break;
        }
        ray.direction = refracted_direction(ray.direction, s.n, it.cos_i, lane_of(it.eta, lane), sqrt(c2));
        ray.origin = offset_ray_origin(s.p, s.scale, -s.nf);
    }
    vstore4((float4)((float)ray.direction.x, (float)ray.direction.y, (float)ray.direction.z, status), i, out);
}

/* Samples the scattering model (kernels/bsdf.cl) of material kind `kind` with constant lanes
 * (reflect, transmit, specular transmittance, lobe weight, exponent in parts) once per work-item, for arriving
 * direction wi about normal n: out = (wo, f |cos| / pdf of lane 0, delta, scatter_pdf(wo), 0, 0)
 * per sample. */
__kernel void probe_scatter_sample(const uint kind, const float4 parts, const float exponent, const float4 wi,
                                   const float4 n, const uint seed, __global float* out) {
    const uint i = get_global_id(0);
    const uint h = hash_combine(hash_u32(i), seed);
    const real u0 = u32_to_unit(hash_combine(h, 1u)), u1 = u32_to_unit(hash_combine(h, 2u)), u2 = u32_to_unit(hash_combine(h, 3u));
    Scatter s;
    s.reflect = (lanes_t)((real)parts.x);
    s.transmit = (lanes_t)((real)parts.y);
    s.specular_transmittance = (lanes_t)((real)parts.z);
    s.lobe = (real)parts.w;
    s.exponent = (real)exponent;
    s.retro = kind == ST_MATERIAL_RETROREFLECTIVE;
    scatter_choose_by_weight(&s);
    const real3 d = normalize((real3)(wi.x, wi.y, wi.z)), nn = normalize((real3)(n.x, n.y, n.z));
    real3 wo;
    int delta;
    const lanes_t w = scatter_sample(&s, d, nn, u0, u1, u2, &wo, &delta);
    const real pdf = delta ? REAL(0.0) : scatter_pdf(&s, d, wo, nn);
    vstore8((float8)((float)wo.x, (float)wo.y, (float)wo.z, (float)lane_of(w, 0), delta ? 1.f : 0.f, (float)pdf, 0.f, 0.f),
            i, out);
}

/* Both ray widths on the same rays, lane for lane: 16 rays per work-item traced as one packet and
 * one by one. Per ray and width (22 floats each, width 16 first): t (-1: a miss), the shape or
 * 1000 + the triangle met, the surface point, the geometric and shading normals facing the ray,
 * the offset origin above the surface, the mirror direction, the refracted direction at eta 1/1.5
 * (0 under total internal reflection), whether anything lies closer than half the hit's distance
 * (it must not), and the texture coordinates. */
inline void probe_width_record(__global float* o, real t, int id, real3 p, real3 nf, real3 n, real3 off, real3 mir,
                               real3 refr, bool blocked, real tex_u, real tex_v) {
    const real3 v[6] = {p, nf, n, off, mir, refr};
    o[0] = (float)t;
    o[1] = (float)id;
    for (int k = 0; k < 6; ++k) {
        o[2 + 3 * k] = (float)v[k].x;
        o[3 + 3 * k] = (float)v[k].y;
        o[4 + 3 * k] = (float)v[k].z;
    }
    o[19] = blocked ? 1.f : 0.f;
    o[20] = (float)tex_u;
    o[21] = (float)tex_v;
}

/* Rays 16 g to 16 g + 15 of the probe's origins and directions, as one packet. */
inline Ray_x16 probe_packet(__global const float* origins, __global const float* directions, uint g) {
    Ray_x16 rays;
    for (uint l = 0; l < 16; ++l) {
        set_lane3(&rays.origin, l, load_real3(origins + 4 * (16 * g + l)));
        set_lane3(&rays.direction, l, normalize(load_real3(directions + 4 * (16 * g + l))));
    }
    return rays;
}

__kernel void probe_widths(ST_RENDER_PARAMS, __global const float* origins, __global const float* directions,
                           __global float* out) {
    ST_PROBE_SCENE;
    const uint g = get_global_id(0);
    const Ray_x16 rays = probe_packet(origins, directions, g);
    const lanes_t eta = (lanes_t)(REAL(1.0) / REAL(1.5));
    Hit_x16 h16;
    intersect_scene_x16(&sc, &rays, (lanes_t)(INFINITY), (lmask_t)(-1), &h16);
    const lmask_t met = hit_something_x16(&h16);
    Surface_x16 s16;
    surface_at_x16(&sc, &rays, &h16, met, &s16);
    const lanes_t cos16 = -dot3(rays.direction, s16.n), c2_16 = cos_t_squared(cos16, eta);
    const lanes3 refr16 = select3(lanes3_of((real3)(0)),
                                  refracted_direction_x16(rays.direction, s16.n, cos16, eta, sqrt(fmax(c2_16, (lanes_t)(0)))),
                                  c2_16 > 0);
    const lanes3 mir16 = mirror_direction_x16(rays.direction, s16.n);
    const lanes3 off16 = offset_ray_origin_x16(s16.p, s16.scale, s16.nf);
    const lmask_t blocked16 = occluded_x16(&sc, &rays, h16.t * REAL(0.5), met);
    for (uint l = 0; l < 16; ++l) {
        __global float* o = out + (size_t)(16 * g + l) * 44;
        const bool m = mask_of(met, l);
        const int id = lint_of(h16.triangle, l) >= 0 ? 1000 + lint_of(h16.triangle, l) : lint_of(h16.shape, l);
        probe_width_record(o, m ? lane_of(h16.t, l) : REAL(-1.0), id, lane3_of(s16.p, l), lane3_of(s16.nf, l),
                           lane3_of(s16.n, l), lane3_of(off16, l), lane3_of(mir16, l), lane3_of(refr16, l), mask_of(blocked16, l),
                           lane_of(s16.u, l), lane_of(s16.v, l));
        const Ray r = ray_of_lane(&rays, l);
        Hit h;
        intersect_scene(&sc, &r, INFINITY, true, &h);
        if (!hit_something(&h)) {
            probe_width_record(o + 22, REAL(-1.0), -1, (real3)(0), (real3)(0), (real3)(0), (real3)(0), (real3)(0), (real3)(0), false, 0, 0);
            continue;
        }
        Surface s;
        surface_at(&sc, &r, &h, true, &s);
        const real c = -dot(r.direction, s.n), c2 = lane_of(cos_t_squared((lanes_t)(c), eta), 0);
        const real3 refr = c2 > 0 ? refracted_direction(r.direction, s.n, c, lane_of(eta, 0), sqrt(c2)) : (real3)(0);
        probe_width_record(o + 22, h.t, h.triangle >= 0 ? 1000 + h.triangle : h.shape, s.p, s.nf, s.n,
                           offset_ray_origin(s.p, s.scale, s.nf), mirror_direction(r.direction, s.n), refr,
                           occluded(&sc, &r, h.t * REAL(0.5), true), s.u, s.v);
    }
}

#ifdef ST_HAS_MESH
/* The wide BVH against every leaf block in turn, on the same rays: 16 rays per work-item, traced
 * as one packet, one by one, and one by one over all blocks with no tree. Per ray 8 floats: t
 * (-1: a miss) and the triangle of each of the three, then whether the shadow-ray test finds a
 * blocker before 1.0001 t (it must) and before 0.9999 t (it must not), at width 1 and 16 (the
 * last two as 0/1 pairs packed: 1 + 2 * blocked early). */
__kernel void probe_mesh_traversal(ST_RENDER_PARAMS, __global const float* origins, __global const float* directions,
                                   const uint block_count, __global float* out) {
    ST_PROBE_SCENE;
    const uint g = get_global_id(0);
    const Ray_x16 rays = probe_packet(origins, directions, g);
    Hit_x16 h16 = no_hit_x16((lanes_t)(INFINITY));
    intersect_mesh_x16(&sc, &rays, (lmask_t)(-1), &h16, false);
    const lmask_t met16 = ST_LMASK(h16.triangle >= 0);
    Hit_x16 near16 = no_hit_x16(h16.t * REAL(1.0001)), early16 = no_hit_x16(h16.t * REAL(0.9999));
    intersect_mesh_x16(&sc, &rays, met16, &near16, true);
    intersect_mesh_x16(&sc, &rays, met16, &early16, true);
    for (uint l = 0; l < 16; ++l) {
        __global float* o = out + (size_t)(16 * g + l) * 8;
        const Ray r = ray_of_lane(&rays, l);
        Hit h = no_hit(INFINITY), all = no_hit(INFINITY);
        intersect_mesh(&sc, &r, 1, &h, false);
        const Traversal tr = traversal_of(&r, 1);
        for (uint b = 0; b < block_count; ++b) intersect_block(&sc, &r, &tr, sc.blocks + b, 1, &all);
        Hit near = no_hit(h.t * REAL(1.0001)), early = no_hit(h.t * REAL(0.9999));
        if (h.triangle >= 0) {
            intersect_mesh(&sc, &r, 1, &near, true);
            intersect_mesh(&sc, &r, 1, &early, true);
        }
        o[0] = lint_of(h16.triangle, l) >= 0 ? (float)lane_of(h16.t, l) : -1.f;
        o[1] = (float)lint_of(h16.triangle, l);
        o[2] = h.triangle >= 0 ? (float)h.t : -1.f;
        o[3] = (float)h.triangle;
        o[4] = all.triangle >= 0 ? (float)all.t : -1.f;
        o[5] = (float)all.triangle;
        o[6] = (float)((near.triangle >= 0 ? 1 : 0) + 2 * (early.triangle >= 0 ? 1 : 0));
        o[7] = (float)((lint_of(near16.triangle, l) >= 0 ? 1 : 0) + 2 * (lint_of(early16.triangle, l) >= 0 ? 1 : 0));
    }
}
#endif

/* The nearest shape by the blocks of eight (intersect_scene at width 1) and by every shape tested
 * alone (intersect_shape), on the same rays: per ray (t, shape) of each, t = -1 for a miss. */
__kernel void probe_shape_blocks(ST_RENDER_PARAMS, __global const float* origins, __global const float* directions,
                                 __global float* out) {
    ST_PROBE_SCENE;
    const uint i = get_global_id(0);
    const Ray ray = {load_real3(origins + 4 * i), normalize(load_real3(directions + 4 * i))};
    Hit h;
    intersect_scene(&sc, &ray, INFINITY, true, &h);
    real best = INFINITY;
    int shape = -1;
    for (uint k = 0; k < sc.frame->shape_count; ++k) {
        int face = -1;
        const real t = intersect_shape(&sc, sc.shapes + k, &ray, best, &face);
        if (t > 0) {
            best = t;
            shape = (int)k;
        }
    }
    out[4 * i] = h.shape >= 0 ? (float)h.t : -1.f;
    out[4 * i + 1] = (float)h.shape;
    out[4 * i + 2] = shape >= 0 ? (float)best : -1.f;
    out[4 * i + 3] = (float)shape;
}

/* Directions drawn by the environment map's importance (environment_sample) for given (u1, u2):
 * the direction, the density it was drawn with, and the density environment_pdf gives it back
 * (6 floats per probe). */
__kernel void probe_environment_sample(ST_RENDER_PARAMS, __global const float* u, __global float* out) {
    ST_PROBE_SCENE;
    const uint i = get_global_id(0);
    real pdf;
    const real3 d = environment_sample(frame, sc.environment, (real)u[2 * i], (real)u[2 * i + 1], &pdf);
    const real back = environment_pdf(frame, sc.environment, d);
    out[6 * i] = (float)d.x;
    out[6 * i + 1] = (float)d.y;
    out[6 * i + 2] = (float)d.z;
    out[6 * i + 3] = (float)pdf;
    out[6 * i + 4] = (float)back;
    out[6 * i + 5] = 0.f;
}
