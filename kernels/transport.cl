/* The loop skeleton every integrator shares, written once over the ray width (kernels/ray_width.cl):
 *   width/environment.cl   an environment map's radiance towards the rays (kernels/environment.cl)
 *   width/branch.cl        a branch (a ray and its lanes' weights, with the state only camera paths
 *                          or only particles keep), its random streams, one step to the next surface
 *                          (intersection, surface record, attenuation, a camera branch's background)
 *   width/interactions.cl  Russian roulette, a mirror, a dielectric passed by Fresnel probability,
 *                          leaving a scattering surface
 * and, for one ray only, the branch stack and the ways a shared branch passes a dielectric: its
 * lanes part into a packet at a dispersive interface (kernels/packet.cl traces it), or one lane goes
 * on alone (the hero baseline). Each integrator's file has only what is its own: what it adds up
 * (radiance or splats) and how it branches. */
#ifndef SPECTRACE_TRANSPORT_CL
#define SPECTRACE_TRANSPORT_CL

#include "camera.cl"
#include "optics.cl"
#include "polarisation.cl" /* empty without ST_HAS_POLARISATION */
#ifdef ST_HAS_ENVIRONMENT
#include "environment.cl"
#endif

#ifndef ST_BRANCH_STACK
#error "ST_BRANCH_STACK comes from the host's flag table (host/render/features.cpp)"
#endif

/* Russian roulette starts after this many interactions. */
#define ST_RR_START 3u

/* The refracted weight of every lane: (1 - F), times (eta_i/eta_t)^2 for radiance (camera
 * paths); power (particles) crosses without it. */
inline lanes_t transmitted(lanes_t w, lanes_t fr, lanes_t eta, bool radiance) {
    const lanes_t t = w * ((lanes_t)(1) - fr);
    return radiance ? t * eta * eta : t;
}

#define ST_RAY_WIDTH 1
#include "width/define.cl"
#ifdef ST_HAS_ENVIRONMENT
#include "width/environment.cl"
#endif
#include "width/branch.cl"
#include "width/interactions.cl"
#include "width/undef.cl"

#ifdef ST_WIDTH_16
#define ST_RAY_WIDTH 16
#include "width/define.cl"
#ifdef ST_HAS_ENVIRONMENT
#include "width/environment.cl"
#endif
#include "width/branch.cl"
#include "width/interactions.cl"
#include "width/undef.cl"
#endif

/* A branch at full weight, every lane sharing `ray`, nothing met yet. */
inline Branch start_branch(Ray ray, lanes_t weight) {
    Branch b;
    b.ray = ray;
    b.weight = weight;
    b.depth = 0;
    b.lane = -1;
    b.branch = 0;
#if defined(ST_CAMERA_PATH_STATE) || defined(ST_PARTICLE_STATE)
    b.diffuse_depth = 0;
#endif
#ifdef ST_CAMERA_PATH_STATE
    b.cam.eta_scale = 1;
    b.cam.last_pdf = 0;
    b.cam.transmitted_distance = 0;
#ifdef ST_VISIBLE_POINTS
    b.cam.travelled = 0;
    b.cam.bent = 0;
#endif
#endif
#ifdef ST_PARTICLE_STATE
    b.particle.via_specular = 0;
    b.particle.bends = 0;
#endif
#ifdef ST_HAS_POLARISATION
    b.pol = unpolarised();
#endif
    return b;
}

/* The lanes of lane group `group` that carry a wavelength: 1, and 0 for the padding lanes past
 * StFrame.used_lanes, so that they never start a ray of their own after a split. */
inline lanes_t used_lanes_weight(__constant const StFrame* frame, uint group) {
#if ST_LANE_WIDTH == 16
    const int16 lane = (int16)(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15) + (int)(group * ST_LANE_WIDTH);
    return select((lanes_t)(0), (lanes_t)(1), ST_LMASK(lane < (int)frame->used_lanes));
#else
    return group < frame->used_lanes ? REAL(1.0) : REAL(0.0);
#endif
}

/* The branch a camera sample starts with: every used lane shares the camera ray at full weight. */
inline Branch camera_branch(__constant const StFrame* frame, uint pixel, uint group, uint sample_index, float2 subpixel) {
    Branch b = start_branch(camera_ray(frame, pixel, sample_index, subpixel), used_lanes_weight(frame, group));
#ifdef ST_POLARISED_OUTPUT
    b.pol = camera_polarisation(frame, b.ray.direction); /* what measures S1, S2, S3 */
#endif
    return b;
}

/* Where a new branch is made, so that it can wait on the stack without a copy (a branch is 448
 * bytes or more): the stack's next slot, or *spare when the stack is full. */
inline Branch* branch_slot(Branch* stack, int top, Branch* spare) { return top < ST_BRANCH_STACK ? stack + top : spare; }

/* Keeps the branch just made in branch_slot(stack, *top, ...) for later, unless it is no brighter
 * than min_weight or the stack is full, which is counted (a bias, reported). */
inline void keep_branch(int* top, const Branch* made, real min_weight, __global StCounters* c) {
    if (!(max_lane(made->weight) > min_weight)) return;
    if (*top >= ST_BRANCH_STACK) {
        c->dropped += 1;
        return;
    }
    ++*top;
}

#include "packet.cl"

/* The branches a work-item has still to trace, and the number the next new one takes (it names
 * the branch's random stream). */
typedef struct {
    Branch items[ST_BRANCH_STACK];
    int top;
    uint next_branch;
} BranchStack;

/* The last branch kept into *b (false when none waits). A work-item's first branch is traced where
 * it was made, not pushed and popped: each of those is a copy of the branch (448 bytes or more). */
inline bool pop_branch(BranchStack* stack, Branch* b) {
    if (stack->top == 0) return false;
    *b = stack->items[--stack->top];
    return true;
}

/* How a branch left a dielectric: it goes on (reflected or refracted), or its lanes parted into
 * the packet *split and the branch ends here (the caller traces the packet). */
typedef enum { ST_CROSSED, ST_SPLIT } Crossing;

/* A sampled path (camera or particle) at a dielectric. At a dispersive interface a shared
 * branch's reflection goes on as a shared branch on the stack and its refracted lanes become a
 * packet (hero baseline: one lane goes on alone); otherwise Fresnel chooses reflection or
 * refraction with dimension `dim` of stream `stream`. Choosing between the reflected branch and
 * the packet by the reflected share of the lanes' light instead would halve a split's work, but
 * reflections of bright emitters then converge slower (docs/performance.md). */
inline Crossing cross_dielectric(Branch* stack, int* top, uint* next_branch, Branch* b, const SceneRefs* sc,
                                 const Surface* s, uint group, uint pattern, uint stream, uint dim, bool radiance,
                                 __global StCounters* c, Packet* split) {
    const Interface it = branch_interface(sc, s->mat, s, b, group, radiance);
#ifdef ST_PACKETS
    if (b->lane < 0 && (s->mat->flags & ST_MATERIAL_DISPERSIVE)) {
        Branch spare;
        Branch* refl = branch_slot(stack, *top, &spare);
        *refl = *b;
        take_reflection(refl, b, &it, s, true);
        refl->branch = (*next_branch)++;
        keep_branch(top, refl, REAL(0.0), c);
        split_to_packet(b, &it, s, radiance, REAL(0.0), next_branch, c, split);
        return ST_SPLIT;
    }
#endif
#ifdef ST_DISPERSION_HERO
    if (b->lane < 0 && (s->mat->flags & ST_MATERIAL_DISPERSIVE)) {
        c->splits += 1;
        keep_hero_lane(b, &it, stream_random(pattern, stream ^ ST_HERO_STREAM, dim), c);
    }
#endif
    choose_fresnel(b, &it, s, stream_random(pattern, stream, dim), radiance, true);
    return ST_CROSSED;
}

#endif
