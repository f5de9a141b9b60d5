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
 * the lecture's Phong model and is not used here: the background is the environment. In hybrid
 * with photon merging (ST_PHOTON_MERGING), a path that reaches its first scattering vertex
 * through a mirror or glass also gathers the light part's photons there (kernels/width/photons.cl). */
#define ST_CAMERA_PATH_STATE /* kernels/width/branch.cl */
#ifdef ST_PHOTON_MERGING
#define ST_VISIBLE_POINTS /* hybrid's merging part: camera paths gather photons (kernels/width/photons.cl) */
#endif
#include "camera.cl"
#include "photon_grid.cl"
#include "transport.cl"
#include "bsdf.cl"
#include "lights.cl"

/* A camera path's branch k of sample s draws from random stream s * 0x9e3779b9 + k of its pixel's
 * pattern (kernels/transport.cl, stream_random). */
#define ST_PATH_STREAM(sample_index, branch) ((sample_index) * 0x9e3779b9u + (branch))

#define ST_RAY_WIDTH 1
#include "width/define.cl"
#include "width/photons.cl"
#include "width/path.cl"
#include "width/undef.cl"

#ifdef ST_PACKETS
#define ST_RAY_WIDTH 16
#include "width/define.cl"
#include "width/photons.cl"
#include "width/path.cl"
#include "width/undef.cl"
#endif

__kernel void render_path(ST_RENDER_PARAMS) {
    const WorkItem w = work_item(frame, sampling);
    if (!w.active) return;
    const uint group = w.group, lanes = w.lanes;
    const SceneRefs sc = ST_SCENE_REFS_WITH(lanes, set_spectra(frame, &w, spectra));
    __global StCounters* counter = counters + get_global_id(0);
    /* Independent streams per pixel, half and sample, shared by the lane groups (each group's
     * estimate is unbiased on its own; sharing makes a render independent of how lanes are grouped). */
    const uint pattern = pixel_pattern(frame, w.pixel, sample_index);

    BranchStack stack;
    stack.top = 0;
    stack.next_branch = 1;
    Radiance radiance = no_radiance();
    uint rays = 0;
    Branch b = camera_branch(frame, w.pixel, group, sample_index, subpixel);
    for (bool more = true; more; more = pop_branch(&stack, &b)) {
        Packet split;
        bool split_made = false;
        for (uint dim = 0; path_step(&sc, emitters, shape_emitter, &b, group, pattern, sample_index, dim, &stack, &split,
                                     &split_made, &radiance, &rays, counter);
             dim += 8) {
        }
#ifdef ST_PACKETS
        /* The lanes of a dispersive split, traced together (kernels/packet.cl) until no more than
         * ST_RAYS_ALONE of them are left: those go on one at a time, as one-lane branches (a
         * packet step costs several one-ray steps, however few of its rays still live). */
        for (uint dim = 0; split_made && any_set(path_step_x16(&sc, emitters, shape_emitter, &split, group, pattern, sample_index,
                                                           dim, 0, 0, 0, &radiance, &rays, counter));
             dim += 8) {
            uint alone = rays_left_alone(&split);
            if (alone == 0) continue;
            for (Packet none; alone;) { /* a one-lane branch never splits: `none` stays unused */
                Branch one = packet_ray_alone(&split, next_lane(&alone));
                for (uint d = dim + 8; path_step(&sc, emitters, shape_emitter, &one, group, pattern, sample_index, d, &stack,
                                                 &none, &split_made, &radiance, &rays, counter);
                     d += 8) {
                }
            }
            break;
        }
#endif
    }
    accumulate(frame, &w, sample_index, radiance, rays, accum, batches, xyz_rows, counter);
}

/* The auxiliary images (--aov) come from the same program, built with the same features. */
#include "aov.cl"
