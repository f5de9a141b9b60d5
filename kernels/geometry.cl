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
    int shape;    /* index into the shape buffer, -1: none */
    int triangle; /* index into the triangle buffer, -1: none */
    int face;     /* convex: the face plane hit */
    real u, v;    /* triangle: barycentric coordinates of vertices 1 and 2 */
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

#ifdef ST_HAS_CONVEX
/* A convex polyhedron as the intersection of half-spaces (Haines, Graphics Gems II): the ray is
 * inside between the last entering plane and the first leaving one. Returns the nearer of the two
 * positive crossings (the far one when the origin is inside) and its face. */
inline real intersect_convex(__global const StShape* s, __global const StPlane* planes, const Ray* ray,
                             real t_max, int* face) {
    /* Early out against the bounding sphere. */
    const real3 f = ray->origin - load_real3(s->a);
    const real b = dot(f, ray->direction);
    const real r2 = (real)s->a[3] * (real)s->a[3];
    if (dot(f, f) > r2 && (b > 0 || dot(f, f) - b * b > r2)) return -1;
    real t_in = -INFINITY, t_out = INFINITY;
    int f_in = -1, f_out = -1;
    for (uint i = 0; i < s->plane_count; ++i) {
        __global const StPlane* p = planes + s->plane_first + i;
        const real3 n = (real3)(p->n[0], p->n[1], p->n[2]);
        const real dn = dot(ray->direction, n);
        const real dist = (real)p->d - dot(ray->origin, n); /* > 0: origin inside this half-space */
        if (dn == 0) {
            if (dist < 0) return -1;
            continue;
        }
        const real t = dist / dn;
        if (dn < 0) {
            if (t > t_in) { t_in = t; f_in = (int)i; }
        } else {
            if (t < t_out) { t_out = t; f_out = (int)i; }
        }
        if (t_in > t_out) return -1;
    }
    if (t_in > 0 && t_in < t_max) { *face = f_in; return t_in; }
    if (t_out > 0 && t_out < t_max && t_in <= 0) { *face = f_out; return t_out; }
    return -1;
}
#endif

/* Everything a kernel reads about the scene, gathered so functions take one argument. */
typedef struct {
    __constant const StFrame* frame;
    __global const StShape* shapes;
    __global const StPlane* planes;
    __global const StTriangle* triangles;
    __global const float* normals; /* 3 float4 per triangle with vertex normals */
    __global const StBvhNode* nodes;
    __global const StMaterial* materials;
    __global const StPointLight* lights;
    __global const float* spectra;
    uint lanes;
} SceneRefs;

/* The SceneRefs of a kernel whose parameters are ST_RENDER_PARAMS (kernels/shared/layout.h). */
#define ST_SCENE_REFS(lane_count) {frame, shapes, planes, triangles, normals, nodes, materials, lights, spectra, lane_count}

#include "mesh.cl"

/* The nearest hit of shape s closer than t_max (t = -1 for none); sets face for convex shapes. */
inline real intersect_shape(const SceneRefs* sc, __global const StShape* s, const Ray* ray, real t_max, int* face) {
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
#ifdef ST_HAS_CONVEX
    case ST_SHAPE_CONVEX:
        return intersect_convex(s, sc->planes, ray, t_max, face);
#endif
    default:
        return -1;
    }
}

inline Hit intersect_scene(const SceneRefs* sc, const Ray* ray, real t_max) {
    Hit hit = {t_max, -1, -1, -1, 0, 0};
    for (uint i = 0; i < sc->frame->shape_count; ++i) {
        int face = -1;
        const real t = intersect_shape(sc, sc->shapes + i, ray, hit.t, &face);
        if (t > 0) {
            hit.t = t;
            hit.shape = (int)i;
            hit.face = face;
        }
    }
#ifdef ST_HAS_MESH
    intersect_mesh(sc, ray, &hit);
#endif
    return hit;
}

inline bool occluded(const SceneRefs* sc, const Ray* ray, real t_max) {
    for (uint i = 0; i < sc->frame->shape_count; ++i) {
        int face = -1;
        if (intersect_shape(sc, sc->shapes + i, ray, t_max, &face) > 0) return true;
    }
#ifdef ST_HAS_MESH
    Hit hit = {t_max, -1, -1, -1, 0, 0};
    if (intersect_mesh(sc, ray, &hit)) return true;
#endif
    return false;
}

/* The geometric normal at p of the hit (unit length, not yet turned towards the viewer), and the
 * shading normal (interpolated vertex normals of a mesh; the geometric one elsewhere). The
 * sphere's is normalize(p - c): in the x-z slice through the centre that is the lecture's
 * [x/r0, 0, sqrt(1 - x^2/r0^2)]. */
inline real3 geometric_normal(const SceneRefs* sc, const Hit* hit, real3 p) {
#ifdef ST_HAS_MESH
    if (hit->triangle >= 0) return triangle_normal(sc->triangles + hit->triangle);
#endif
    __global const StShape* s = sc->shapes + hit->shape;
#ifdef ST_HAS_SPHERE
    /* normalize() rather than /r: p carries rounding error, and a unit normal matters more. */
    if (s->kind == ST_SHAPE_SPHERE) return normalize(p - load_real3(s->a));
#endif
#ifdef ST_HAS_CONVEX
    if (s->kind == ST_SHAPE_CONVEX) {
        __global const StPlane* pl = sc->planes + s->plane_first + hit->face;
        return (real3)(pl->n[0], pl->n[1], pl->n[2]);
    }
#endif
    return load_real3(s->n);
}

/* The hit point, put back on the surface it hit. o + t d carries rounding error of the size of |o|
 * and t (a few ulps of each), not of |p|: a point near the world origin, seen from afar, lay off
 * its surface by more than offset_ray_origin's 2^-17 |p|, and its next ray met the same surface
 * again (a plane through the origin had a dark pixel there, a slab at the origin lost 6 % of its
 * light). Made again from the surface's own parameters, its error is of the size of |p| and of
 * those: a plane's or a face's point is moved along the normal onto it, a sphere's to its radius,
 * a triangle's is made from its barycentric coordinates. */
inline real3 surface_point(const SceneRefs* sc, const Ray* ray, const Hit* hit) {
    const real3 p = ray->origin + hit->t * ray->direction;
#ifdef ST_HAS_MESH
    if (hit->triangle >= 0) {
        __global const StTriangle* t = sc->triangles + hit->triangle;
        return (REAL(1.0) - hit->u - hit->v) * (real3)(t->v0[0], t->v0[1], t->v0[2]) +
               hit->u * (real3)(t->v1[0], t->v1[1], t->v1[2]) + hit->v * (real3)(t->v2[0], t->v2[1], t->v2[2]);
    }
#endif
    __global const StShape* s = sc->shapes + hit->shape;
#ifdef ST_HAS_SPHERE
    if (s->kind == ST_SHAPE_SPHERE) {
        const real3 c = load_real3(s->a);
        return c + (real)s->a[3] * normalize(p - c);
    }
#endif
#ifdef ST_HAS_CONVEX
    if (s->kind == ST_SHAPE_CONVEX) {
        __global const StPlane* pl = sc->planes + s->plane_first + hit->face;
        const real3 n = (real3)(pl->n[0], pl->n[1], pl->n[2]);
        return p - n * (dot(n, p) - (real)pl->d);
    }
#endif
    const real3 n = load_real3(s->n); /* a plane or a rectangle */
    return p - n * (dot(n, p) - dot(n, load_real3(s->a)));
}

inline real3 shading_normal(const SceneRefs* sc, const Hit* hit, real3 geometric) {
#ifdef ST_HAS_MESH
    if (hit->triangle >= 0) return triangle_shading_normal(sc, hit, geometric);
#endif
    return geometric;
}

inline uint hit_material(const SceneRefs* sc, const Hit* hit) {
#ifdef ST_HAS_MESH
    if (hit->triangle >= 0) return sc->triangles[hit->triangle].material;
#endif
    return sc->shapes[hit->shape].material;
}

#endif
