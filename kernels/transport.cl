/* The loop skeleton every integrator shares: a branch (a ray and its lanes' weights, with the state
 * only camera paths or only particles keep) and its stack; one step to the next surface (the
 * intersection, the surface met, the attenuation of the segment travelled), the background for a
 * camera branch that escapes, Russian roulette, a mirror's reflection, leaving a scattering
 * surface; and the ways a branch passes a dielectric: splitting its lanes at a dispersive
 * interface, or choosing reflection or refraction by Fresnel probability. Each integrator's file
 * has only what is its own: what it adds up (radiance or splats) and how it branches. */
#ifndef SPECTRACE_TRANSPORT_CL
#define SPECTRACE_TRANSPORT_CL

#include "camera.cl"
#include "optics.cl"

#ifndef ST_BRANCH_STACK
#define ST_BRANCH_STACK 24
#endif

/* Where a ray met a surface. */
typedef struct {
    real3 p;
    real3 nf;     /* geometric normal, turned to face the arriving ray */
    real3 n;      /* shading normal, same side */
    bool front;   /* the ray arrived on the side the geometric normal points to */
    __global const StMaterial* mat;
} Surface;

inline Surface surface_at(const SceneRefs* sc, const Ray* ray, const Hit* hit) {
    Surface s;
    s.mat = sc->materials + hit_material(sc, hit);
    s.p = surface_point(sc, ray, hit);
    const real3 ng = geometric_normal(sc, hit, s.p);
    s.front = dot(ng, ray->direction) < 0;
    s.nf = s.front ? ng : -ng;
    s.n = shading_normal(sc, hit, s.nf);
    return s;
}

/* Beer-Lambert over the segment of length t just travelled, in the medium it crossed: inside a
 * dielectric when leaving it, its outside when entering it, else the scene's medium. */
inline void attenuate(const SceneRefs* sc, const Surface* s, real t, uint group, lanes_t* weight) {
#ifdef ST_HAS_ATTENUATION
    uint att = sc->frame->scene_medium_attenuation;
    if (s->mat->kind == ST_MATERIAL_DIELECTRIC)
        att = s->front ? dielectric_attenuation_outside_row(s->mat) : dielectric_attenuation_inside_row(s->mat);
    if (att != ST_NO_SPECTRUM) *weight *= exp(-spectrum_lanes(sc->spectra, sc->lanes, att, group) * t);
#endif
}

/* A dielectric interface as the ray's lanes see it: relative index, reflectance, cos^2 of the
 * refraction angle (<= 0 under total internal reflection), and the mirror direction. */
typedef struct {
    lanes_t eta; /* incident over transmitted */
    lanes_t fr;
    lanes_t c2;
    real cos_i;
    real3 r_dir;
} Interface;

inline Interface dielectric_interface(const SceneRefs* sc, const Surface* s, const Ray* ray, uint group) {
    Interface it;
    const lanes_t n_in = spectrum_lanes(sc->spectra, sc->lanes, dielectric_index_inside_row(s->mat), group);
    const lanes_t n_out = spectrum_lanes(sc->spectra, sc->lanes, dielectric_index_outside_row(s->mat), group);
    it.eta = s->front ? n_out / n_in : n_in / n_out;
    it.cos_i = fmin(REAL(1.0), fmax(REAL(0.0), -dot(ray->direction, s->n)));
    it.fr = fresnel_dielectric((lanes_t)(it.cos_i), it.eta);
    it.c2 = cos_t_squared((lanes_t)(it.cos_i), it.eta);
    it.r_dir = normalize(reflect_direction(ray->direction, s->n));
    return it;
}

/* What only a camera path keeps (path tracer; whitted uses eta_scale through the shared crossing code). */
typedef struct {
    real eta_scale;            /* the (eta_t/eta_i)^2 factors taken out again, for roulette */
    real last_pdf;             /* solid-angle density of the last sampled direction; 0 after the
                                  camera or a specular interaction (no light sampling competes) */
    real transmitted_distance; /* travelled through specular transmissions since then */
} CameraPathState;

/* What only a particle keeps (light tracer). */
typedef struct {
    bool via_specular; /* the first interaction that bent it was specular (hybrid's ownership) */
    uint bends;        /* interactions other than specular transmission straight through */
} ParticleState;

/* A ray with its lanes' weights, as every integrator traces it; branches wait on a stack. */
typedef struct {
    Ray ray;
    lanes_t weight; /* throughput (camera paths) or power (particles) per lane */
    uint depth;     /* interactions so far (StFrame.max_depth) */
    uint diffuse_depth; /* of them, scattering at non-specular surfaces (StFrame.max_diffuse_depth) */
    int lane;       /* -1: every lane shares the ray; else the single lane it carries */
    uint branch;    /* names the branch's random stream */
    CameraPathState cam;
    ParticleState particle;
} Branch;

/* A branch at full weight, every lane sharing `ray`, nothing met yet. */
inline Branch start_branch(Ray ray, lanes_t weight) {
    Branch b;
    b.ray = ray;
    b.weight = weight;
    b.depth = 0;
    b.diffuse_depth = 0;
    b.lane = -1;
    b.branch = 0;
    b.cam.eta_scale = 1;
    b.cam.last_pdf = 0;
    b.cam.transmitted_distance = 0;
    b.particle.via_specular = false;
    b.particle.bends = 0;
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
    return start_branch(camera_ray(frame, pixel, sample_index, subpixel), used_lanes_weight(frame, group));
}

/* A uniform number for dimension `dim` of random stream `stream` of a pattern (a pixel's or a
 * particle's, kernels/camera.cl and light.cl); each integrator names its branches' streams. */
inline real stream_random(uint pattern, uint stream, uint dim) {
    return u32_to_unit(hash_combine(hash_combine(pattern, stream), dim));
}

/* Traces a branch to the next surface it meets and attenuates its weight over the way: false when
 * it leaves the scene. Counts the ray. */
inline bool next_surface(const SceneRefs* sc, Branch* b, uint group, Hit* hit, Surface* s, uint* rays) {
    ++*rays;
    *hit = intersect_scene(sc, &b->ray, INFINITY);
    if (hit->shape < 0 && hit->triangle < 0) return false;
    *s = surface_at(sc, &b->ray, hit);
    attenuate(sc, s, hit->t, group, &b->weight);
    return true;
}

/* The same for a camera branch, which adds the background's radiance when it leaves the scene. */
inline bool camera_next_surface(const SceneRefs* sc, Branch* b, uint group, Hit* hit, Surface* s, uint* rays,
                                lanes_t* radiance) {
    if (next_surface(sc, b, group, hit, s, rays)) return true;
#ifdef ST_HAS_BACKGROUND
    if (sc->frame->background_spectrum != ST_NO_SPECTRUM)
        *radiance += b->weight * spectrum_lanes(sc->spectra, sc->lanes, sc->frame->background_spectrum, group);
#endif
    return false;
}

/* Russian roulette after ST_RR_START interactions: the branch survives with probability
 * min(0.95, max lane of its weight x scale / reference) and is reweighted; false: it ends. The
 * random number is dimension `dim` of stream `stream` (drawn only when needed). */
#define ST_RR_START 3u
inline bool survives_roulette(Branch* b, real scale, real reference, uint pattern, uint stream, uint dim) {
    if (b->depth < ST_RR_START) return true;
    const real q = fmin(REAL(0.95), max_lane(b->weight) * scale / reference);
    if (stream_random(pattern, stream, dim) >= q) return false;
    b->weight /= q;
    return true;
}

/* A mirror: the reflectance per lane, the mirror direction of the shading normal. */
inline void reflect_at_mirror(const SceneRefs* sc, Branch* b, const Surface* s, uint group) {
    b->weight *= spectrum_lanes(sc->spectra, sc->lanes, reflectance_row(s->mat), group);
    b->ray.origin = offset_ray_origin(s->p, s->nf);
    b->ray.direction = normalize(reflect_direction(b->ray.direction, s->n));
}

/* Leaves a scattering surface in the sampled direction wo: false when wo lies below the
 * geometric surface (shading normals) or nothing was scattered. */
inline bool leave_surface(Branch* b, const Surface* s, real3 wo) {
    const real side = dot(wo, s->nf);
    if (!(fabs(side) > 0) || (side > 0) != (dot(wo, s->n) > 0) || !(max_lane(b->weight) > 0)) return false;
    b->ray.origin = offset_ray_origin(s->p, side > 0 ? s->nf : -s->nf);
    b->ray.direction = wo;
    return true;
}

/* Keeps a branch for later unless it is no brighter than min_weight; counts what a full stack
 * loses (a bias, reported). */
inline void push_branch(Branch* stack, int* top, const Branch* b, real min_weight, __global StCounters* c) {
    if (!(max_lane(b->weight) > min_weight)) return;
    if (*top >= ST_BRANCH_STACK) {
        c->dropped += 1;
        return;
    }
    stack[(*top)++] = *b;
}

/* The refracted weight of every lane: (1 - F), times (eta_i/eta_t)^2 for radiance (camera
 * paths); power (particles) crosses without it. */
inline lanes_t transmitted(lanes_t w, const Interface* it, bool radiance) {
    const lanes_t t = w * ((lanes_t)(1) - it->fr);
    return radiance ? t * it->eta * it->eta : t;
}

/* Packets carry the lanes of a dispersive split (kernels/packet.cl); a one-lane build has nothing
 * to split, and the hero baseline keeps one lane instead. */
#if defined(ST_HAS_DISPERSION) && ST_LANE_WIDTH == 16 && !defined(ST_DISPERSION_HERO)
#define ST_PACKETS
#endif
#include "packet.cl"

/* A branch with one index (shared non-dispersive lanes, or a single lane) passes a dielectric:
 * reflection with probability F of its lane (always under total internal reflection), refraction
 * otherwise, weighted so that the estimate stays unbiased. */
inline void choose_fresnel(Branch* b, const Interface* it, const Surface* s, real u, bool radiance) {
    const uint l = b->lane >= 0 ? (uint)b->lane : 0u;
    const real f = lane_of(it->fr, l), c2l = lane_of(it->c2, l);
    if (c2l <= 0 || u < f) {
        b->weight *= it->fr / fmax(f, REAL(1e-30)); /* = 1 in the branch's own lane */
        b->ray.origin = offset_ray_origin(s->p, s->nf);
        b->ray.direction = it->r_dir;
    } else {
        const real e = lane_of(it->eta, l);
        b->weight = transmitted(b->weight, it, radiance) / (REAL(1.0) - f);
        if (radiance) b->cam.eta_scale /= e * e;
        b->ray.origin = offset_ray_origin(s->p, -s->nf);
        b->ray.direction = refract_direction(b->ray.direction, s->n, it->cos_i, e, sqrt(c2l));
    }
}

/* How a branch left a dielectric: it goes on (reflected or refracted), or its lanes parted into
 * the packet *split and the branch ends here (the caller traces the packet). */
typedef enum { ST_CROSSED, ST_SPLIT } Crossing;

/* A sampled path (camera or particle) at a dielectric. At a dispersive interface a shared
 * branch's reflection goes on as a shared branch on the stack and its refracted lanes become a
 * packet (hero baseline: one lane goes on alone); otherwise Fresnel chooses reflection or
 * refraction with dimension `dim` of stream `stream`. */
inline Crossing cross_dielectric(Branch* stack, int* top, uint* next_branch, Branch* b, const SceneRefs* sc,
                                 const Surface* s, uint group, uint pattern, uint stream, uint dim, bool radiance,
                                 __global StCounters* c, Packet* split) {
    const Interface it = dielectric_interface(sc, s, &b->ray, group);
#ifdef ST_PACKETS
    if (b->lane < 0 && (s->mat->flags & ST_MATERIAL_DISPERSIVE)) {
        Branch refl = *b;
        refl.weight = b->weight * it.fr;
        refl.ray.origin = offset_ray_origin(s->p, s->nf);
        refl.ray.direction = it.r_dir;
        refl.branch = (*next_branch)++;
        push_branch(stack, top, &refl, REAL(0.0), c);
        *split = split_to_packet(b, &it, s, radiance, REAL(0.0), next_branch, c);
        return ST_SPLIT;
    }
#endif
#ifdef ST_DISPERSION_HERO
    if (b->lane < 0 && (s->mat->flags & ST_MATERIAL_DISPERSIVE)) {
        c->splits += 1;
        keep_hero_lane(b, &it, stream_random(pattern, stream ^ ST_HERO_STREAM, dim), c);
    }
#endif
    choose_fresnel(b, &it, s, stream_random(pattern, stream, dim), radiance);
    return ST_CROSSED;
}

#endif
