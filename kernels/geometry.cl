/* Ray intersection with the scene's shapes. Each shape kind is compiled in only when the scene has
 * one (ST_HAS_SPHERE, ST_HAS_PLANE, ST_HAS_RECTANGLE). */
#ifndef SPECTRACE_GEOMETRY_CL
#define SPECTRACE_GEOMETRY_CL

#include "common.cl"

typedef struct {
    real3 origin;
    real3 direction; /* unit length */
} Ray;

typedef struct {
    real t;
    int shape; /* -1: no hit */
} Hit;

#ifdef ST_HAS_SPHERE
/* Robust ray/sphere (Haines et al., Ray Tracing Gems ch. 7): the discriminant from the distance of
 * the closest approach, and the stable quadratic roots, keep hits on the surface far from it. */
inline real intersect_sphere(const Ray* ray, real3 centre, real radius, real t_max) {
    const real3 f = ray->origin - centre;
    const real b = -dot(f, ray->direction);
    const real3 closest = f + b * ray->direction;
    const real disc = radius * radius - dot(closest, closest);
    if (disc < 0) return -1;
    const real c = dot(f, f) - radius * radius;
    const real q = b + copysign(sqrt(disc), b);
    const real t0 = c / q, t1 = q;
    const real t_near = fmin(t0, t1), t_far = fmax(t0, t1);
    if (t_near > 0 && t_near < t_max) return t_near;
    if (t_far > 0 && t_far < t_max) return t_far;
    return -1;
}
#endif

#if defined(ST_HAS_PLANE) || defined(ST_HAS_RECTANGLE)
inline real intersect_plane(const Ray* ray, real3 point, real3 normal, real t_max) {
    const real denom = dot(ray->direction, normal);
    if (denom == 0) return -1;
    const real t = dot(point - ray->origin, normal) / denom;
    return (t > 0 && t < t_max) ? t : -1;
}
#endif

inline real intersect_shape(__global const StShape* s, const Ray* ray, real t_max) {
    switch (s->kind) {
#ifdef ST_HAS_SPHERE
    case ST_SHAPE_SPHERE:
        return intersect_sphere(ray, load_real3(s->a), (real)s->a[3], t_max);
#endif
#ifdef ST_HAS_PLANE
    case ST_SHAPE_PLANE:
        return intersect_plane(ray, load_real3(s->a), load_real3(s->n), t_max);
#endif
#ifdef ST_HAS_RECTANGLE
    case ST_SHAPE_RECTANGLE: {
        const real3 corner = load_real3(s->a);
        const real t = intersect_plane(ray, corner, load_real3(s->n), t_max);
        if (t < 0) return -1;
        const real3 w = ray->origin + t * ray->direction - corner;
        const real a = dot(w, load_real3(s->u)) * (real)s->u[3];
        const real b = dot(w, load_real3(s->v)) * (real)s->v[3];
        return (a >= 0 && a <= 1 && b >= 0 && b <= 1) ? t : -1;
    }
#endif
    default:
        return -1;
    }
}

inline Hit intersect_scene(__global const StShape* shapes, uint count, const Ray* ray, real t_max) {
    Hit hit = {t_max, -1};
    for (uint i = 0; i < count; ++i) {
        const real t = intersect_shape(shapes + i, ray, hit.t);
        if (t > 0) {
            hit.t = t;
            hit.shape = (int)i;
        }
    }
    return hit;
}

inline bool occluded(__global const StShape* shapes, uint count, const Ray* ray, real t_max) {
    for (uint i = 0; i < count; ++i)
        if (intersect_shape(shapes + i, ray, t_max) > 0) return true;
    return false;
}

/* The geometric normal at p on shape s (unit length, not yet turned towards the viewer). The sphere's
 * is (p - c)/r: in the x-z slice through the centre that is the lecture's [x/r0, 0, sqrt(1 - x^2/r0^2)]. */
inline real3 shape_normal(__global const StShape* s, real3 p) {
#ifdef ST_HAS_SPHERE
    /* normalize() rather than /r: p carries rounding error, and a unit normal matters more. */
    if (s->kind == ST_SHAPE_SPHERE) return normalize(p - load_real3(s->a));
#endif
    return load_real3(s->n);
}

#endif
