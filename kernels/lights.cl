/* Light sources: what each kind emits, how it is sampled and with what density.
 *   point and spot lights  radiant intensity I (W sr^-1 nm^-1), a spot's smooth cone about its axis;
 *   beams                  a collimated disk of irradiance E (W m^-2 nm^-1) across it;
 *   area lights            emitting rectangles and spheres (emissive, with an optional emission
 *                          cone, or Lambert with emission), sampled uniformly by area.
 * The path tracer reaches point lights and area lights by next-event estimation (point lights
 * only that way: they are deltas); the light tracer starts its particles on every kind. */
#ifndef SPECTRACE_LIGHTS_CL
#define SPECTRACE_LIGHTS_CL

#include "bsdf.cl" /* onb, sample_sphere */
#include "visibility.cl"

#define ST_RAY_WIDTH 1
#include "width/define.cl"
#include "width/lights.cl"
#include "width/undef.cl"

#ifdef ST_WIDTH_16
#define ST_RAY_WIDTH 16
#include "width/define.cl"
#include "width/lights.cl"
#include "width/undef.cl"
#endif

#ifdef ST_HAS_POINT_LIGHT
/* A particle leaving a point light: the direction uniform over the sphere, or over a spot light's
 * outer cone; returns the solid angle sampled times the cone factor (the particle's power over I). */
inline real emit_from_point_light(__global const StPointLight* pl, real u1, real u2, Ray* ray) {
    ray->origin = load_real3(pl->position);
    const real cos_outer = (real)pl->direction[3];
    real solid_angle = REAL(4.0) * ST_PI;
    if (cos_outer < REAL(-1.0)) {
        ray->direction = sample_sphere(u1, u2);
    } else {
        const real3 axis = load_real3(pl->direction);
        real3 t, bt;
        onb(axis, &t, &bt);
        const real z = REAL(1.0) - u1 * (REAL(1.0) - cos_outer);
        const real r = sqrt(fmax(REAL(0.0), REAL(1.0) - z * z));
        ray->direction = normalize(r * cos_turn(u2) * t + r * sin_turn(u2) * bt + z * axis);
        solid_angle = REAL(2.0) * ST_PI * (REAL(1.0) - cos_outer);
    }
    const real cone = cone_factor(dot(ray->direction, load_real3(pl->direction)), cos_outer, (real)pl->cos_inner);
    return solid_angle * cone;
}
#endif

#ifdef ST_HAS_BEAM_LIGHT
/* A particle leaving a beam: a point uniform over its cross-section (a disk, or a slit's
 * rectangle); returns the cross-section's area (the particle's power over E). */
inline real emit_from_beam(__global const StBeamLight* bl, real u1, real u2, Ray* ray) {
    const real3 dir = load_real3(bl->direction);
    ray->direction = dir;
    if (bl->center[3] == 0) {
        const real3 along = load_real3(bl->slit), across = cross(dir, along);
        const real hl = (real)bl->slit[3], hw = (real)bl->slit_half_width;
        ray->origin = load_real3(bl->center) + (REAL(2.0) * u1 - REAL(1.0)) * hw * across + (REAL(2.0) * u2 - REAL(1.0)) * hl * along;
        return REAL(4.0) * hw * hl;
    }
    real3 t, b;
    onb(dir, &t, &b);
    const real r = (real)bl->center[3] * sqrt(u1);
    ray->origin = load_real3(bl->center) + r * (cos_turn(u2) * t + sin_turn(u2) * b);
    return ST_PI * (real)bl->center[3] * (real)bl->center[3];
}
#endif

/* The magnitude whose float32 ulps bound how far emitter_point's y lies off its shape: the
 * parameters it is made from (a sphere's centre and radius, a rectangle's corner and edges). */
inline real emitter_point_scale(__global const StShape* shape) {
    const real3 a = fabs(load_real3(shape->a));
    const real m = fmax(fmax(a.x, a.y), a.z);
    if (shape->kind == ST_SHAPE_SPHERE) return m + (real)shape->a[3];
    const real3 e = fabs(load_real3(shape->u)) + fabs(load_real3(shape->v));
    return m + fmax(fmax(e.x, e.y), e.z);
}

/* A point y of an area light's shape, uniform by area, and the shape's outward normal there. */
inline void emitter_point(__global const StShape* shape, real u1, real u2, real3* y, real3* ny) {
    if (shape->kind == ST_SHAPE_SPHERE) {
        *ny = sample_sphere(u1, u2);
        *y = load_real3(shape->a) + (real)shape->a[3] * *ny;
    } else {
        *ny = load_real3(shape->n);
        *y = load_real3(shape->a) + u1 * load_real3(shape->u) + u2 * load_real3(shape->v);
    }
}

#endif
