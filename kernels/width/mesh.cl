/* Triangle meshes under an 8-wide BVH (StWideNode, kernels/shared/layout.h), over a ray width
 * (kernels/ray_width.cl): watertight ray/triangle intersection (Woop, Benthin and Wald, JCGT 2013)
 * and stack-based traversal, nearest child first.
 * - One ray (width 1) meets a node's eight child boxes in one real8 slab test, and a leaf block's
 *   eight triangles in one real8 watertight test: the vector lanes run across the tree's width.
 * - A packet (width 16) meets each child box and each triangle with its 16 rays at once, and visits
 *   a child when any of its rays enters it: dispersed rays leave one point in nearly one direction,
 *   so they visit almost the same nodes.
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

#if ST_RAY_WIDTH == 1
/* The triangles of block b that the ray meets at 0 < t < hit->t: the nearest (the first of equals)
 * becomes the hit. */
inline void intersect_block(const SceneRefs* sc, const Ray* ray, const RayShear* sh, __global const StTriangleBlock* b,
                            int live, Hit* hit) {
#pragma OPENCL FP_CONTRACT OFF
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
inline uint enter_children(__global const StWideNode* n, const Ray* ray, real3 inv_d, real t_max, int live, real* t) {
    const real3 o = ray->origin;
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
/* Each triangle of block b for the rays in `live`: where a ray finds it at 0 < t < hit->t, the hit
 * becomes that triangle. */
inline void W(intersect_block)(const SceneRefs* sc, const W(Ray)* ray, const W(RayShear)* sh, __global const StTriangleBlock* b,
                               rmask_t live, W(Hit)* hit) {
#pragma OPENCL FP_CONTRACT OFF
    for (uint k = 0; k < b->count; ++k) {
        const int index = (int)(b->first + k);
        __global const StTriangle* tri = sc->triangles + index;
        const rvec3_t a = v3_sub(RVEC3(((real3)(tri->v0[0], tri->v0[1], tri->v0[2]))), ray->origin);
        const rvec3_t bv = v3_sub(RVEC3(((real3)(tri->v1[0], tri->v1[1], tri->v1[2]))), ray->origin);
        const rvec3_t c = v3_sub(RVEC3(((real3)(tri->v2[0], tri->v2[1], tri->v2[2]))), ray->origin);
        const rreal_t az = W(component)(a, sh->kz), bz = W(component)(bv, sh->kz), cz = W(component)(c, sh->kz);
        ST_WATERTIGHT_AREAS(rreal_t, sh, W(component)(a, sh->kx), W(component)(a, sh->ky), az, W(component)(bv, sh->kx),
                            W(component)(bv, sh->ky), bz, W(component)(c, sh->kx), W(component)(c, sh->ky), cz);
        const rmask_t outside = ((u < 0) | (v < 0) | (w < 0)) & ((u > 0) | (v > 0) | (w > 0));
        if (m_all(outside)) continue;
        ST_WATERTIGHT_DISTANCE(rreal_t, sh, az, bz, cz);
        const rmask_t found = live & m_not(outside) & (det != 0) & (t > 0) & (t < hit->t);
        if (!m_any(found)) continue;
        hit->t = r_select(hit->t, t, found);
        hit->triangle = i_select(hit->triangle, (rint_t)(index), found);
        hit->shape = i_select(hit->shape, (rint_t)(-1), found);
        hit->material = i_select(hit->material, (rint_t)((int)tri->material), found);
        hit->u = r_select(hit->u, v / det, found); /* weight of v1 */
        hit->v = r_select(hit->v, w / det, found); /* weight of v2 */
    }
}

/* Which of node n's children any ray of `live` enters before its t_max (bit i for child i), and
 * the nearest such entry (t[i]). */
inline uint W(enter_children)(__global const StWideNode* n, const W(Ray)* ray, rvec3_t inv_d, rreal_t t_max, rmask_t live,
                              real* t) {
    const rvec3_t o = ray->origin;
    uint bits = 0;
    for (uint i = 0; i < n->count; ++i) {
        const rreal_t lx = ((real)n->lo[0][i] - o.x) * inv_d.x, hx = ((real)n->hi[0][i] - o.x) * inv_d.x;
        const rreal_t ly = ((real)n->lo[1][i] - o.y) * inv_d.y, hy = ((real)n->hi[1][i] - o.y) * inv_d.y;
        const rreal_t lz = ((real)n->lo[2][i] - o.z) * inv_d.z, hz = ((real)n->hi[2][i] - o.z) * inv_d.z;
        const rreal_t enter = fmax(fmax(fmin(lx, hx), fmin(ly, hy)), fmax(fmin(lz, hz), (rreal_t)(0)));
        const rreal_t leave = fmin(fmin(fmax(lx, hx), fmax(ly, hy)), fmin(fmax(lz, hz), t_max)) * REAL(1.0000004);
        const rmask_t in = live & (enter <= leave);
        if (!m_any(in)) continue;
        bits |= 1u << i;
        t[i] = r_min(r_select((rreal_t)(INFINITY), enter, in));
    }
    return bits;
}
#endif

/* Updates hit with the nearest triangle closer than hit->t of each ray in `live`; with any_hit, it
 * stops once every ray of `live` has met one (a shadow ray's test). The host builds no tree whose
 * traversal needs more than ST_BVH_STACK entries (host/geometry/wide_bvh.cpp), so none is lost. */
inline void W(intersect_mesh)(const SceneRefs* sc, const W(Ray)* ray, rmask_t live, W(Hit)* hit, bool any_hit) {
    if (sc->frame->bvh_node_count == 0) return;
    const W(RayShear) sh = W(ray_shear)(ray->direction);
    const rvec3_t inv_d = V3(REAL(1.0) / ray->direction.x, REAL(1.0) / ray->direction.y, REAL(1.0) / ray->direction.z);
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
                W(intersect_block)(sc, ray, &sh, sc->blocks + ref, live, hit);
                if (!sc->blocks[ref].more) break;
            }
            if (any_hit && m_all(m_not(live) | m_int(hit->triangle >= 0))) return;
            continue;
        }
        real t_child[ST_BVH_WIDTH];
        const uint bits = W(enter_children)(sc->nodes + ref, ray, inv_d, hit->t, live, t_child);
        push_children(stack, stack_t, &top, sc->nodes[ref].child, bits, t_child);
    }
}

#endif
