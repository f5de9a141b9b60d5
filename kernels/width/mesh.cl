/* Triangle meshes under a BVH, over a ray width (kernels/ray_width.cl): watertight ray/triangle
 * intersection (Woop, Benthin and Wald, JCGT 2013) and stack-based traversal, nearer child first.
 * A packet visits a node when any of its rays enters it, the child nearer to its nearest entering
 * ray first: dispersed rays leave one point in nearly one direction, so they visit almost the same
 * nodes. Compiled in with ST_HAS_MESH. No include guard: included once per width. */
#ifdef ST_HAS_MESH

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

/* Triangle `index` for the rays in `live`: where one finds it at 0 < t < hit->t, the hit becomes
 * that triangle. Edges and vertices are hit by exactly one of two neighbouring triangles (the
 * signed-area tests share their values). */
inline void W(intersect_triangle)(const W(Ray)* ray, const W(RayShear)* sh, __global const StTriangle* tri, int index,
                                  rmask_t live, W(Hit)* hit) {
    /* No fused multiply-adds here (OpenCL C contracts a * b - c * d by default): a shared edge's
     * signed area must be the exact negative of its neighbour's, which fma(a, b, -c * d) is not;
     * contracted, a ray along an edge could miss both triangles (seen: a quad's diagonal through
     * the origin, seen from 1e-3, in float32). */
#pragma OPENCL FP_CONTRACT OFF
    const rvec3_t a = v3_sub(RVEC3(((real3)(tri->v0[0], tri->v0[1], tri->v0[2]))), ray->origin);
    const rvec3_t b = v3_sub(RVEC3(((real3)(tri->v1[0], tri->v1[1], tri->v1[2]))), ray->origin);
    const rvec3_t c = v3_sub(RVEC3(((real3)(tri->v2[0], tri->v2[1], tri->v2[2]))), ray->origin);
    const rreal_t az = W(component)(a, sh->kz), bz = W(component)(b, sh->kz), cz = W(component)(c, sh->kz);
    const rreal_t ax = W(component)(a, sh->kx) - sh->sx * az, ay = W(component)(a, sh->ky) - sh->sy * az;
    const rreal_t bx = W(component)(b, sh->kx) - sh->sx * bz, by = W(component)(b, sh->ky) - sh->sy * bz;
    const rreal_t cx = W(component)(c, sh->kx) - sh->sx * cz, cy = W(component)(c, sh->ky) - sh->sy * cz;
    const rreal_t u = cx * by - cy * bx;
    const rreal_t v = ax * cy - ay * cx;
    const rreal_t w = bx * ay - by * ax;
    const rmask_t outside = ((u < 0) | (v < 0) | (w < 0)) & ((u > 0) | (v > 0) | (w > 0));
    if (m_all(outside)) return;
    const rreal_t det = u + v + w;
    const rreal_t t_scaled = u * (sh->sz * az) + v * (sh->sz * bz) + w * (sh->sz * cz);
    const rreal_t t = t_scaled / det;
    const rmask_t found = live & m_not(outside) & (det != 0) & (t > 0) & (t < hit->t);
    if (!m_any(found)) return;
    hit->t = r_select(hit->t, t, found);
    hit->triangle = i_select(hit->triangle, (rint_t)(index), found);
    hit->shape = i_select(hit->shape, (rint_t)(-1), found);
    hit->material = i_select(hit->material, (rint_t)((int)tri->material), found);
    hit->u = r_select(hit->u, v / det, found); /* weight of v1 */
    hit->v = r_select(hit->v, w / det, found); /* weight of v2 */
}

/* Which rays of `live` enter box n before t_max, and where (*t_near; infinity for the others). */
inline rmask_t W(hit_box)(__global const StBvhNode* n, const W(Ray)* ray, rvec3_t inv_d, rreal_t t_max, rmask_t live,
                        rreal_t* t_near) {
    const rvec3_t o = ray->origin;
    const rreal_t lx = ((real)n->lo[0] - o.x) * inv_d.x, hx = ((real)n->hi[0] - o.x) * inv_d.x;
    const rreal_t ly = ((real)n->lo[1] - o.y) * inv_d.y, hy = ((real)n->hi[1] - o.y) * inv_d.y;
    const rreal_t lz = ((real)n->lo[2] - o.z) * inv_d.z, hz = ((real)n->hi[2] - o.z) * inv_d.z;
    const rreal_t enter = fmax(fmax(fmin(lx, hx), fmin(ly, hy)), fmax(fmin(lz, hz), (rreal_t)(0)));
    /* A little slack on the exit keeps rays that graze a box's face from missing it. */
    const rreal_t leave = fmin(fmin(fmax(lx, hx), fmax(ly, hy)), fmin(fmax(lz, hz), t_max)) * REAL(1.0000004);
    const rmask_t in = live & (enter <= leave);
    *t_near = r_select((rreal_t)(INFINITY), enter, in);
    return in;
}

/* Updates hit with the nearest triangle closer than hit->t of each ray in `live`. The host builds
 * no BVH deeper than the stack holds (ST_BVH_STACK, kernels/shared/layout.h), so no node is lost. */
inline void W(intersect_mesh)(const SceneRefs* sc, const W(Ray)* ray, rmask_t live, W(Hit)* hit) {
    if (sc->frame->bvh_node_count == 0) return;
    const W(RayShear) sh = W(ray_shear)(ray->direction);
    const rvec3_t inv_d = V3(REAL(1.0) / ray->direction.x, REAL(1.0) / ray->direction.y, REAL(1.0) / ray->direction.z);
    uint stack[ST_BVH_STACK];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        __global const StBvhNode* n = sc->nodes + stack[--top];
        rreal_t t_node;
        const rmask_t in = W(hit_box)(n, ray, inv_d, hit->t, live, &t_node);
        if (!m_any(in)) continue;
        if (n->count > 0) {
            for (uint i = n->left_first; i < n->left_first + n->count; ++i)
                W(intersect_triangle)(ray, &sh, sc->triangles + i, (int)i, in, hit);
            continue;
        }
        __global const StBvhNode* l = sc->nodes + n->left_first;
        rreal_t tl, tr;
        const bool hl = m_any(W(hit_box)(l, ray, inv_d, hit->t, in, &tl));
        const bool hr = m_any(W(hit_box)(l + 1, ray, inv_d, hit->t, in, &tr));
        /* Visit the nearer child first: push it last. */
        const bool left_first = r_min(tl) < r_min(tr);
        if (hl && hr) {
            stack[top++] = left_first ? n->left_first + 1 : n->left_first;
            stack[top++] = left_first ? n->left_first : n->left_first + 1;
        } else if (hl) {
            stack[top++] = n->left_first;
        } else if (hr) {
            stack[top++] = n->left_first + 1;
        }
    }
}

#endif
