/* Triangle meshes under a BVH: watertight ray/triangle intersection (Woop, Benthin and Wald,
 * JCGT 2013) and stack-based traversal, nearest child first. Compiled in with ST_HAS_MESH. */
#ifndef SPECTRACE_MESH_CL
#define SPECTRACE_MESH_CL

#ifdef ST_HAS_MESH

#define ST_BVH_STACK 64

inline real component(real3 v, int k) { return k == 0 ? v.x : (k == 1 ? v.y : v.z); }

/* Per-ray constants of the watertight test: the axis of largest |d| becomes z, and the shear
 * that makes the ray the z axis. */
typedef struct {
    int kx, ky, kz;
    real sx, sy, sz;
} RayShear;

inline RayShear ray_shear(real3 d) {
    RayShear s;
    const real3 a = fabs(d);
    s.kz = (a.x > a.y) ? (a.x > a.z ? 0 : 2) : (a.y > a.z ? 1 : 2);
    s.kx = s.kz == 2 ? 0 : s.kz + 1;
    s.ky = s.kx == 2 ? 0 : s.kx + 1;
    if (component(d, s.kz) < 0) {
        const int t = s.kx;
        s.kx = s.ky;
        s.ky = t;
    }
    const real dz = component(d, s.kz);
    s.sx = component(d, s.kx) / dz;
    s.sy = component(d, s.ky) / dz;
    s.sz = REAL(1.0) / dz;
    return s;
}

/* Hit at 0 < t < *t_max: updates *t_max and the barycentrics. Edges and vertices are hit by
 * exactly one of two neighbouring triangles (the signed-area tests share their values). */
inline bool intersect_triangle(const Ray* ray, const RayShear* sh, __global const StTriangle* tri, real* t_max,
                               real* bu, real* bv) {
    const real3 o = ray->origin;
    const real3 a = (real3)(tri->v0[0], tri->v0[1], tri->v0[2]) - o;
    const real3 b = (real3)(tri->v1[0], tri->v1[1], tri->v1[2]) - o;
    const real3 c = (real3)(tri->v2[0], tri->v2[1], tri->v2[2]) - o;
    const real az = component(a, sh->kz), bz = component(b, sh->kz), cz = component(c, sh->kz);
    const real ax = component(a, sh->kx) - sh->sx * az, ay = component(a, sh->ky) - sh->sy * az;
    const real bx = component(b, sh->kx) - sh->sx * bz, by = component(b, sh->ky) - sh->sy * bz;
    const real cx = component(c, sh->kx) - sh->sx * cz, cy = component(c, sh->ky) - sh->sy * cz;
    const real u = cx * by - cy * bx;
    const real v = ax * cy - ay * cx;
    const real w = bx * ay - by * ax;
    if ((u < 0 || v < 0 || w < 0) && (u > 0 || v > 0 || w > 0)) return false;
    const real det = u + v + w;
    if (det == 0) return false;
    const real t_scaled = u * (sh->sz * az) + v * (sh->sz * bz) + w * (sh->sz * cz);
    const real t = t_scaled / det;
    if (!(t > 0 && t < *t_max)) return false;
    *t_max = t;
    *bu = v / det; /* weight of v1 */
    *bv = w / det; /* weight of v2 */
    return true;
}

inline bool hit_box(__global const StBvhNode* n, real3 o, real3 inv_d, real t_max, real* t_near) {
    const real3 lo = ((real3)(n->lo[0], n->lo[1], n->lo[2]) - o) * inv_d;
    const real3 hi = ((real3)(n->hi[0], n->hi[1], n->hi[2]) - o) * inv_d;
    const real3 t0 = fmin(lo, hi), t1 = fmax(lo, hi);
    const real enter = fmax(fmax(t0.x, t0.y), fmax(t0.z, REAL(0.0)));
    /* A little slack on the exit keeps rays that graze a box's face from missing it. */
    const real leave = fmin(fmin(t1.x, t1.y), fmin(t1.z, t_max)) * REAL(1.0000004);
    *t_near = enter;
    return enter <= leave;
}

/* Updates hit (t, triangle, u, v) with the nearest triangle closer than hit->t; returns whether
 * one was found. */
inline bool intersect_mesh(const SceneRefs* sc, const Ray* ray, Hit* hit) {
    if (sc->frame->bvh_node_count == 0) return false;
    const RayShear sh = ray_shear(ray->direction);
    const real3 inv_d = REAL(1.0) / ray->direction;
    uint stack[ST_BVH_STACK];
    int top = 0;
    stack[top++] = 0;
    bool found = false;
    while (top > 0) {
        __global const StBvhNode* n = sc->nodes + stack[--top];
        real t_node;
        if (!hit_box(n, ray->origin, inv_d, hit->t, &t_node)) continue;
        if (n->count > 0) {
            for (uint i = n->left_first; i < n->left_first + n->count; ++i) {
                real u, v;
                if (intersect_triangle(ray, &sh, sc->triangles + i, &hit->t, &u, &v)) {
                    hit->triangle = (int)i;
                    hit->shape = -1;
                    hit->u = u;
                    hit->v = v;
                    found = true;
                }
            }
        } else if (top + 2 <= ST_BVH_STACK) {
            /* Visit the nearer child first: push it last. */
            __global const StBvhNode* l = sc->nodes + n->left_first;
            __global const StBvhNode* r = l + 1;
            real tl, tr;
            const bool hl = hit_box(l, ray->origin, inv_d, hit->t, &tl);
            const bool hr = hit_box(r, ray->origin, inv_d, hit->t, &tr);
            if (hl && hr) {
                if (tl < tr) {
                    stack[top++] = n->left_first + 1;
                    stack[top++] = n->left_first;
                } else {
                    stack[top++] = n->left_first;
                    stack[top++] = n->left_first + 1;
                }
            } else if (hl) {
                stack[top++] = n->left_first;
            } else if (hr) {
                stack[top++] = n->left_first + 1;
            }
        }
    }
    return found;
}

inline real3 triangle_normal(__global const StTriangle* t) {
    const real3 a = (real3)(t->v0[0], t->v0[1], t->v0[2]);
    const real3 b = (real3)(t->v1[0], t->v1[1], t->v1[2]);
    const real3 c = (real3)(t->v2[0], t->v2[1], t->v2[2]);
    return normalize(cross(b - a, c - a));
}

/* Interpolated vertex normal on the geometric normal's side; the geometric normal without them. */
inline real3 triangle_shading_normal(const SceneRefs* sc, const Hit* hit, real3 geometric) {
    __global const StTriangle* t = sc->triangles + hit->triangle;
    if (t->normals == ST_NO_NORMALS) return geometric;
    __global const float* nn = sc->normals + (size_t)t->normals * 12;
    const real3 n = normalize((REAL(1.0) - hit->u - hit->v) * load_real3(nn) + hit->u * load_real3(nn + 4) +
                              hit->v * load_real3(nn + 8));
    return dot(n, geometric) < 0 ? -n : n;
}

#endif
#endif
