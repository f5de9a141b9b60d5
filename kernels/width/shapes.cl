/* Rays and their intersection with the analytic shapes, over a ray width (kernels/ray_width.cl).
 * Each shape kind is compiled in only when the scene has one (ST_HAS_SPHERE, ST_HAS_PLANE,
 * ST_HAS_RECTANGLE, ST_HAS_CONVEX). Every test returns the distance per ray, -1 where it misses;
 * early outs are taken when every ray misses. No include guard: included once per width. */

typedef struct {
    rvec3_t origin;
    rvec3_t direction; /* unit length */
} W(Ray);

/* Where a ray met the scene, with what the surface record needs of the shape met (so a packet
 * never gathers from the shape buffer): its material, and the plane's normal or sphere's centre. */
typedef struct {
    rreal_t t;
    rint_t shape;    /* index into the shape buffer, -1: none */
    rint_t triangle; /* index into the triangle buffer, -1: none */
    rint_t face;     /* convex: the face plane hit */
    rreal_t u, v;    /* triangle: barycentric coordinates of vertices 1 and 2 */
    rint_t material;
    rint_t sphere;   /* nonzero: a sphere (geometric normal from the hit point) */
    rvec3_t normal;  /* a plane's, rectangle's or face's normal; a sphere's centre */
    rreal_t param;   /* a sphere's radius; else the plane's offset d (n . x = d) */
} W(Hit);

inline W(Hit) W(no_hit)(rreal_t t_max) {
    W(Hit) h;
    h.t = t_max;
    h.shape = h.triangle = h.face = h.material = (rint_t)(-1);
    h.u = h.v = (rreal_t)(0);
    h.sphere = (rint_t)(0);
    h.normal = RVEC3((real3)(0, 0, 1));
    h.param = (rreal_t)(0);
    return h;
}

inline rmask_t W(hit_something)(const W(Hit)* h) { return m_int((h->shape >= 0) | (h->triangle >= 0)); }

#ifdef ST_HAS_SPHERE
/* Robust ray/sphere (Haines et al., Ray Tracing Gems ch. 7): the discriminant from the distance of
 * the closest approach, and the stable quadratic roots, keep hits on the surface far from it. */
inline rreal_t W(intersect_sphere)(const W(Ray)* ray, real3 centre, real radius, rreal_t t_max) {
    const rvec3_t f = v3_sub(ray->origin, RVEC3(centre));
    const rreal_t b = -v3_dot(f, ray->direction);
    const rvec3_t closest = v3_add(f, v3_scale(ray->direction, b));
    const rreal_t disc = radius * radius - v3_dot(closest, closest);
    if (m_all(disc < 0)) return (rreal_t)(-1);
    const rreal_t c = v3_dot(f, f) - radius * radius;
    const rreal_t q = b + copysign(sqrt(fmax(disc, (rreal_t)(0))), b);
    const rreal_t t0 = c / q, t1 = q;
    const rreal_t t_near = fmin(t0, t1), t_far = fmax(t0, t1);
    rreal_t t = r_select((rreal_t)(-1), t_far, (t_far > 0) & (t_far < t_max));
    t = r_select(t, t_near, (t_near > 0) & (t_near < t_max));
    return r_select(t, (rreal_t)(-1), disc < 0);
}
#endif

#if defined(ST_HAS_PLANE) || defined(ST_HAS_RECTANGLE)
inline rreal_t W(intersect_plane)(const W(Ray)* ray, real3 point, real3 normal, rreal_t t_max) {
    const rreal_t denom = v3_dotr(ray->direction, normal);
    if (m_all(denom == 0)) return (rreal_t)(-1);
    const rreal_t t = v3_dotr(v3_sub(RVEC3(point), ray->origin), normal) / denom;
    return r_select((rreal_t)(-1), t, (denom != 0) & (t > 0) & (t < t_max));
}
#endif

#ifdef ST_HAS_CONVEX
/* A convex polyhedron as the intersection of half-spaces (Haines, Graphics Gems II): the ray is
 * inside between the last entering plane and the first leaving one. Returns the nearer of the two
 * positive crossings (the far one when the origin is inside) and its face. */
inline rreal_t W(intersect_convex)(__global const StShape* s, __global const StPlane* planes, const W(Ray)* ray,
                                 rreal_t t_max, rint_t* face) {
    /* Early out against the bounding sphere. */
    const rvec3_t f = v3_sub(ray->origin, RVEC3(load_real3(s->a)));
    const rreal_t b = v3_dot(f, ray->direction), ff = v3_dot(f, f);
    const real r2 = (real)s->a[3] * (real)s->a[3];
    rmask_t miss = (ff > r2) & ((b > 0) | (ff - b * b > r2));
    if (m_all(miss)) return (rreal_t)(-1);
    rreal_t t_in = (rreal_t)(-INFINITY), t_out = (rreal_t)(INFINITY);
    rint_t f_in = (rint_t)(-1), f_out = (rint_t)(-1);
    for (uint i = 0; i < s->plane_count; ++i) {
        __global const StPlane* p = planes + s->plane_first + i;
        const real3 n = (real3)(p->n[0], p->n[1], p->n[2]);
        const rreal_t dn = v3_dotr(ray->direction, n);
        const rreal_t dist = (real)p->d - v3_dotr(ray->origin, n); /* > 0: origin inside this half-space */
        const rreal_t t = dist / dn;
        miss |= (dn == 0) & (dist < 0);
        const rmask_t enter = (dn < 0) & (t > t_in), leave = (dn > 0) & (t < t_out);
        t_in = r_select(t_in, t, enter);
        f_in = i_select(f_in, (rint_t)((int)i), enter);
        t_out = r_select(t_out, t, leave);
        f_out = i_select(f_out, (rint_t)((int)i), leave);
        miss |= t_in > t_out;
        if (m_all_rarely(miss)) return (rreal_t)(-1);
    }
    const rmask_t in_hit = (t_in > 0) & (t_in < t_max);
    const rmask_t out_hit = (t_out > 0) & (t_out < t_max) & (t_in <= 0);
    *face = i_select(i_select((rint_t)(-1), f_out, out_hit), f_in, in_hit);
    const rreal_t t = r_select(r_select((rreal_t)(-1), t_out, out_hit), t_in, in_hit);
    return r_select(t, (rreal_t)(-1), miss);
}
#endif

/* The nearest hit of shape s closer than t_max (-1 for none); sets face for convex shapes. */
inline rreal_t W(intersect_shape)(const SceneRefs* sc, __global const StShape* s, const W(Ray)* ray, rreal_t t_max,
                                rint_t* face) {
    switch (s->kind) {
#ifdef ST_HAS_SPHERE
    case ST_SHAPE_SPHERE:
        return W(intersect_sphere)(ray, load_real3(s->a), (real)s->a[3], t_max);
#endif
#ifdef ST_HAS_PLANE
    case ST_SHAPE_PLANE:
        return W(intersect_plane)(ray, load_real3(s->a), load_real3(s->n), t_max);
#endif
#ifdef ST_HAS_RECTANGLE
    case ST_SHAPE_RECTANGLE: {
        const real3 corner = load_real3(s->a);
        const rreal_t t = W(intersect_plane)(ray, corner, load_real3(s->n), t_max);
        if (m_all(t < 0)) return (rreal_t)(-1);
        const rvec3_t w = v3_sub(v3_add(ray->origin, v3_scale(ray->direction, t)), RVEC3(corner));
        const rreal_t a = v3_dotr(w, load_real3(s->u)) * (real)s->u[3];
        const rreal_t b = v3_dotr(w, load_real3(s->v)) * (real)s->v[3];
        return r_select((rreal_t)(-1), t, (t > 0) & (a >= 0) & (a <= 1) & (b >= 0) & (b <= 1));
    }
#endif
#ifdef ST_HAS_CONVEX
    case ST_SHAPE_CONVEX:
        return W(intersect_convex)(s, sc->planes, ray, t_max, face);
#endif
    default:
        return (rreal_t)(-1);
    }
}
