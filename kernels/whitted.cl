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
#error "ST_PACKET_STACK comes from the host's flag table (host/render/features.cpp)"
#endif

/* The lanes of a dispersive split (kernels/packet.cl), traced in place, then every reflected packet
 * they make at later dielectrics, from a stack of their own. */
inline void whitted_packets(const SceneRefs* sc, Packet* p, uint group, real min_weight, Radiance* radiance, uint* rays,
                            __global StCounters* c) {
    Packet stack[ST_PACKET_STACK], spare;
    int top = 0;
    for (;;) {
        for (lmask_t on = branch_live_x16(p); any_set(on);) {
            /* The reflected packet is made where it will wait (a packet is hundreds of bytes). */
            Packet* refl = top < ST_PACKET_STACK ? stack + top : &spare;
            bool reflects = false;
            on = whitted_step_x16(sc, p, group, 0, min_weight, refl, &reflects, 0, 0, radiance, rays, c);
            if (!reflects || !any_set(branch_live_x16(refl))) continue;
            if (refl != &spare) ++top;
            else c->dropped += 1;
        }
        if (top == 0) return;
        *p = stack[--top];
    }
}
#endif

__kernel void render_whitted(ST_RENDER_PARAMS) {
    const WorkItem w = work_item(frame, sampling);
    if (!w.active) return;
    const uint group = w.group, lanes = w.lanes;
    const SceneRefs sc = ST_SCENE_REFS_WITH(lanes, set_spectra(frame, &w, spectra));
    __global StCounters* counter = counters + get_global_id(0);
    const uint pattern = pixel_pattern(frame, w.pixel, sample_index); /* the hero baseline's only */
    const real min_weight = (real)frame->prune_throughput;

    BranchStack stack;
    Branch spare;
    stack.top = 0;
    Radiance radiance = no_radiance();
    uint rays = 0;
    Branch b = camera_branch(frame, w.pixel, group, sample_index, subpixel);
    for (bool more = true; more; more = pop_branch(&stack, &b)) {
        Packet split;
        bool split_made = false;
        for (bool on = true; on;) {
            Branch* refl = branch_slot(stack.items, stack.top, &spare);
            bool reflects = false;
            on = whitted_step(&sc, &b, group, pattern, min_weight, refl, &reflects, &split, &split_made, &radiance, &rays,
                              counter);
            if (reflects) keep_branch(&stack.top, refl, min_weight, counter);
        }
#ifdef ST_PACKETS
        if (split_made && any_set(branch_live_x16(&split))) whitted_packets(&sc, &split, group, min_weight, &radiance, &rays, counter);
#endif
    }
    accumulate(frame, &w, sample_index, radiance, rays, accum, batches, xyz_rows, counter);
}

/* The auxiliary images (--aov) come from the same program, built with the same features. */
#include "aov.cl"
