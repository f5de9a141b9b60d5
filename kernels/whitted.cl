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
#include "lights.cl"

#define ST_RAY_WIDTH 1
#include "width/define.cl"
#include "width/whitted.cl"
#include "width/undef.cl"

#ifdef ST_PACKETS
#define ST_RAY_WIDTH 16
#include "width/define.cl"
#include "width/whitted.cl"
#include "width/undef.cl"

#ifndef ST_PACKET_STACK
#define ST_PACKET_STACK 8
#endif

/* The lanes of a dispersive split (kernels/packet.cl), with every reflected packet they make at
 * later dielectrics, on a stack of their own: the steps of a branch in render_whitted, for each
 * group of lanes that met one material. */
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
            Packet refl;
            refl.weight = (lanes_t)(0);
            bool reflects = false; /* refl is made at the first dielectric */
            const bool deep = p.depth >= sc->frame->max_depth;
            for (lint_t todo = ST_IMASK(branch_live_x16(&p)); any(todo);) {
                uint m;
                const lmask_t in = ST_LMASK(next_material_group(&todo, &ps, &m));
                MaterialRef mat = sc->materials + m;
                if (mat->kind == ST_MATERIAL_MIRROR || mat->kind == ST_MATERIAL_DIELECTRIC) {
                    if (deep) {
                        p.weight = select(p.weight, (lanes_t)(0), in);
                    } else if (mat->kind == ST_MATERIAL_MIRROR) {
                        reflect_at_mirror_x16(sc, &p, &ps, mat, group, in);
                    } else {
                        /* both ways, weighted by Fresnel: the reflected lanes join this step's reflected packet */
                        const Interface_x16 it = dielectric_interface_x16(sc, mat, &ps, &p.ray, group);
                        if (!reflects) {
                            refl = p;
                            refl.weight = (lanes_t)(0);
                            reflects = true;
                        }
                        take_reflection_x16(&refl, &p, &it, &ps, in);
                        take_refraction_x16(&p, &it, &ps, in);
                    }
                    continue;
                }
                lmask_t on = (lmask_t)(0);
                if (!any(whitted_emission_x16(sc, &p, &ps, mat, group, in, radiance)))
                    on = whitted_shade_x16(sc, &p, &ps, mat, group, min_weight, in, radiance, rays);
                p.weight = select(p.weight, (lanes_t)(0), in & ~on);
            }
            /* Every lane still going took one interaction; branches below min_weight end. */
            ++p.depth;
            p.weight = select((lanes_t)(0), p.weight, p.weight > min_weight);
            if (!reflects) continue;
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
            if (whitted_emission(&sc, &b, &s, mat, group, true, &radiance)) break;
#ifdef ST_HAS_MIRROR
            if (mat->kind == ST_MATERIAL_MIRROR) {
                if (b.depth >= frame->max_depth) break;
                reflect_at_mirror(&sc, &b, &s, mat, group, true);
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
                 * light side), in the branch's one index (lane l's when it carries one lane l).
                 * Under total internal reflection the reflected branch is all. */
                take_refraction(&b, &it, &s, true);
                ++b.depth;
                if (!(max_lane(b.weight) > min_weight)) break;
                continue;
            }
#endif
            if (!whitted_shade(&sc, &b, &s, mat, group, min_weight, true, &radiance, &rays)) break;
            ++b.depth; /* straight through a mixed transmitter */
        }
    }

    accumulate(frame, &w, sample_index, radiance, rays, accum, batches, xyz_rows, counter);
}


/* The auxiliary images (--aov) come from the same program, built with the same features. */
#include "aov.cl"
