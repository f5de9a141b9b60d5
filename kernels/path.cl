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
#define ST_CAMERA_PATH_STATE /* kernels/width/branch.cl */
#include "camera.cl"
#include "transport.cl"
#include "bsdf.cl"
#include "lights.cl"

/* A camera path's branch k of sample s draws from random stream s * 0x9e3779b9 + k of its pixel's
 * pattern (kernels/transport.cl, stream_random). */
#define ST_PATH_STREAM(sample_index, branch) ((sample_index) * 0x9e3779b9u + (branch))

#define ST_RAY_WIDTH 1
#include "width/define.cl"
#include "width/path.cl"
#include "width/undef.cl"

#ifdef ST_PACKETS
#define ST_RAY_WIDTH 16
#include "width/define.cl"
#include "width/path.cl"
#include "width/undef.cl"

/* The lanes of a dispersive split, traced to their ends together (kernels/packet.cl): the steps
 * of a branch in render_path, for each group of lanes that met one material. */
inline void path_packet(const SceneRefs* sc, __global const StEmitter* emitters, __global const uint* shape_emitter,
                        Packet* p, uint group, uint pattern, uint sample_index, lanes_t* radiance, uint* rays) {
    for (uint dim = 0; any(branch_live_x16(p)); dim += 8) {
        const uint16 streams = ST_PATH_STREAM(sample_index, p->branch);
        Hit_x16 hit;
        Surface_x16 ps;
        const lmask_t met = camera_next_surface_x16(sc, p, group, &hit, &ps, rays, radiance);
        if (!any(met)) return;
#ifdef ST_HAS_EMISSIVE
        for (lint_t todo = ST_IMASK(met); any(todo);) {
            uint m;
            const lmask_t in = ST_LMASK(next_material_group(&todo, &ps, &m));
            const lmask_t ended = path_found_emission_x16(sc, emitters, shape_emitter, p, &hit, &ps, sc->materials + m, group,
                                                          in, radiance);
            p->weight = select(p->weight, (lanes_t)(0), ended);
        }
#endif
        if (p->depth >= sc->frame->max_depth) return;
        survives_roulette_x16(p, p->cam.eta_scale, REAL(1.0), pattern, streams, dim + 3, branch_live_x16(p));
        ++p->depth;
        for (lint_t todo = ST_IMASK(branch_live_x16(p)); any(todo);) {
            uint m;
            const lmask_t in = ST_LMASK(next_material_group(&todo, &ps, &m));
            MaterialRef mat = sc->materials + m;
            if (scatters(mat->kind)) {
                path_scatter_x16(sc, emitters, p, &ps, &hit, mat, group, pattern, streams, dim, in, radiance, rays);
                continue;
            }
            p->cam.last_pdf = select(p->cam.last_pdf, (lanes_t)(0), in);
#ifdef ST_HAS_MIRROR
            if (mat->kind == ST_MATERIAL_MIRROR) {
                reflect_at_mirror_x16(sc, p, &ps, mat, group, in);
                continue;
            }
#endif
            if (mat->kind == ST_MATERIAL_DIELECTRIC) {
                const Interface_x16 it = dielectric_interface_x16(sc, mat, &ps, &p->ray, group);
                choose_fresnel_x16(p, &it, &ps, stream_random_x16(pattern, streams, dim + 2), true, in);
                continue;
            }
            p->weight = select(p->weight, (lanes_t)(0), in); /* not rendered here (the host rejects it) */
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
            if (path_found_emission(&sc, emitters, shape_emitter, &b, &hit, &s, mat, group, true, &radiance)) break;
            if (b.depth >= frame->max_depth) break;
            /* Russian roulette, on the throughput without the eta^2 radiance factor. */
            if (!survives_roulette(&b, b.cam.eta_scale, REAL(1.0), pattern, stream, dim + 3, true)) break;
            ++b.depth;
            if (scatters(mat->kind)) {
                if (path_scatter(&sc, emitters, &b, &s, &hit, mat, group, pattern, stream, dim, true, &radiance, &rays)) continue;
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
