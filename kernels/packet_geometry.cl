/* Geometry for a packet: up to 16 single-wavelength rays in structure-of-arrays form, lane l of
 * every vector belonging to ray l, intersected with the scene together in lanes_t arithmetic (one
 * float16 instruction tests 16 rays). Compiled only for dispersive scenes (ST_PACKETS,
 * kernels/packet.cl). The tests are the scalar ones of geometry.cl and mesh.cl written across
 * lanes, with the same robustness choices; a lane whose mask is off is never a hit. */
#ifndef SPECTRACE_PACKET_GEOMETRY_CL
#define SPECTRACE_PACKET_GEOMETRY_CL

#include "geometry.cl"

/* A vector of 16 three-vectors, one per lane. */
typedef struct {
    lanes_t x, y, z;
} lanes3;

inline lanes3 lanes3_of(real3 v) {
    lanes3 r = {(lanes_t)(v.x), (lanes_t)(v.y), (lanes_t)(v.z)};
    return r;
}
inline lanes3 add3(lanes3 a, lanes3 b) {
    lanes3 r = {a.x + b.x, a.y + b.y, a.z + b.z};
    return r;
}
inline lanes3 sub3(lanes3 a, lanes3 b) {
    lanes3 r = {a.x - b.x, a.y - b.y, a.z - b.z};
    return r;
}
inline lanes3 scale3(lanes3 a, lanes_t s) {
    lanes3 r = {a.x * s, a.y * s, a.z * s};
    return r;
}
inline lanes3 neg3(lanes3 a) {
    lanes3 r = {-a.x, -a.y, -a.z};
    return r;
}
inline lanes_t dot3(lanes3 a, lanes3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline lanes_t dot3r(lanes3 a, real3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline lanes3 normalize3(lanes3 a) { return scale3(a, rsqrt(dot3(a, a))); }
inline lanes3 select3(lanes3 a, lanes3 b, lmask_t m) {
    lanes3 r = {select(a.x, b.x, m), select(a.y, b.y, m), select(a.z, b.z, m)};
    return r;
}
inline real3 lane3_of(lanes3 v, uint l) { return (real3)(lane_of(v.x, l), lane_of(v.y, l), lane_of(v.z, l)); }

/* Writes one lane of a private vector (the inverse of lane_of). */
inline void set_lane(lanes_t* v, uint l, real x) { ((real*)v)[l] = x; }
inline void set_lint(lint_t* v, uint l, int x) { ((int*)v)[l] = x; }
inline int lint_of(lint_t v, uint l) { return ((const int*)&v)[l]; }
inline void set_lane3(lanes3* v, uint l, real3 x) {
    set_lane(&v->x, l, x.x);
    set_lane(&v->y, l, x.y);
    set_lane(&v->z, l, x.z);
}

/* The lanes set in m as the bits of an integer (bit l: lane l), to visit only those lanes:
 *   for (uint bits = lane_bits(m); bits;) { const uint l = next_lane(&bits); ... } */
inline uint lane_bits(lmask_t m) {
    const lint_t b = ST_IMASK(m) & (lint_t)(1, 2, 4, 8, 16, 32, 64, 128, 256, 512, 1024, 2048, 4096, 8192, 16384, 32768);
    const int8 h = b.lo | b.hi;
    const int4 q = h.lo | h.hi;
    const int2 d = q.lo | q.hi;
    return (uint)(d.x | d.y);
}
inline uint next_lane(uint* bits) {
    const uint l = 31u - clz(*bits & (0u - *bits));
    *bits &= *bits - 1u;
    return l;
}
inline uint popcount_lanes(lmask_t m) { return popcount(lane_bits(m)); }

/* offset_ray_origin (common.cl) per lane. */
inline lanes3 offset_origins(lanes3 p, lanes3 n) {
    const lanes_t m = fmax(fmax(fabs(p.x), fabs(p.y)), fabs(p.z));
    return add3(p, scale3(n, m * REAL(7.62939453125e-6) + REAL(1e-30)));
}

/* The nearest hit of each lane's ray: t (t_max where none), the shape or triangle (-1: none),
 * and, for shapes, what geometric_normal (geometry.cl) would find: the normal of a plane,
 * rectangle or convex face, or the centre of a sphere (normal from the hit point). */
typedef struct {
    lanes_t t;
    lint_t shape, triangle, face;
    lanes_t u, v;
    lint_t material;
    lint_t sphere; /* -1: the normal is normalize(p - centre) */
    lanes3 normal, centre;
    lanes_t param; /* shapes: a sphere's radius, else the plane's offset d (n . x = d) */
} PacketHit;

#ifdef ST_HAS_SPHERE
inline lanes_t packet_sphere(const lanes3* o, const lanes3* d, real3 centre, real radius, lanes_t t_max) {
    const lanes3 f = sub3(*o, lanes3_of(centre));
    const lanes_t b = -dot3(f, *d);
    const lanes3 closest = add3(f, scale3(*d, b));
    const lanes_t disc = radius * radius - dot3(closest, closest);
    const lanes_t c = dot3(f, f) - radius * radius;
    const lanes_t q = b + copysign(sqrt(fmax(disc, (lanes_t)(0))), b);
    const lanes_t t0 = c / q, t1 = q;
    const lanes_t t_near = fmin(t0, t1), t_far = fmax(t0, t1);
    lanes_t t = select((lanes_t)(-1), t_far, (t_far > 0) & (t_far < t_max));
    t = select(t, t_near, (t_near > 0) & (t_near < t_max));
    return select(t, (lanes_t)(-1), disc < 0);
}
#endif

#if defined(ST_HAS_PLANE) || defined(ST_HAS_RECTANGLE)
inline lanes_t packet_plane(const lanes3* o, const lanes3* d, real3 point, real3 normal, lanes_t t_max) {
    const lanes_t denom = dot3r(*d, normal);
    const lanes_t t = dot3r(sub3(lanes3_of(point), *o), normal) / denom;
    return select((lanes_t)(-1), t, (denom != 0) & (t > 0) & (t < t_max));
}
#endif

#ifdef ST_HAS_CONVEX
/* intersect_convex (geometry.cl) per lane: the slab of every face plane. */
inline lanes_t packet_convex(__global const StShape* s, __global const StPlane* planes, const lanes3* o,
                             const lanes3* d, lanes_t t_max, lint_t* face, lanes3* normal, lanes_t* plane_d) {
    const lanes3 f = sub3(*o, lanes3_of(load_real3(s->a)));
    const lanes_t b = dot3(f, *d), ff = dot3(f, f);
    const real r2 = (real)s->a[3] * (real)s->a[3];
    lmask_t miss = (ff > r2) & ((b > 0) | (ff - b * b > r2));
    if (all(miss)) return (lanes_t)(-1);
    lanes_t t_in = (lanes_t)(-INFINITY), t_out = (lanes_t)(INFINITY);
    lint_t f_in = (lint_t)(-1), f_out = (lint_t)(-1);
    lanes3 n_in = lanes3_of((real3)(0)), n_out = n_in;
    lanes_t d_in = (lanes_t)(0), d_out = d_in;
    for (uint i = 0; i < s->plane_count; ++i) {
        __global const StPlane* p = planes + s->plane_first + i;
        const real3 n = (real3)(p->n[0], p->n[1], p->n[2]);
        const lanes_t dn = dot3r(*d, n);
        const lanes_t dist = (real)p->d - dot3r(*o, n);
        const lanes_t t = dist / dn;
        miss |= (dn == 0) & (dist < 0);
        const lmask_t enter = (dn < 0) & (t > t_in), leave = (dn > 0) & (t < t_out);
        t_in = select(t_in, t, enter);
        f_in = select(f_in, (lint_t)(i), ST_IMASK(enter));
        if (normal) n_in = select3(n_in, lanes3_of(n), enter);
        if (plane_d) d_in = select(d_in, (lanes_t)((real)p->d), enter);
        t_out = select(t_out, t, leave);
        f_out = select(f_out, (lint_t)(i), ST_IMASK(leave));
        if (normal) n_out = select3(n_out, lanes3_of(n), leave);
        if (plane_d) d_out = select(d_out, (lanes_t)((real)p->d), leave);
        miss |= t_in > t_out;
        if (all(miss)) return (lanes_t)(-1);
    }
    const lmask_t in_hit = (t_in > 0) & (t_in < t_max);
    const lmask_t out_hit = (t_out > 0) & (t_out < t_max) & (t_in <= 0);
    if (face) *face = select(select((lint_t)(-1), f_out, ST_IMASK(out_hit)), f_in, ST_IMASK(in_hit));
    if (normal) *normal = select3(n_out, n_in, in_hit);
    if (plane_d) *plane_d = select(d_out, d_in, in_hit);
    const lanes_t t = select(select((lanes_t)(-1), t_out, out_hit), t_in, in_hit);
    return select(t, (lanes_t)(-1), miss);
}
#endif

#ifdef ST_HAS_MESH
/* Lane-wise component k (0 x, 1 y, 2 z) of v. */
inline lanes_t component_lanes(lanes3 v, lint_t k) {
    return select(select(v.z, v.y, ST_LMASK(k == 1)), v.x, ST_LMASK(k == 0));
}

/* ray_shear (mesh.cl) per lane. */
typedef struct {
    lint_t kx, ky, kz;
    lanes_t sx, sy, sz;
} PacketShear;

inline PacketShear packet_shear(const lanes3* d) {
    PacketShear s;
    const lanes_t ax = fabs(d->x), ay = fabs(d->y), az = fabs(d->z);
    s.kz = select(select((lint_t)(2), (lint_t)(1), ST_IMASK(ay > az)), select((lint_t)(2), (lint_t)(0), ST_IMASK(ax > az)),
                  ST_IMASK(ax > ay));
    s.kx = select(s.kz + 1, (lint_t)(0), s.kz == 2);
    s.ky = select(s.kx + 1, (lint_t)(0), s.kx == 2);
    const lint_t swap = ST_IMASK(component_lanes(*d, s.kz) < 0);
    const lint_t kx = s.kx;
    s.kx = select(s.kx, s.ky, swap);
    s.ky = select(s.ky, kx, swap);
    const lanes_t dz = component_lanes(*d, s.kz);
    s.sx = component_lanes(*d, s.kx) / dz;
    s.sy = component_lanes(*d, s.ky) / dz;
    s.sz = REAL(1.0) / dz;
    return s;
}

/* intersect_triangle (mesh.cl, Woop et al.'s watertight test) per lane; lanes off in `live` are
 * not tested. Updates hit where a lane finds a nearer triangle. */
inline void packet_triangle(const lanes3* o, const PacketShear* sh, __global const StTriangle* tri, int index,
                            lmask_t live, PacketHit* hit) {
    const lanes3 a = sub3(lanes3_of((real3)(tri->v0[0], tri->v0[1], tri->v0[2])), *o);
    const lanes3 b = sub3(lanes3_of((real3)(tri->v1[0], tri->v1[1], tri->v1[2])), *o);
    const lanes3 c = sub3(lanes3_of((real3)(tri->v2[0], tri->v2[1], tri->v2[2])), *o);
    const lanes_t az = component_lanes(a, sh->kz), bz = component_lanes(b, sh->kz), cz = component_lanes(c, sh->kz);
    const lanes_t ax = component_lanes(a, sh->kx) - sh->sx * az, ay = component_lanes(a, sh->ky) - sh->sy * az;
    const lanes_t bx = component_lanes(b, sh->kx) - sh->sx * bz, by = component_lanes(b, sh->ky) - sh->sy * bz;
    const lanes_t cx = component_lanes(c, sh->kx) - sh->sx * cz, cy = component_lanes(c, sh->ky) - sh->sy * cz;
    const lanes_t u = cx * by - cy * bx;
    const lanes_t v = ax * cy - ay * cx;
    const lanes_t w = bx * ay - by * ax;
    const lmask_t outside = ((u < 0) | (v < 0) | (w < 0)) & ((u > 0) | (v > 0) | (w > 0));
    const lanes_t det = u + v + w;
    const lanes_t t = (u * (sh->sz * az) + v * (sh->sz * bz) + w * (sh->sz * cz)) / det;
    const lmask_t found = live & ~outside & (det != 0) & (t > 0) & (t < hit->t);
    if (!any(found)) return;
    hit->t = select(hit->t, t, found);
    hit->triangle = select(hit->triangle, (lint_t)(index), ST_IMASK(found));
    hit->shape = select(hit->shape, (lint_t)(-1), ST_IMASK(found));
    hit->u = select(hit->u, v / det, found);
    hit->v = select(hit->v, w / det, found);
}

/* hit_box (mesh.cl) per lane: which live lanes enter the box before their nearest hit so far. */
inline lmask_t packet_box(__global const StBvhNode* n, const lanes3* o, const lanes3* inv_d, lanes_t t_max,
                          lmask_t live, lanes_t* t_near) {
    const lanes_t lx = ((real)n->lo[0] - o->x) * inv_d->x, hx = ((real)n->hi[0] - o->x) * inv_d->x;
    const lanes_t ly = ((real)n->lo[1] - o->y) * inv_d->y, hy = ((real)n->hi[1] - o->y) * inv_d->y;
    const lanes_t lz = ((real)n->lo[2] - o->z) * inv_d->z, hz = ((real)n->hi[2] - o->z) * inv_d->z;
    const lanes_t enter = fmax(fmax(fmin(lx, hx), fmin(ly, hy)), fmax(fmin(lz, hz), (lanes_t)(0)));
    const lanes_t leave = fmin(fmin(fmax(lx, hx), fmax(ly, hy)), fmin(fmax(lz, hz), t_max)) * REAL(1.0000004);
    const lmask_t in = live & (enter <= leave);
    *t_near = select((lanes_t)(INFINITY), enter, in);
    return in;
}

/* Packet traversal: a node is visited when any live lane enters it, the child nearer to the
 * nearest entering lane first. Dispersed rays leave one point in nearly one direction, so the
 * lanes visit almost the same nodes. */
inline void packet_mesh(const SceneRefs* sc, const lanes3* o, const lanes3* d, lmask_t live, PacketHit* hit) {
    if (sc->frame->bvh_node_count == 0) return;
    const PacketShear sh = packet_shear(d);
    const lanes3 inv_d = {REAL(1.0) / d->x, REAL(1.0) / d->y, REAL(1.0) / d->z};
    uint stack[ST_BVH_STACK];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        __global const StBvhNode* n = sc->nodes + stack[--top];
        lanes_t t_node;
        const lmask_t in = packet_box(n, o, &inv_d, hit->t, live, &t_node);
        if (!any(in)) continue;
        if (n->count > 0) {
            for (uint i = n->left_first; i < n->left_first + n->count; ++i)
                packet_triangle(o, &sh, sc->triangles + i, (int)i, in, hit);
        } else if (top + 2 <= ST_BVH_STACK) {
            __global const StBvhNode* l = sc->nodes + n->left_first;
            lanes_t tl, tr;
            const lmask_t hl = packet_box(l, o, &inv_d, hit->t, in, &tl);
            const lmask_t hr = packet_box(l + 1, o, &inv_d, hit->t, in, &tr);
            const bool any_l = any(hl), any_r = any(hr);
            const bool left_first = -max_lane(-tl) < -max_lane(-tr); /* the nearest lane's entries */
            if (any_l && any_r) {
                stack[top++] = left_first ? n->left_first + 1 : n->left_first;
                stack[top++] = left_first ? n->left_first : n->left_first + 1;
            } else if (any_l) {
                stack[top++] = n->left_first;
            } else if (any_r) {
                stack[top++] = n->left_first + 1;
            }
        }
    }
}
#endif

/* The distance to shape s along every lane's ray, if closer than t_max (else -1); a convex shape
 * also gives the face, its normal and its plane's offset d where asked (not null). */
inline lanes_t packet_shape(const SceneRefs* sc, __global const StShape* s, const lanes3* o, const lanes3* d, lanes_t t_max,
                            lint_t* face, lanes3* normal, lanes_t* plane_d) {
    switch (s->kind) {
#ifdef ST_HAS_SPHERE
    case ST_SHAPE_SPHERE:
        return packet_sphere(o, d, load_real3(s->a), (real)s->a[3], t_max);
#endif
#ifdef ST_HAS_PLANE
    case ST_SHAPE_PLANE:
        return packet_plane(o, d, load_real3(s->a), load_real3(s->n), t_max);
#endif
#ifdef ST_HAS_RECTANGLE
    case ST_SHAPE_RECTANGLE: {
        const real3 corner = load_real3(s->a);
        const lanes_t t = packet_plane(o, d, corner, load_real3(s->n), t_max);
        const lanes3 w = sub3(add3(*o, scale3(*d, t)), lanes3_of(corner));
        const lanes_t a = dot3r(w, load_real3(s->u)) * (real)s->u[3];
        const lanes_t b = dot3r(w, load_real3(s->v)) * (real)s->v[3];
        return select((lanes_t)(-1), t, (t > 0) & (a >= 0) & (a <= 1) & (b >= 0) & (b <= 1));
    }
#endif
#ifdef ST_HAS_CONVEX
    case ST_SHAPE_CONVEX:
        return packet_convex(s, sc->planes, o, d, t_max, face, normal, plane_d);
#endif
    default:
        return (lanes_t)(-1);
    }
}

/* The nearest surface closer than t_max of every live lane's ray (intersect_scene, geometry.cl,
 * across lanes). */
inline PacketHit packet_intersect(const SceneRefs* sc, const lanes3* o, const lanes3* d, lmask_t live, lanes_t t_max) {
    PacketHit hit;
    hit.t = t_max;
    hit.shape = (lint_t)(-1);
    hit.triangle = (lint_t)(-1);
    hit.face = (lint_t)(-1);
    hit.u = (lanes_t)(0);
    hit.v = (lanes_t)(0);
    hit.material = (lint_t)(-1);
    hit.sphere = (lint_t)(0);
    hit.normal = lanes3_of((real3)(0, 0, 1));
    hit.centre = hit.normal;
    hit.param = (lanes_t)(0);
    for (uint i = 0; i < sc->frame->shape_count; ++i) {
        __global const StShape* s = sc->shapes + i;
        lint_t face = (lint_t)(-1);
        lanes3 normal = lanes3_of(load_real3(s->n));
        /* surface_point's parameter: a sphere's radius, a plane's or a face's offset along its normal */
        lanes_t param = (lanes_t)(s->kind == ST_SHAPE_SPHERE ? (real)s->a[3] : dot(load_real3(s->n), load_real3(s->a)));
        const lanes_t t = packet_shape(sc, s, o, d, hit.t, &face, &normal, &param);
        const lmask_t nearer = live & (t > 0);
        if (!any(nearer)) continue;
        const lint_t nearer_i = ST_IMASK(nearer);
        hit.t = select(hit.t, t, nearer);
        hit.shape = select(hit.shape, (lint_t)((int)i), nearer_i);
        hit.face = select(hit.face, face, nearer_i);
        hit.material = select(hit.material, (lint_t)((int)s->material), nearer_i);
        hit.param = select(hit.param, param, nearer);
        const bool sphere = s->kind == ST_SHAPE_SPHERE;
        hit.sphere = select(hit.sphere, (lint_t)(sphere ? -1 : 0), nearer_i);
        if (sphere) hit.centre = select3(hit.centre, lanes3_of(load_real3(s->a)), nearer);
        else hit.normal = select3(hit.normal, normal, nearer);
    }
#if defined(ST_HAS_MESH) && !defined(ST_PACKET_BVH_PER_RAY)
    packet_mesh(sc, o, d, live, &hit);
#elif defined(ST_HAS_MESH)
    /* The alternative measured against packet traversal (docs/performance.md): each live lane
     * walks the BVH alone with the scalar code. Build with -DST_PACKET_BVH_PER_RAY to compare. */
    for (uint bits = lane_bits(live); bits;) {
        const uint l = next_lane(&bits);
        const Ray ray = {lane3_of(*o, l), lane3_of(*d, l)};
        Hit h = {lane_of(hit.t, l), -1, -1, -1, 0, 0};
        if (!intersect_mesh(sc, &ray, &h)) continue;
        set_lane(&hit.t, l, h.t);
        set_lint(&hit.triangle, l, h.triangle);
        set_lint(&hit.shape, l, -1);
        set_lane(&hit.u, l, h.u);
        set_lane(&hit.v, l, h.v);
    }
#endif
    return hit;
}

/* The live lanes whose ray meets something closer than t_max (occluded, geometry.cl, across
 * lanes): a shadow ray's test, done when every live lane is blocked. */
inline lmask_t packet_occluded(const SceneRefs* sc, const lanes3* o, const lanes3* d, lmask_t live, lanes_t t_max) {
    lmask_t blocked = ~live;
    for (uint i = 0; i < sc->frame->shape_count && !all(blocked); ++i)
        blocked |= packet_shape(sc, sc->shapes + i, o, d, t_max, 0, 0, 0) > 0;
#ifdef ST_HAS_MESH
    if (!all(blocked)) {
        PacketHit hit;
        hit.t = t_max;
        hit.shape = hit.triangle = (lint_t)(-1);
        hit.u = hit.v = (lanes_t)(0);
        packet_mesh(sc, o, d, ~blocked, &hit);
        blocked |= ST_LMASK(hit.triangle >= 0);
    }
#endif
    return live & blocked;
}

/* Lane l of a packet hit as the scalar Hit of geometry.cl. */
inline Hit packet_hit_lane(const PacketHit* h, uint l) {
    Hit hit = {lane_of(h->t, l), lint_of(h->shape, l), lint_of(h->triangle, l), lint_of(h->face, l), lane_of(h->u, l),
               lane_of(h->v, l)};
    return hit;
}

#endif
