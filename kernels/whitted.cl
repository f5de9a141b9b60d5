/* The whitted integrator: deterministic given its seed. One work-item traces one camera sample of
 * one pixel for one lane group (16 wavelengths). At mirrors the path reflects; at dielectrics it
 * follows both the reflected and the refracted branch, weighted by Fresnel, up to max_depth
 * interactions, keeping the branches it has not followed yet on a small stack. The first
 * non-specular hit is shaded locally (with shadow rays) or adds its emission; a mixed transmitter
 * is shaded and also followed straight through, weighted by its specular transmittance. No two work-items write the same memory (camera.cl), so repeated renders are
 * bit-identical.
 *
 * Lanes: while a path meets only non-dispersive interfaces, its 16 lanes share one ray. At a
 * dispersive interface the reflected branch stays shared (reflection does not depend on the
 * index), and the lanes' refracted rays go on together as a packet (kernels/packet.cl), which
 * makes a reflected packet of its own at every later dielectric: no lane is dropped for a "hero"
 * wavelength. */
#include "camera.cl"
#include "shading.cl"
#include "transport.cl"
#include "packet_diffuse.cl"

/* The light leaving a non-specular surface towards the viewer (shade_local), and whether the
 * branch goes on straight through a mixed transmitter (weighted by its specular transmittance). */
inline bool whitted_shade(const SceneRefs* sc, Branch* b, const Surface* s, uint group, real min_weight,
                          lanes_t* radiance, uint* rays) {
    *radiance += b->weight * shade_local(sc, s->mat, group, s->p, s->nf, s->n, -b->ray.direction, rays);
#ifdef ST_HAS_SPECULAR_TRANSMISSION
    if (has_specular_transmission(s->mat) && b->depth < sc->frame->max_depth) {
        b->weight *= spectrum_lanes(sc->spectra, sc->lanes, sheet_specular_transmittance_row(s->mat), group);
        b->ray.origin = offset_ray_origin(s->p, -s->nf);
        ++b->depth;
        return max_lane(b->weight) > min_weight;
    }
#endif
    return false;
}

/* Emission seen directly: true, the branch ends there. */
inline bool whitted_emission(const SceneRefs* sc, const Branch* b, const Surface* s, uint group, lanes_t* radiance) {
#ifdef ST_HAS_EMISSIVE
    if (s->mat->kind == ST_MATERIAL_EMISSIVE) {
        *radiance += b->weight * spectrum_lanes(sc->spectra, sc->lanes, emissive_radiance_row(s->mat), group) *
                     emission_cone(s->mat, -dot(b->ray.direction, s->nf));
        return true;
    }
#endif
    return false;
}

#ifdef ST_PACKETS
#ifndef ST_PACKET_STACK
#define ST_PACKET_STACK 8
#endif
/* A dielectric across the lanes in `in`, both ways, weighted by Fresnel: the reflected lanes join
 * this step's reflected packet; under total internal reflection a lane is all reflected. */
inline void whitted_packet_dielectric(const SceneRefs* sc, Packet* p, Packet* refl, const Surface_x16* ps, MaterialRef mat,
                                      uint group, lmask_t inl) {
    const Interface_x16 it = dielectric_interface_x16(sc, mat, ps, &p->ray, group);
    refl->weight = select(refl->weight, p->weight * it.fr, inl);
    refl->ray.direction = select3(refl->ray.direction, mirror_direction_x16(p->ray.direction, ps->n), inl);
    refl->ray.origin = select3(refl->ray.origin, offset_ray_origin_x16(ps->p, ps->nf), inl);
    const lanes_t t = select((lanes_t)(0), transmitted(p->weight, it.fr, it.eta, true), it.c2 > 0);
    p->ray.direction = select3(p->ray.direction, refracted_x16(p, ps, &it), inl);
    p->ray.origin = select3(p->ray.origin, offset_ray_origin_x16(ps->p, neg3(ps->nf)), inl);
    p->weight = select(p->weight, t, inl);
}

/* shade_local (shading.cl) across the lanes in `in` of a plain diffuse surface: emission, ambient
 * and point lights (for the lanes that arrive above the shading normal), towards each lane's
 * viewer per unit weight. */
inline lanes_t whitted_packet_diffuse(const SceneRefs* sc, const Packet* p, const Surface_x16* ps, MaterialRef mat,
                                      uint group, lmask_t inl, uint* rays) {
    const lanes_t rho = packet_diffuse_reflectance(sc, mat, ps, group);
    lanes_t out = (lanes_t)(0);
#if defined(ST_HAS_LAMBERT) && defined(ST_HAS_EMISSIVE)
    if (lambert_emits(mat)) out = spectrum_lanes(sc->spectra, sc->lanes, lambert_emission_row(mat), group);
#endif
#ifdef ST_HAS_AMBIENT
    if (sc->frame->ambient_spectrum != ST_NO_SPECTRUM)
        out += spectrum_lanes(sc->spectra, sc->lanes, sc->frame->ambient_spectrum, group) * rho;
#endif
#ifdef ST_HAS_POINT_LIGHT
    out += packet_point_lights(sc, ps, rho, group, inl & packet_arrives_above(p, ps), rays);
#endif
    return out;
}

/* Every other surface, per lane of `in`, as a one-lane branch: emission, or whitted_shade. */
inline void whitted_packet_lanes(const SceneRefs* sc, Packet* p, const Surface_x16* ps, lint_t in, uint group,
                                 real min_weight, lanes_t* radiance, uint* rays) {
    for (uint bits = lane_bits(ST_LMASK(in)); bits;) {
        const uint l = next_lane(&bits);
        Branch b = packet_lane(p, l);
        const Surface s = packet_surface_lane(sc, ps, l);
        bool on = false;
        if (!whitted_emission(sc, &b, &s, group, radiance)) on = whitted_shade(sc, &b, &s, group, min_weight, radiance, rays);
        packet_store_lane(p, l, &b, on);
    }
}

/* The lanes of a dispersive split (kernels/packet.cl), with every reflected packet they make
 * at later dielectrics, on a stack of their own. Non-specular surfaces are shaded per lane by
 * whitted_shade as one-lane branches. */
inline void whitted_packets(const SceneRefs* sc, const Packet* first, uint group, real min_weight, lanes_t* radiance,
                            uint* rays, __global StCounters* c) {
    Packet stack[ST_PACKET_STACK];
    int top = 0;
    stack[top++] = *first;
    while (top > 0) {
        Packet p = stack[--top];
        while (any(branch_live_x16(&p))) {
            Hit_x16 hit;
            Surface_x16 ps;
            if (!any(camera_next_surface_x16(sc, &p, group, &hit, &ps, rays, radiance))) break;
            Packet refl = p;
            refl.weight = (lanes_t)(0);
            const bool deep = p.depth >= sc->frame->max_depth;
            lint_t todo = ST_IMASK(branch_live_x16(&p));
            while (any(todo)) {
                uint m;
                const lint_t in = next_material_group(&todo, &ps, &m);
                const lmask_t inl = ST_LMASK(in);
                MaterialRef mat = sc->materials + m;
#ifdef ST_HAS_MIRROR
                if (mat->kind == ST_MATERIAL_MIRROR) {
                    if (deep) p.weight = select(p.weight, (lanes_t)(0), inl);
                    else reflect_at_mirror_x16(sc, &p, &ps, mat, group, inl);
                    continue;
                }
#endif
                if (mat->kind == ST_MATERIAL_DIELECTRIC) {
                    if (deep) {
                        p.weight = select(p.weight, (lanes_t)(0), inl);
                        continue;
                    }
                    whitted_packet_dielectric(sc, &p, &refl, &ps, mat, group, inl);
                    continue;
                }
#ifdef ST_HAS_EMISSIVE
                if (mat->kind == ST_MATERIAL_EMISSIVE) {
                    *radiance += packet_emitted(sc, &p, &ps, mat, group, inl);
                    p.weight = select(p.weight, (lanes_t)(0), inl);
                    continue;
                }
#endif
                if (plain_diffuse(mat)) {
                    *radiance += select((lanes_t)(0), p.weight * whitted_packet_diffuse(sc, &p, &ps, mat, group, inl, rays), inl);
                    p.weight = select(p.weight, (lanes_t)(0), inl);
                    continue;
                }
                whitted_packet_lanes(sc, &p, &ps, in, group, min_weight, radiance, rays);
            }
            /* Every lane still going took one interaction; branches below min_weight end. */
            ++p.depth;
            p.weight = select((lanes_t)(0), p.weight, p.weight > min_weight);
            refl.depth = p.depth;
            refl.weight = select((lanes_t)(0), refl.weight, refl.weight > min_weight);
            if (any(branch_live_x16(&refl))) {
                if (top < ST_PACKET_STACK) stack[top++] = refl;
                else c->dropped += 1;
            }
        }
    }
}
#endif

__kernel void render_whitted(ST_RENDER_PARAMS) {
    const WorkItem w = work_item(frame, sampling);
    if (!w.active) return;
    const uint group = w.group, lanes = w.lanes;
    const SceneRefs sc = ST_SCENE_REFS(lanes);
    __global StCounters* counter = counters + get_global_id(0);

    Branch stack[ST_BRANCH_STACK];
    int top = 0;
    stack[top] = camera_branch(frame, w.pixel, group, sample_index, subpixel);
    ++top;
    const real min_weight = (real)frame->prune_throughput;

    lanes_t radiance = (lanes_t)(0);
    uint rays = 0;
    while (top > 0) {
        Branch b = stack[--top];
        for (;;) {
            Hit hit;
            Surface s;
            if (!camera_next_surface(&sc, &b, group, &hit, &s, &rays, &radiance)) break;
            __global const StMaterial* mat = s.mat;
            if (whitted_emission(&sc, &b, &s, group, &radiance)) break;
#ifdef ST_HAS_MIRROR
            if (mat->kind == ST_MATERIAL_MIRROR) {
                if (b.depth >= frame->max_depth) break;
                reflect_at_mirror(&sc, &b, &s, s.mat, group, true);
                ++b.depth;
                if (!(max_lane(b.weight) > min_weight)) break;
                continue;
            }
#endif
#ifdef ST_HAS_DIELECTRIC
            if (mat->kind == ST_MATERIAL_DIELECTRIC) {
                if (b.depth >= frame->max_depth) break;
                const Interface it = dielectric_interface(&sc, mat, &s, &b.ray, group);
                /* Reflection: one shared ray, weighted per lane. */
                const Branch refl = reflected_branch(&b, &it, &s, 1);
                push_branch(stack, &top, &refl, min_weight, counter);
#ifdef ST_HAS_DISPERSION
                if (b.lane < 0 && (mat->flags & ST_MATERIAL_DISPERSIVE)) {
#if defined(ST_PACKETS)
                    /* Dispersive: the lanes refract each in its own direction, as one packet. */
                    ++b.depth;
                    uint next_branch = 0;
                    const Packet split = split_to_packet(&b, &it, &s, true, min_weight, &next_branch, counter);
                    if (any(branch_live_x16(&split))) whitted_packets(&sc, &split, group, min_weight, &radiance, &rays, counter);
                    break;
#elif defined(ST_DISPERSION_HERO)
                    counter->splits += 1;
                    keep_hero_lane(&b, &it, stream_random(pixel_pattern(frame, w.pixel, sample_index), ST_HERO_STREAM, b.depth), counter);
#endif
                }
#endif
                /* Transmission: the radiance scales by (eta_i / eta_t)^2 (the camera side over the
                 * light side). One index for the whole branch: lane l's when it carries one lane.
                 * Under total internal reflection the reflected branch is all. */
                const uint l = b.lane >= 0 ? (uint)b.lane : 0u;
                const real c2l = lane_of(it.c2, l);
                if (c2l <= 0) break;
                b.weight = transmitted(b.weight, it.fr, it.eta, true);
                b.ray.origin = offset_ray_origin(s.p, -s.nf);
                b.ray.direction = refracted_direction(b.ray.direction, s.n, it.cos_i, lane_of(it.eta, l), sqrt(c2l));
                ++b.depth;
                if (!(max_lane(b.weight) > min_weight)) break;
                continue;
            }
#endif
            if (whitted_shade(&sc, &b, &s, group, min_weight, &radiance, &rays)) continue;
            break;
        }
    }

    accumulate(frame, &w, sample_index, radiance, rays, accum, batches, xyz_rows, counter);
}


/* The auxiliary images (--aov) come from the same program, built with the same features. */
#include "aov.cl"
