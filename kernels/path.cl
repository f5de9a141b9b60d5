/* The path integrator: an unbiased spectral path tracer. From the camera it samples one direction
 * per bounce (by the scattering model at Lambert, checker, glossy, retro-reflective and
 * thin-sheet surfaces, kernels/bsdf.cl; the specular direction at mirrors; reflection or
 * refraction by Fresnel probability at dielectrics), adds emission where a path hits an emitter,
 * and at every scattering vertex adds next-event estimation: to every point light (a delta light
 * can only be reached that way, so nothing is counted twice) and to one emitting surface, weighted
 * against the scattering's own sampling by multiple importance sampling. Russian roulette after
 * three bounces, on the throughput with the eta^2 radiance factor taken out. Lanes share one path
 * until a dispersive interface; there the reflected branch stays shared and every lane's refracted
 * ray continues on a branch of its own (no hero wavelength). The scene's ambient term belongs to
 * the lecture's Phong model and is not used here: the background is the environment. */
#include "camera.cl"
#include "transport.cl"
#include "bsdf.cl"
#include "lights.cl"

/* A camera path's branch k of sample s draws from random stream s * 0x9e3779b9 + k of its pixel's
 * pattern (kernels/transport.cl, stream_random). */
#define ST_PATH_STREAM(sample_index, branch) ((sample_index) * 0x9e3779b9u + (branch))

/* Direct light from every point light at a scattering point: the sum over the unshadowed lights of
 * f I/d^2 |cos|, lights behind the surface included when it transmits. wi is the arriving direction. */
inline lanes_t point_lights_direct(const SceneRefs* sc, const Scatter* bs, uint group, const Surface* s, real3 wi,
                                   uint* rays) {
    lanes_t out = (lanes_t)(0);
#ifdef ST_HAS_POINT_LIGHT
    const bool both_sides = scatter_transmits(bs);
    for (uint i = 0; i < sc->frame->point_light_count; ++i) {
        real3 l;
        real ln;
        const lanes_t ii = point_light_arriving(sc, i, s->p, s->nf, s->n, both_sides, group, &l, &ln, rays);
        if (max_lane(ii) > 0) out += ii * scatter_f(bs, wi, l, s->n) * fabs(ln);
    }
#endif
    return out;
}

/* The power heuristic (Veach 1995, beta = 2) for a sample of density a against b. */
/* Computed from the ratio of the smaller density to the larger: squaring a density first
 * overflows float for a grazing or distant emitter (a pdf beyond 1.8e19), and inf / inf is NaN. */
inline real power_heuristic(real a, real b) {
    if (!(a > 0)) return 0;
    if (!(b > 0)) return 1;
    if (a >= b) {
        const real r = b / a;
        return REAL(1.0) / (REAL(1.0) + r * r);
    }
    const real r = a / b;
    return r * r / (REAL(1.0) + r * r);
}

/* The MIS weight of emission found by the path's own sampled direction: 1 after the camera or a
 * specular interaction, or when the emitter is not one next-event estimation samples. Straight
 * passes since the last scattering vertex do not bend the ray, so the densities are those of that
 * vertex, at the whole distance from it (next-event estimation crosses the same passes). */
inline real emission_mis_weight(const SceneRefs* sc, __global const StEmitter* emitters,
                                __global const uint* shape_emitter, const Hit* hit, const Surface* s, const Branch* b) {
    if (!(b->cam.last_pdf > 0) || hit->shape < 0 || shape_emitter[hit->shape] == 0) return 1;
    __global const StEmitter* e = emitters + (shape_emitter[hit->shape] - 1);
    const real d = b->cam.transmitted_distance + hit->t;
    const real light = emitter_pdf(sc, e, d * d, dot(s->nf, b->ray.direction));
    return power_heuristic(b->cam.last_pdf, light);
}

/* Next-event estimation to one emitter chosen uniformly, a point on it chosen uniformly by area,
 * weighted against the scattering's own sampling by the power heuristic. */
inline lanes_t emitters_direct(const SceneRefs* sc, __global const StEmitter* emitters, const Scatter* bs, uint group,
                               const Surface* s, real3 wi, uint pattern, uint stream, uint dim, uint* rays) {
    const uint count = sc->frame->emitter_count;
    if (count == 0) return (lanes_t)(0);
    const uint k = min((uint)(stream_random(pattern, stream, dim) * (real)count), count - 1);
    __global const StEmitter* e = emitters + k;
    __global const StShape* shape = sc->shapes + e->shape;
    real3 y, ny;
    emitter_point(shape, stream_random(pattern, stream, dim + 1), stream_random(pattern, stream, dim + 2), &y, &ny);
    const bool front = dot(y - s->p, s->nf) > 0;
    if (!front && !scatter_transmits(bs)) return (lanes_t)(0);
    const Segment shadow = segment_to(s->p, front ? s->nf : -s->nf, y);
    const real3 l = shadow.ray.direction;
    const real cos_x = dot(l, s->n);
    if (!(fabs(cos_x) > 0) || (cos_x > 0) != (dot(l, s->nf) > 0)) return (lanes_t)(0);
    const real cos_l = dot(ny, l);
    if (cos_l == 0) return (lanes_t)(0);
    /* Stops short of the emitter, which must not shadow itself. */
    const lanes_t through = connect(sc, &shadow, shadow.dist * REAL(0.9999), group, rays);
    if (!(max_lane(through) > 0)) return (lanes_t)(0);
    const real light = emitter_pdf(sc, e, shadow.dist2, cos_l);
    const real bsdf = scatter_pdf(bs, wi, l, s->n);
    const lanes_t le = spectrum_lanes(sc->spectra, sc->lanes, e->radiance, group) *
                       emission_cone(sc->materials + shape->material, fabs(cos_l));
    return scatter_f(bs, wi, l, s->n) * le * through * (fabs(cos_x) / light * power_heuristic(light, bsdf));
}

/* The light a camera branch finds by its own direction at surface s, added to *radiance: an
 * emitter's (true: the path ends there) or a glowing Lambert surface's (found before any bounce
 * limit: next-event estimation at the vertex before counted its share of the same paths). */
inline bool path_found_emission(const SceneRefs* sc, __global const StEmitter* emitters, __global const uint* shape_emitter,
                                const Branch* b, const Hit* hit, const Surface* s, uint group, lanes_t* radiance) {
#ifdef ST_HAS_EMISSIVE
    if (s->mat->kind == ST_MATERIAL_EMISSIVE) {
        *radiance += b->weight * spectrum_lanes(sc->spectra, sc->lanes, emissive_radiance_row(s->mat), group) *
                     (emission_mis_weight(sc, emitters, shape_emitter, hit, s, b) *
                      emission_cone(s->mat, -dot(b->ray.direction, s->nf)));
        return true;
    }
#endif
#if defined(ST_HAS_LAMBERT) && defined(ST_HAS_EMISSIVE)
    if (lambert_emits(s->mat))
        *radiance += b->weight * spectrum_lanes(sc->spectra, sc->lanes, lambert_emission_row(s->mat), group) *
                     emission_mis_weight(sc, emitters, shape_emitter, hit, s, b);
#endif
    return false;
}

/* A scattering vertex: next-event estimation to the point lights and one emitter, then the
 * direction sampled by the scattering model. False: the path ends. */
inline bool path_scatter(const SceneRefs* sc, __global const StEmitter* emitters, Branch* b, const Surface* s,
                         const Hit* hit, uint group, uint pattern, uint stream, uint dim, lanes_t* radiance, uint* rays) {
    if (b->diffuse_depth >= sc->frame->max_diffuse_depth) return false;
    const Scatter bs = material_scatter(sc, s->mat, s->p, s->nf, group);
    const real3 wi = b->ray.direction;
    *radiance += b->weight * point_lights_direct(sc, &bs, group, s, wi, rays);
    *radiance += b->weight * emitters_direct(sc, emitters, &bs, group, s, wi, pattern, stream, dim + 4, rays);
    real3 wo;
    bool delta;
    b->weight *= scatter_sample(&bs, wi, s->n, stream_random(pattern, stream, dim + 2), stream_random(pattern, stream, dim),
                                stream_random(pattern, stream, dim + 1), &wo, &delta);
    if (!leave_surface(b, s, wo, true)) return false;
    if (delta) {
        b->cam.transmitted_distance += hit->t; /* straight through: the last vertex's density still holds */
    } else {
        ++b->diffuse_depth;
        b->cam.last_pdf = scatter_pdf(&bs, wi, wo, s->n);
        b->cam.transmitted_distance = 0;
    }
    return true;
}

#ifdef ST_PACKETS
/* The lanes of a dispersive split, traced to their ends together (kernels/packet.cl): the same
 * steps as a branch in render_path, across the lanes, with each lane's scattering vertices run
 * by path_scatter as a one-lane branch. */
inline void path_packet(const SceneRefs* sc, __global const StEmitter* emitters, __global const uint* shape_emitter,
                        Packet* p, uint group, uint pattern, uint sample_index, lanes_t* radiance, uint* rays) {
    for (uint dim = 0; any(branch_live_x16(p)); dim += 8) {
        const uint16 streams = ST_PATH_STREAM(sample_index, p->branch);
        Hit_x16 hit;
        Surface_x16 ps;
        if (!any(camera_next_surface_x16(sc, p, group, &hit, &ps, rays, radiance))) return;
#ifdef ST_HAS_EMISSIVE
        for (uint bits = lane_bits(branch_live_x16(p)); bits;) {
            const uint l = next_lane(&bits);
            const Surface s = packet_surface_lane(sc, &ps, l);
            if (s.mat->kind != ST_MATERIAL_EMISSIVE && !lambert_emits(s.mat)) continue;
            const Branch b = packet_lane(p, l);
            const Hit h = packet_hit_lane(&hit, l);
            if (path_found_emission(sc, emitters, shape_emitter, &b, &h, &s, group, radiance)) set_lane(&p->weight, l, 0);
        }
#endif
        if (p->depth >= sc->frame->max_depth) return;
        survives_roulette_x16(p, p->cam.eta_scale, REAL(1.0), pattern, streams, dim + 3, branch_live_x16(p));
        ++p->depth;
        lint_t todo = ST_IMASK(branch_live_x16(p));
        while (any(todo)) {
            uint m;
            const lint_t in = next_material_group(&todo, &ps, &m);
            MaterialRef mat = sc->materials + m;
            if (scatters(mat->kind)) {
                for (uint bits = lane_bits(ST_LMASK(in)); bits;) {
                    const uint l = next_lane(&bits);
                    Branch b = packet_lane(p, l);
                    const Surface s = packet_surface_lane(sc, &ps, l);
                    const Hit h = packet_hit_lane(&hit, l);
                    const bool on = path_scatter(sc, emitters, &b, &s, &h, group, pattern,
                                                 ST_PATH_STREAM(sample_index, b.branch), dim, radiance, rays);
                    packet_store_lane(p, l, &b, on);
                }
                continue;
            }
            const lmask_t inl = ST_LMASK(in);
            p->cam.last_pdf = select(p->cam.last_pdf, (lanes_t)(0), inl);
#ifdef ST_HAS_MIRROR
            if (mat->kind == ST_MATERIAL_MIRROR) {
                reflect_at_mirror_x16(sc, p, &ps, mat, group, inl);
                continue;
            }
#endif
            if (mat->kind == ST_MATERIAL_DIELECTRIC) {
                const Interface_x16 it = dielectric_interface_x16(sc, mat, &ps, &p->ray, group);
                choose_fresnel_x16(p, &it, &ps, stream_random_x16(pattern, streams, dim + 2), true, inl);
                continue;
            }
            p->weight = select(p->weight, (lanes_t)(0), inl); /* not rendered here (the host rejects it) */
        }
    }
}
#endif

__kernel void render_path(ST_RENDER_PARAMS) {
    const WorkItem w = work_item(frame, sampling);
    if (!w.active) return;
    const uint group = w.group, lanes = w.lanes;
    const SceneRefs sc = ST_SCENE_REFS(lanes);
    __global StCounters* counter = counters + get_global_id(0);
    /* Independent streams per pixel, half and sample, shared by the lane groups (each group's
     * estimate is unbiased on its own; sharing makes a render independent of how lanes are grouped). */
    const uint pattern = pixel_pattern(frame, w.pixel, sample_index);

    Branch stack[ST_BRANCH_STACK];
    stack[0] = camera_branch(frame, w.pixel, group, sample_index, subpixel);
    int top = 1;
    uint next_branch = 1;

    lanes_t radiance = (lanes_t)(0);
    uint rays = 0;
    while (top > 0) {
        Branch b = stack[--top];
        for (uint dim = 0;; dim += 8) {
            const uint stream = ST_PATH_STREAM(sample_index, b.branch);
            Hit hit;
            Surface s;
            if (!camera_next_surface(&sc, &b, group, &hit, &s, &rays, &radiance)) break;
            __global const StMaterial* mat = s.mat;
            if (path_found_emission(&sc, emitters, shape_emitter, &b, &hit, &s, group, &radiance)) break;
            if (b.depth >= frame->max_depth) break;
            /* Russian roulette, on the throughput without the eta^2 radiance factor. */
            if (!survives_roulette(&b, b.cam.eta_scale, REAL(1.0), pattern, stream, dim + 3, true)) break;
            ++b.depth;
            if (scatters(mat->kind)) {
                if (path_scatter(&sc, emitters, &b, &s, &hit, group, pattern, stream, dim, &radiance, &rays)) continue;
                break;
            }
#ifdef ST_HAS_MIRROR
            if (mat->kind == ST_MATERIAL_MIRROR) {
                b.cam.last_pdf = 0;
                reflect_at_mirror(&sc, &b, &s, s.mat, group, true);
                continue;
            }
#endif
#ifdef ST_HAS_DIELECTRIC
            if (mat->kind == ST_MATERIAL_DIELECTRIC) {
                b.cam.last_pdf = 0;
                Packet split;
                if (cross_dielectric(stack, &top, &next_branch, &b, &sc, &s, group, pattern, stream, dim + 2, true, counter,
                                     &split) == ST_CROSSED)
                    continue;
#ifdef ST_PACKETS
                path_packet(&sc, emitters, shape_emitter, &split, group, pattern, sample_index, &radiance, &rays);
#endif
                break;
            }
#endif
            break; /* a material this integrator does not render (the host rejects them) */
        }
    }
    accumulate(frame, &w, sample_index, radiance, rays, accum, batches, xyz_rows, counter);
}


/* The auxiliary images (--aov) come from the same program, built with the same features. */
#include "aov.cl"
