/* The light integrator: particle tracing. Paths start on the lights (chosen by power; position
 * and direction sampled by the light), pass specular interfaces (mirror; dielectric with
 * Fresnel-probability reflection or refraction, with no eta^2 factor since a particle carries
 * power, not radiance), and at every scattering vertex (kernels/bsdf.cl) connect to the camera:
 * the vertex is projected into the image and, when visible, adds
 *   beta f cos(theta_x) / (d^2 cos^3(theta_c) A_pixel)
 * to that pixel, the pinhole camera's importance for the image-plane area A_pixel of a pixel at
 * distance 1. Paths continue by the scattering model's sampling, with Russian roulette. Each pass
 * traces light_paths particles; the host divides by that count. Splats add into 64-bit fixed
 * point (ST_SPLAT_SCALE) with integer atomics, so the sum is independent of their order: a render
 * is deterministic for its seed. Lanes part at dispersive interfaces as in the other integrators.
 *
 * As part of the hybrid integrator (ST_HYBRID) it owns only the light that leaves a point or beam
 * light through a mirror or dielectric first (L S+ ... D E): the path tracer cannot find those
 * paths, since it reaches a delta light only by a shadow ray from a diffuse vertex. Straight
 * passes through thin sheets decide nothing, since shadow rays and camera links cross them.
 * Particles whose first bend is diffuse stop there: their light is the path tracer's (L D ... E by
 * next-event estimation), and emissive surfaces and a constant background are the path tracer's
 * too. An environment map's particles follow the point lights' rule: what meets a mirror or
 * dielectric first is ours (its caustics, which the path tracer finds only by chance through the
 * glass), the path tracer drops those paths (environment_escape) and keeps the rest. Beams
 * are ours whole: the path tracer has no next-event estimation to a beam. So every path is
 * counted once. With photon merging (ST_PHOTON_MERGING) our particles also leave a photon wherever
 * they scatter, which camera paths that see that surface through a mirror or glass gather
 * (L S+ ... D S+ E: neither our camera links nor their shadow rays cross a bending interface); the
 * sppm integrator (ST_SPPM) gathers every photon that way and makes no camera links. */
#pragma OPENCL EXTENSION cl_khr_int64_base_atomics : enable

#define ST_PARTICLE_STATE /* kernels/width/branch.cl */
#ifdef ST_PHOTON_MERGING
#define ST_PHOTON_DEPOSITS    /* hybrid's merging part: particles leave photons (kernels/width/photons.cl) */
#define ST_PHOTON_GRID_KERNELS /* and this program builds their grid */
#endif
#include "camera.cl"
#include "photon_grid.cl"
#include "transport.cl"
#include "bsdf.cl"
#include "lights.cl"

/* Random dimensions 0 .. ST_EMISSION_DIMS - 1 of branch 0 choose the light, the point and the
 * direction of emission; the vertices use those above. */
#define ST_EMISSION_DIMS 6u

/* A particle's branch k draws from random stream k * 0x9e3779b9 + 1 of its pattern (kernels/transport.cl,
 * stream_random). */
#define ST_PARTICLE_STREAM(branch) ((branch) * 0x9e3779b9u + 1u)
#define light_random(pattern, branch, dim) stream_random(pattern, ST_PARTICLE_STREAM(branch), dim)

/* Adds value (per lane) to the linked pixel, in fixed point. A lane that is NaN, infinite or too
 * large for the fixed point never reaches the image: it is counted (a bug to report), as the
 * camera integrators count theirs (camera.cl). */
#define ST_SPLAT_MAX REAL(9.0e18) /* below 2^63 */
/* Adds x (already times ST_SPLAT_SCALE) to one fixed-point entry; returns 1 for a value that
 * must not reach the image. */
inline uint add_splat(volatile __global long* dst, real x) {
    if (x > 0 && x < ST_SPLAT_MAX) {
        atom_add(dst, (long)(x + REAL(0.5)));
        return 0;
    }
    return !(x <= 0);
}

/* The same for a Stokes component S1..S3 (--polarised), of either sign. */
inline uint add_signed_splat(volatile __global long* dst, real x) {
    if (!(fabs(x) < ST_SPLAT_MAX)) return 1;
    const long v = (long)rint(x);
    if (v != 0) atom_add(dst, v);
    return 0;
}

#define ST_RAY_WIDTH 1
#include "width/define.cl"
#include "width/photons.cl"
#include "width/light.cl"
#include "width/undef.cl"

#ifdef ST_PACKETS
#define ST_RAY_WIDTH 16
#include "width/define.cl"
#include "width/photons.cl"
#include "width/light.cl"
#include "width/undef.cl"
#endif

/* How many lights particles start at (light_cdf's entries): the environment map last, where
 * particles start from it. */
inline uint particle_lights(__constant const StFrame* frame) {
#ifdef ST_HAS_ENVIRONMENT
    const uint map = frame->environment_target[3] > 0 ? 1u : 0u;
#else
    const uint map = 0;
#endif
#ifdef ST_HYBRID
    /* Area lights are the path tracer's in hybrid: it finds all their light. */
    return frame->point_light_count + frame->beam_light_count + map;
#else
    return frame->point_light_count + frame->beam_light_count + frame->emitter_count + map;
#endif
}

#ifdef ST_HAS_POLARISATION
/* A beam's polarisation (the host's normalised Stokes vector in its frame), every lane alike. */
inline Polarisation beam_polarisation(__global const StBeamLight* b) {
    Polarisation p = unpolarised();
    p.q = (lanes_t)((real)b->stokes[0]);
    p.u = (lanes_t)((real)b->stokes[1]);
    p.v = (lanes_t)((real)b->stokes[2]);
    p.frame = (real3)(b->frame[0], b->frame[1], b->frame[2]);
    return p;
}
#endif

/* A particle's start: a light chosen by power (light_cdf: point lights, beams, area lights), then a
 * position and a direction on it (kernels/lights.cl). An area light first sends its own light
 * straight to the camera (the emitter seen directly). *via_specular: hybrid's ownership (a beam's
 * light is all the light tracer's); *beam_out: the beam chosen, or -1 (its polarisation). */
inline Ray emit_particle(const SceneRefs* sc, __global const StBeamLight* beams, __global const StEmitter* emitters,
                         __global const float* light_cdf, uint n_lights, uint pattern, uint group, lanes_t* power_out,
                         bool* via_specular_out, int* beam_out, __global long* splats, __global StCounters* counter,
                         uint* rays) {
    __constant const StFrame* frame = sc->frame;
    const real u = light_random(pattern, 0, 0);
    uint li = 0;
    while (li + 1 < n_lights && u >= (real)light_cdf[li]) ++li;
    const real pmf = (real)light_cdf[li] - (li > 0 ? (real)light_cdf[li - 1] : REAL(0.0));
    Ray ray = {(real3)(0), (real3)(0, 0, 1)};
    lanes_t power = (lanes_t)(0);
    bool via_specular = false;
    *beam_out = -1;
#ifdef ST_HAS_POINT_LIGHT
    if (li < frame->point_light_count) {
        __global const StPointLight* pl = sc->lights + li;
        const real per_i = emit_from_point_light(pl, light_random(pattern, 0, 1), light_random(pattern, 0, 2), &ray);
        power = spectrum_lanes(sc->spectra, sc->lanes, pl->spectrum, group) * (per_i / pmf);
    }
#endif
#ifdef ST_HAS_BEAM_LIGHT
    if (li >= frame->point_light_count && li < frame->point_light_count + frame->beam_light_count) {
        __global const StBeamLight* bl = beams + (li - frame->point_light_count);
        const real area = emit_from_beam(bl, light_random(pattern, 0, 1), light_random(pattern, 0, 2), &ray);
        via_specular = true; /* hybrid: the path tracer has no way to a beam, so all of it is ours */
        *beam_out = (int)(li - frame->point_light_count);
        power = spectrum_lanes(sc->spectra, sc->lanes, bl->spectrum, group) * (area / pmf);
    }
#endif
#ifndef ST_HYBRID
    if (li >= frame->point_light_count + frame->beam_light_count) {
        /* An emitting rectangle or sphere: a point uniform by area; first its own light straight
         * to the camera (the emitter seen directly), then a particle from a random side with a
         * cosine-weighted direction about that side's normal: power Le pi A 2, times the cone. */
        __global const StEmitter* e = emitters + (li - frame->point_light_count - frame->beam_light_count);
        __global const StShape* shape = sc->shapes + e->shape;
        __global const StMaterial* em = sc->materials + shape->material;
        real3 y, ny;
        emitter_point(shape, light_random(pattern, 0, 1), light_random(pattern, 0, 2), &y, &ny);
        const real y_scale = emitter_point_scale(shape);
        const lanes_t le = spectrum_lanes(sc->spectra, sc->lanes, e->radiance, group);
        const real3 toward = dot(ny, load_real3c(frame->origin) - y) > 0 ? ny : -ny;
        const CameraLink link = connect_camera(sc, y, y_scale, toward, group, true, rays);
        if (link.visible) splat(splats, sc, &link, group, le * ((real)e->area * emission_cone(em, dot(link.wo, toward)) / pmf), counter);
        if (light_random(pattern, 0, 3) < REAL(0.5)) ny = -ny;
        ray.origin = offset_ray_origin(y, y_scale, ny);
        ray.direction = sample_cosine_about(ny, light_random(pattern, 0, 4), light_random(pattern, 0, 5));
        const real cone = emission_cone(em, dot(ray.direction, ny));
        power = le * (ST_PI * (real)e->area * REAL(2.0) * cone / pmf);
    }
#endif
#ifdef ST_HAS_ENVIRONMENT
    if (li + 1 == particle_lights(frame) && frame->environment_target[3] > 0) {
        /* The map, last: a direction d towards it by its importance, and a point uniform on the
         * disk across d through the target (host/scene/shape_bounds.h); the particle comes in
         * along -d from beyond every shape, carrying L(d) pi r^2 / pdf(d). */
        real pdf;
        const real3 d = environment_sample(frame, sc->environment, light_random(pattern, 0, 1), light_random(pattern, 0, 2), &pdf);
        real3 t, b;
        onb(d, &t, &b);
        const real r = (real)frame->environment_target[3], rho = r * sqrt(light_random(pattern, 0, 3));
        const real u4 = light_random(pattern, 0, 4);
        const real3 on_disk = load_real3c(frame->environment_target) + rho * (cos_turn(u4) * t + sin_turn(u4) * b);
        ray.origin = on_disk + (real)frame->environment_start * d;
        ray.direction = -d;
        if (pdf > 0) power = environment_radiance(sc, d, group, true) * (ST_PI * r * r / (pdf * pmf));
    }
#endif
    *power_out = power;
    *via_specular_out = via_specular;
    return ray;
}

/* light_paths particles over the width x height slots, spread evenly: devices hand out work items
 * in contiguous runs, so particles packed into the first slots would leave all but one core idle.
 * Slot s carries particle floor(s L / P) where that is a new one; every slot carries one when
 * L = P. False: the slot carries none. */
inline bool particle_of_slot(__constant const StFrame* frame, uint slot, uint* particle) {
    const uint slots = frame->width * frame->height;
    if (slot >= slots) return false;
    const ulong scaled = (ulong)slot * frame->light_paths;
    if (scaled % slots >= frame->light_paths) return false;
    *particle = (uint)(scaled / slots);
    return true;
}

__kernel void render_light(ST_RENDER_PARAMS) {
    const uint id = get_global_id(0);
    const uint groups = ST_LANE_GROUPS;
    const uint slot = id / groups, group = id % groups;
    uint particle;
    if (!particle_of_slot(frame, slot, &particle)) return;
    const uint lanes = groups * ST_LANE_WIDTH;
    const SceneRefs sc = ST_SCENE_REFS(lanes);
    __global StCounters* counter = counters + id;
    /* One stream per particle and pass, shared by the lane groups (see path.cl). */
    const uint pattern = hash_combine(hash_combine(hash_u32(particle), frame->seed ^ 0x5bd1e995u), hash_u32(sample_index));
    const uint n_lights = particle_lights(frame);
    if (n_lights == 0) return;

    uint rays = 0;
    lanes_t power;
    bool via_specular;
    int beam;
    const Ray ray = emit_particle(&sc, beams, emitters, light_cdf, n_lights, pattern, group, &power, &via_specular, &beam,
                                  splats, counter, &rays);
    Branch b = start_branch(ray, power);
#ifdef ST_HAS_POLARISATION
    if (beam >= 0) b.pol = beam_polarisation(beams + beam);
#endif
    b.particle.via_specular = via_specular ? 1 : 0;
    BranchStack stack;
    stack.top = 0;
    stack.next_branch = 1;
    const real start_power = max_lane(b.weight); /* roulette's reference */

    /* A particle that carries nothing is not traced (keep_branch's rule, for the first branch). */
    for (bool more = start_power > 0; more; more = pop_branch(&stack, &b)) {
        Packet split;
        bool split_made = false;
        /* Branch 0's dimensions below ST_EMISSION_DIMS are the emission's: sharing them made the
         * first bounce's direction depend on the emitting side's choice. */
        for (uint dim = ST_EMISSION_DIMS;
             light_step(&sc, &b, group, pattern, start_power, dim, &stack, &split, &split_made, splats, &rays, counter);
             dim += 4) {
        }
#ifdef ST_PACKETS
        /* The lanes of a dispersive split, traced together (kernels/packet.cl) until no more than
         * ST_RAYS_ALONE of them are left, which go on one at a time (as in path.cl). */
        for (uint dim = ST_EMISSION_DIMS;
             split_made && any_set(light_step_x16(&sc, &split, group, pattern, start_power, dim, 0, 0, 0, splats, &rays, counter));
             dim += 4) {
            uint alone = rays_left_alone(&split);
            if (alone == 0) continue;
            for (Packet none; alone;) { /* a one-lane branch never splits: `none` stays unused */
                Branch one = packet_ray_alone(&split, next_lane(&alone));
                for (uint d = dim + 4;
                     light_step(&sc, &one, group, pattern, start_power, d, &stack, &none, &split_made, splats, &rays, counter);
                     d += 4) {
                }
            }
            break;
        }
#endif
    }
    counter->rays += rays;
}

/* Adds one pass's splats, as XYZ per pixel, to the pass's batch (before splats_to_accumulator
 * clears them): one work-item per pixel, so no two write the same batch entry. */
__kernel void splats_to_batch(ST_SPLATS_TO_BATCH_ARGS(ST_PARAM, ST_COMMA)) {
    const uint pixel = get_global_id(0);
    if (pixel >= pixels) return;
    __global float* batch = batches + (size_t)batch_index * pixels * 3;
    float3 xyz = (float3)(0);
    for (uint l = 0; l < lanes; ++l) {
        const float v = (float)splats[(size_t)pixel * lanes + l] * scale;
        xyz += v * (float3)(xyz_rows[l], xyz_rows[lanes + l], xyz_rows[2 * lanes + l]);
    }
    vstore3(vload3(pixel, batch) + xyz, pixel, batch);
}

/* Moves one pass's splats into a half-image accumulator (times `scale`: 1 / (ST_SPLAT_SCALE times
 * the particles of the pass)) and clears them for the next pass. */
__kernel void splats_to_accumulator(ST_SPLATS_TO_ACCUMULATOR_ARGS(ST_PARAM, ST_COMMA)) {
    const uint i = get_global_id(0);
    if (i >= count) return;
    accum[i] += (float)splats[i] * scale;
    splats[i] = 0;
}


/* The auxiliary images (--aov) come from the same program, built with the same features. */
#include "aov.cl"
