/* Triangle meshes under an 8-wide BVH (StWideNode, kernels/shared/layout.h), over a ray width
 * (kernels/ray_width.cl): watertight ray/triangle intersection (Woop, Benthin and Wald, JCGT 2013)
 * and stack-based traversal, nearest child first.
 * - One ray (width 1) meets a node's eight child boxes in one real8 slab test, and a leaf block's
 *   eight triangles in one real8 watertight test: the vector lanes run across the tree's width.
 * - A packet (width 16) meets each child box and each triangle with its 16 rays at once, and visits
 *   a child when any of its rays enters it: dispersed rays leave one point in nearly one direction,
 *   so they visit almost the same nodes. Where the rays' directions agree in sign on every axis,
 *   the packet as one interval (the box of its origins and of its inverse directions) meets all
 *   eight child boxes, or a leaf block's eight triangles' boxes, in one real8 test first, and only
 *   what it may enter is tested ray by ray (interval traversal, Boulos et al. 2006, as a filter:
 *   the same children are entered and the same triangles met).
 * The traversal loop and the watertight arithmetic are the same for both. Compiled in with
 * ST_HAS_MESH. No include guard: included once per width. */
#ifdef ST_HAS_MESH

#ifndef SPECTRACE_MESH_ONCE
#define SPECTRACE_MESH_ONCE
/* The watertight test's arithmetic over any vector type T: a triangle per lane (width 1) or a ray
 * per lane (width 16). From the vertices relative to the ray origin, in the shear's axes (kx, ky,
 * kz), the signed areas u, v, w opposite vertices 0, 1, 2. Edges and vertices are hit by exactly
 * one of two neighbouring triangles (the signed-area tests share their values). The caller turns
 * off fused multiply-adds (OpenCL C contracts a * b - c * d by default): a shared edge's signed area
 * must be the exact negative of its neighbour's, which fma(a, b, -c * d) is not; contracted, a ray
 * along an edge could miss both triangles (seen: a quad's diagonal through the origin, seen from
 * 1e-3, in float32). */
#define ST_WATERTIGHT_AREAS(T, sh, a_x, a_y, a_z, b_x, b_y, b_z, c_x, c_y, c_z)                       \
    const T ax = (a_x) - (sh)->sx * (a_z), ay = (a_y) - (sh)->sy * (a_z);                           \
    const T bx = (b_x) - (sh)->sx * (b_z), by = (b_y) - (sh)->sy * (b_z);                           \
    const T cx = (c_x) - (sh)->sx * (c_z), cy = (c_y) - (sh)->sy * (c_z);                           \
    const T u = cx * by - cy * bx;                                                                   \
    const T v = ax * cy - ay * cx;                                                                   \
    const T w = bx * ay - by * ax
/* ... then the determinant and the distance along the ray. */
#define ST_WATERTIGHT_DISTANCE(T, sh, a_z, b_z, c_z)                                                 \
    const T det = u + v + w;                                                                         \
    const T t = (u * ((sh)->sz * (a_z)) + v * ((sh)->sz * (b_z)) + w * ((sh)->sz * (c_z))) / det

/* Pushes the children in `bits` (references child[i], entered at t[i]) so that the nearest is
 * popped first: the pushed entries are sorted, farthest deepest. */
inline void push_children(uint* stack, real* stack_t, int* top, __global const uint* child, uint bits, const real* t) {
    const int base = *top;
    while (bits != 0) {
        const uint i = 31u - clz(bits & (0u - bits));
        bits &= bits - 1u;
        int j = (*top)++;
        for (; j > base && stack_t[j - 1] < t[i]; --j) {
            stack[j] = stack[j - 1];
            stack_t[j] = stack_t[j - 1];
        }
        stack[j] = child[i];
        stack_t[j] = t[i];
    }
}
#endif

/* Component k (0 x, 1 y, 2 z) of v, per ray. */
inline rreal_t W(component)(rvec3_t v, rint_t k) { return r_select(r_select(v.z, v.y, m_int(k == 1)), v.x, m_int(k == 0)); }

/* Per-ray constants of the watertight test: the axis of largest |d| becomes z, and the shear
 * that makes the ray the z axis. */
typedef struct {
    rint_t kx, ky, kz;
    rreal_t sx, sy, sz;
} W(RayShear);

inline W(RayShear) W(ray_shear)(rvec3_t d) {
    W(RayShear) s;
    const rreal_t ax = fabs(d.x), ay = fabs(d.y), az = fabs(d.z);
    s.kz = i_select(i_select((rint_t)(2), (rint_t)(1), ay > az), i_select((rint_t)(2), (rint_t)(0), ax > az), ax > ay);
    s.kx = i_select(s.kz + 1, (rint_t)(0), m_int(s.kz == 2));
    s.ky = i_select(s.kx + 1, (rint_t)(0), m_int(s.kx == 2));
    const rmask_t swap = W(component)(d, s.kz) < 0;
    const rint_t kx = s.kx;
    s.kx = i_select(s.kx, s.ky, swap);
    s.ky = i_select(s.ky, kx, swap);
    const rreal_t dz = W(component)(d, s.kz);
    s.sx = W(component)(d, s.kx) / dz;
    s.sy = W(component)(d, s.ky) / dz;
    s.sz = REAL(1.0) / dz;
    return s;
}

/* What a traversal computes once per ray: the watertight test's shear, the inverse direction and,
 * for a packet, its rays as one interval where their directions agree in sign on each axis. */
typedef struct {
    W(RayShear) sh;
    rvec3_t inv_d;
#if ST_RAY_WIDTH == 16
    bool interval;        /* the rays' directions agree in sign on every axis, their inverses finite */
    real3 o_lo, o_hi;     /* the live rays' origins' box */
    real3 inv_lo, inv_hi; /* and their inverse directions' */
    bool same_axes;       /* every live ray's shear has the axes k[0..2] (kx, ky, kz) */
    int k[3];
    rreal_t ok[3];        /* then each ray's origin along them */
#endif
} W(Traversal);

#if ST_RAY_WIDTH == 16
/* The smallest and largest value of v over the rays of `live` (the others count as +inf for the
 * smallest, -inf for the largest). */
inline real lane_low(lanes_t v, lmask_t live) { return r_min(select((lanes_t)(INFINITY), v, live)); }
inline real lane_high(lanes_t v, lmask_t live) { return max_lane(select((lanes_t)(-INFINITY), v, live)); }

/* Whether the values in [lo, hi] are finite and of one sign, none zero. */
inline bool one_sign(real lo, real hi) { return (lo > 0 || hi < 0) && isfinite(lo) && isfinite(hi); }

/* Along one axis, where the interval's rays may enter slabs [lo, hi] at the earliest (*enter) and
 * leave them at the latest (*leave): bounds on what each ray's own test computes, since every
 * rounding is monotonic and each ray's (near - o) * inv lies between the bounds' products. The
 * rays enter at lo and leave at hi where their inverses are positive, the other way round where
 * all are negative. */
inline void slab_bounds(real8 lo, real8 hi, real o_lo, real o_hi, real inv_lo, real inv_hi, real8* enter, real8* leave) {
    const bool up = inv_lo > 0;
    const real8 a = (up ? lo : hi) - (up ? o_hi : o_lo), b = (up ? hi : lo) - (up ? o_lo : o_hi);
    *enter = fmax(*enter, select(a * inv_hi, a * inv_lo, a >= 0));
    *leave = fmin(*leave, select(b * inv_lo, b * inv_hi, b >= 0));
}
#endif

inline W(Traversal) W(traversal_of)(const W(Ray)* ray, rmask_t live) {
    W(Traversal) tr;
    tr.sh = W(ray_shear)(ray->direction);
    tr.inv_d = V3(REAL(1.0) / ray->direction.x, REAL(1.0) / ray->direction.y, REAL(1.0) / ray->direction.z);
#if ST_RAY_WIDTH == 16
    tr.o_lo = (real3)(lane_low(ray->origin.x, live), lane_low(ray->origin.y, live), lane_low(ray->origin.z, live));
    tr.o_hi = (real3)(lane_high(ray->origin.x, live), lane_high(ray->origin.y, live), lane_high(ray->origin.z, live));
    tr.inv_lo = (real3)(lane_low(tr.inv_d.x, live), lane_low(tr.inv_d.y, live), lane_low(tr.inv_d.z, live));
    tr.inv_hi = (real3)(lane_high(tr.inv_d.x, live), lane_high(tr.inv_d.y, live), lane_high(tr.inv_d.z, live));
    tr.interval = one_sign(tr.inv_lo.x, tr.inv_hi.x) && one_sign(tr.inv_lo.y, tr.inv_hi.y) && one_sign(tr.inv_lo.z, tr.inv_hi.z);
    uint first = lane_bits(live);
    const uint l0 = first ? next_lane(&first) : 0u;
    tr.k[0] = lint_of(tr.sh.kx, l0);
    tr.k[1] = lint_of(tr.sh.ky, l0);
    tr.k[2] = lint_of(tr.sh.kz, l0);
    tr.same_axes = m_all(m_not(live) | (m_int(tr.sh.kx == tr.k[0]) & m_int(tr.sh.ky == tr.k[1]) & m_int(tr.sh.kz == tr.k[2])));
    for (int i = 0; i < 3; ++i) tr.ok[i] = W(component)(ray->origin, (rint_t)(tr.k[i]));
#endif
    return tr;
}

#if ST_RAY_WIDTH == 1
/* The triangles of block b that the ray meets at 0 < t < hit->t: the nearest (the first of equals)
 * becomes the hit. */
inline void intersect_block(const SceneRefs* sc, const Ray* ray, const Traversal* tr, __global const StTriangleBlock* b,
                            int live, Hit* hit) {
#pragma OPENCL FP_CONTRACT OFF
    const RayShear* sh = &tr->sh;
    const real ox = component(ray->origin, sh->kx), oy = component(ray->origin, sh->ky), oz = component(ray->origin, sh->kz);
    const real8 az = load_real8(b->v[sh->kz]) - oz, bz = load_real8(b->v[3 + sh->kz]) - oz, cz = load_real8(b->v[6 + sh->kz]) - oz;
    ST_WATERTIGHT_AREAS(real8, sh, load_real8(b->v[sh->kx]) - ox, load_real8(b->v[sh->ky]) - oy, az,
                        load_real8(b->v[3 + sh->kx]) - ox, load_real8(b->v[3 + sh->ky]) - oy, bz,
                        load_real8(b->v[6 + sh->kx]) - ox, load_real8(b->v[6 + sh->ky]) - oy, cz);
    const mask8_t inside = first_lanes8(b->count) & ~(((u < 0) | (v < 0) | (w < 0)) & ((u > 0) | (v > 0) | (w > 0)));
    if (!live || !any_set(inside)) return;
    ST_WATERTIGHT_DISTANCE(real8, sh, az, bz, cz);
    const int k = nearest_lane8(select((real8)(-1), t, inside & (det != 0) & (t > 0) & (t < hit->t)));
    if (k < 0) return;
    const real* ts = (const real*)&t;
    const int index = (int)(b->first + k);
    hit->t = ts[k];
    hit->triangle = index;
    hit->shape = -1;
    hit->material = (int)sc->triangles[index].material;
    hit->u = ((const real*)&v)[k] / ((const real*)&det)[k]; /* weight of v1 */
    hit->v = ((const real*)&w)[k] / ((const real*)&det)[k]; /* weight of v2 */
}

/* Which of node n's children the ray enters before t_max (bit i for child i), and where (t[i]). */
inline uint enter_children(__global const StWideNode* n, const Ray* ray, const Traversal* tr, real t_max, int live, real* t) {
    const real3 o = ray->origin, inv_d = tr->inv_d;
    const real8 lx = (load_real8(n->lo[0]) - o.x) * inv_d.x, hx = (load_real8(n->hi[0]) - o.x) * inv_d.x;
    const real8 ly = (load_real8(n->lo[1]) - o.y) * inv_d.y, hy = (load_real8(n->hi[1]) - o.y) * inv_d.y;
    const real8 lz = (load_real8(n->lo[2]) - o.z) * inv_d.z, hz = (load_real8(n->hi[2]) - o.z) * inv_d.z;
    const real8 enter = fmax(fmax(fmin(lx, hx), fmin(ly, hy)), fmax(fmin(lz, hz), (real8)(0)));
    /* A little slack on the exit keeps rays that graze a box's face from missing it. */
    const real8 leave = fmin(fmin(fmax(lx, hx), fmax(ly, hy)), fmin(fmax(lz, hz), (real8)(t_max))) * REAL(1.0000004);
    vstore8(enter, 0, t);
    return live ? bits8(enter <= leave) & ((1u << n->count) - 1u) : 0u;
}
#else
/* The triangles of block b whose boxes some ray of the interval may meet before t_max (bit k for
 * triangle k): every triangle a ray meets, since its hit point lies in the triangle's box. The
 * box's slack (1e-5 of the distance, some hundred float32 ulps) covers the watertight test's own
 * rounding of a point on an edge. */
inline uint triangles_in_interval(__global const StTriangleBlock* b, const Traversal_x16* tr, real t_max) {
    real8 enter = (real8)(0), leave = (real8)(t_max);
    const real* o_lo = (const real*)&tr->o_lo, *o_hi = (const real*)&tr->o_hi;
    const real* inv_lo = (const real*)&tr->inv_lo, *inv_hi = (const real*)&tr->inv_hi;
    for (int a = 0; a < 3; ++a) {
        const real8 p = load_real8(b->v[a]), q = load_real8(b->v[3 + a]), r = load_real8(b->v[6 + a]);
        slab_bounds(fmin(fmin(p, q), r), fmax(fmax(p, q), r), o_lo[a], o_hi[a], inv_lo[a], inv_hi[a], &enter, &leave);
    }
    return bits8(first_lanes8(b->count) & (enter * REAL(0.99999) <= leave * REAL(1.00001)));
}

/* Each triangle of block b for the rays in `live`: where a ray finds it at 0 < t < hit->t, the hit
 * becomes that triangle. */
inline void W(intersect_block)(const SceneRefs* sc, const W(Ray)* ray, const W(Traversal)* tr, __global const StTriangleBlock* b,
                               rmask_t live, W(Hit)* hit) {
#pragma OPENCL FP_CONTRACT OFF
    const W(RayShear)* sh = &tr->sh;
    for (uint maybe = tr->interval ? triangles_in_interval(b, tr, lane_high(hit->t, live)) : (1u << b->count) - 1u; maybe != 0;) {
        const uint k = next_lane(&maybe);
        const int index = (int)(b->first + k);
        /* The vertices relative to each ray's origin along its shear's axes (p: vertex 0, q: 1, r: 2). */
        rreal_t p[3], q[3], r[3];
        if (tr->same_axes) { /* the axes' components straight from the block, none chosen per ray */
            for (int i = 0; i < 3; ++i) {
                p[i] = (real)b->v[tr->k[i]][k] - tr->ok[i];
                q[i] = (real)b->v[3 + tr->k[i]][k] - tr->ok[i];
                r[i] = (real)b->v[6 + tr->k[i]][k] - tr->ok[i];
            }
        } else {
            const rvec3_t a = v3_sub(RVEC3(((real3)(b->v[0][k], b->v[1][k], b->v[2][k]))), ray->origin);
            const rvec3_t bv = v3_sub(RVEC3(((real3)(b->v[3][k], b->v[4][k], b->v[5][k]))), ray->origin);
            const rvec3_t c = v3_sub(RVEC3(((real3)(b->v[6][k], b->v[7][k], b->v[8][k]))), ray->origin);
            const rint_t axes[3] = {sh->kx, sh->ky, sh->kz};
            for (int i = 0; i < 3; ++i) {
                p[i] = W(component)(a, axes[i]);
                q[i] = W(component)(bv, axes[i]);
                r[i] = W(component)(c, axes[i]);
            }
        }
        const rreal_t az = p[2], bz = q[2], cz = r[2];
        ST_WATERTIGHT_AREAS(rreal_t, sh, p[0], p[1], az, q[0], q[1], bz, r[0], r[1], cz);
        const rmask_t outside = ((u < 0) | (v < 0) | (w < 0)) & ((u > 0) | (v > 0) | (w > 0));
        if (m_all(outside)) continue;
        ST_WATERTIGHT_DISTANCE(rreal_t, sh, az, bz, cz);
        const rmask_t found = live & m_not(outside) & (det != 0) & (t > 0) & (t < hit->t);
        if (!m_any(found)) continue;
        hit->t = r_select(hit->t, t, found);
        hit->triangle = i_select(hit->triangle, (rint_t)(index), found);
        hit->shape = i_select(hit->shape, (rint_t)(-1), found);
        hit->material = i_select(hit->material, (rint_t)((int)sc->triangles[index].material), found);
        hit->u = r_select(hit->u, v / det, found); /* weight of v1 */
        hit->v = r_select(hit->v, w / det, found); /* weight of v2 */
    }
}

/* The children of node n that some ray of the interval may enter before t_max: a superset of
 * those that enter_children finds ray by ray (the same slack on the exit). */
inline uint children_in_interval(__global const StWideNode* n, const Traversal_x16* tr, real t_max) {
    real8 enter = (real8)(0), leave = (real8)(t_max);
    slab_bounds(load_real8(n->lo[0]), load_real8(n->hi[0]), tr->o_lo.x, tr->o_hi.x, tr->inv_lo.x, tr->inv_hi.x, &enter, &leave);
    slab_bounds(load_real8(n->lo[1]), load_real8(n->hi[1]), tr->o_lo.y, tr->o_hi.y, tr->inv_lo.y, tr->inv_hi.y, &enter, &leave);
    slab_bounds(load_real8(n->lo[2]), load_real8(n->hi[2]), tr->o_lo.z, tr->o_hi.z, tr->inv_lo.z, tr->inv_hi.z, &enter, &leave);
    return bits8(enter <= leave * REAL(1.0000004)) & ((1u << n->count) - 1u);
}

/* Which of node n's children any ray of `live` enters before its t_max (bit i for child i), and
 * the nearest such entry (t[i]). */
inline uint W(enter_children)(__global const StWideNode* n, const W(Ray)* ray, const W(Traversal)* tr, rreal_t t_max, rmask_t live,
                              real* t) {
    const rvec3_t o = ray->origin, inv_d = tr->inv_d;
    uint bits = 0;
    for (uint maybe = tr->interval ? children_in_interval(n, tr, lane_high(t_max, live)) : (1u << n->count) - 1u; maybe != 0;) {
        const uint i = next_lane(&maybe);
        const rreal_t lx = ((real)n->lo[0][i] - o.x) * inv_d.x, hx = ((real)n->hi[0][i] - o.x) * inv_d.x;
        const rreal_t ly = ((real)n->lo[1][i] - o.y) * inv_d.y, hy = ((real)n->hi[1][i] - o.y) * inv_d.y;
        const rreal_t lz = ((real)n->lo[2][i] - o.z) * inv_d.z, hz = ((real)n->hi[2][i] - o.z) * inv_d.z;
        const rreal_t enter = fmax(fmax(fmin(lx, hx), fmin(ly, hy)), fmax(fmin(lz, hz), (rreal_t)(0)));
        const rreal_t leave = fmin(fmin(fmax(lx, hx), fmax(ly, hy)), fmin(fmax(lz, hz), t_max)) * REAL(1.0000004);
        const rmask_t in = live & (enter <= leave);
        if (!m_any(in)) continue;
        bits |= 1u << i;
        t[i] = lane_low(enter, in);
    }
    return bits;
}
#endif

/* Updates hit with the nearest triangle closer than hit->t of each ray in `live`; with any_hit, it
 * stops once every ray of `live` has met one (a shadow ray's test). The host builds no tree whose
 * traversal needs more than ST_BVH_STACK entries (host/geometry/wide_bvh.cpp), so none is lost. */
inline void W(intersect_mesh)(const SceneRefs* sc, const W(Ray)* ray, rmask_t live, W(Hit)* hit, bool any_hit) {
    if (sc->frame->bvh_node_count == 0) return;
    const W(Traversal) tr = W(traversal_of)(ray, live);
    uint stack[ST_BVH_STACK];
    real stack_t[ST_BVH_STACK];
    int top = 1;
    stack[0] = 0;
    stack_t[0] = 0;
    while (top > 0) {
        --top;
        /* Nodes entered beyond what was found since they were pushed are passed over. */
        if (!m_any(live & (stack_t[top] <= hit->t * REAL(1.0000004)))) continue;
        uint ref = stack[top];
        if (ref & ST_BVH_LEAF) {
            for (ref &= ~ST_BVH_LEAF;; ++ref) {
                W(intersect_block)(sc, ray, &tr, sc->blocks + ref, live, hit);
                if (!sc->blocks[ref].more) break;
            }
            if (any_hit && m_all(m_not(live) | m_int(hit->triangle >= 0))) return;
            continue;
        }
        real t_child[ST_BVH_WIDTH];
        const uint bits = W(enter_children)(sc->nodes + ref, ray, &tr, hit->t, live, t_child);
        push_children(stack, stack_t, &top, sc->nodes[ref].child, bits, t_child);
    }
}

#endif
