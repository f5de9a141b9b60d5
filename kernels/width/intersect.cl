/* The nearest surface along each ray, and whether anything lies closer than a distance: the
 * shapes (one ray: eight at a time, width/shape_blocks.cl), then the meshes' wide BVH, over a ray width (kernels/ray_width.cl). No include
 * guard: included once per width. */

/* Makes shape i the hit of the rays in `nearer`, at distance t, with what the surface record
 * needs of it: its material, a sphere's centre and radius or a plane's normal and offset. */
inline void W(take_shape_hit)(const SceneRefs* sc, uint i, rreal_t t, rint_t face, rmask_t nearer, W(Hit)* hit) {
    __global const StShape* s = sc->shapes + i;
    hit->t = r_select(hit->t, t, nearer);
    hit->shape = i_select(hit->shape, (rint_t)((int)i), nearer);
    hit->face = i_select(hit->face, face, nearer);
    hit->material = i_select(hit->material, (rint_t)((int)s->material), nearer);
    const bool sphere = s->kind == ST_SHAPE_SPHERE;
    hit->sphere = i_select(hit->sphere, (rint_t)(sphere ? 1 : 0), nearer);
    if (sphere) {
        hit->normal = v3_select(hit->normal, RVEC3(load_real3(s->a)), nearer);
        hit->param = r_select(hit->param, (rreal_t)((real)s->a[3]), nearer);
    } else if (s->kind != ST_SHAPE_CONVEX) {
        const real3 n = load_real3(s->n);
        hit->normal = v3_select(hit->normal, RVEC3(n), nearer);
        hit->param = r_select(hit->param, (rreal_t)(dot(n, load_real3(s->a))), nearer);
    }
#ifdef ST_HAS_CONVEX
    else {
        /* each ray's face plane */
        ST_EACH_RAY(nearer) {
            __global const StPlane* pl = sc->planes + s->plane_first + ST_RAY_INT(face);
            ST_PUT_VEC3(hit->normal, ((real3)(pl->n[0], pl->n[1], pl->n[2])));
            ST_PUT_REAL(hit->param, (real)pl->d);
        }
    }
#endif
}

/* Whether one ray meets shape s in a block of eight (width/shape_blocks.cl) rather than alone. */
inline bool W(in_shape_block)(__global const StShape* s) {
#if ST_RAY_WIDTH == 1 && defined(ST_HAS_SHAPE_BLOCKS)
    return s->in_block != 0;
#else
    return false;
#endif
}

/* The nearest hit of each ray in `live` closer than t_max, written into *hit (not returned: at a
 * width of 16 a returned Hit is copied, 768 bytes, into the caller's). */
inline void W(intersect_scene)(const SceneRefs* sc, const W(Ray)* ray, rreal_t t_max, rmask_t live, W(Hit)* hit) {
    *hit = W(no_hit)(t_max);
#if ST_RAY_WIDTH == 1 && defined(ST_HAS_SHAPE_BLOCKS)
    for (uint k = 0; k < sc->frame->shape_block_count && live; ++k) {
        const real8 t = block_distances(sc->shape_blocks + k, ray, hit->t);
        const int lane = nearest_lane8(t);
        if (lane >= 0) take_shape_hit(sc, sc->shape_blocks[k].shape[lane], ((const real*)&t)[lane], -1, 1, hit);
    }
#endif
    for (uint i = 0; i < sc->frame->shape_count; ++i) {
        if (W(in_shape_block)(sc->shapes + i)) continue;
        rint_t face = (rint_t)(-1);
        const rreal_t t = W(intersect_shape)(sc, sc->shapes + i, ray, hit->t, &face);
        const rmask_t nearer = live & (t > 0);
        if (m_any(nearer)) W(take_shape_hit)(sc, i, t, face, nearer, hit);
    }
#ifdef ST_HAS_MESH
    W(intersect_mesh)(sc, ray, live, hit, false);
#endif
}

/* The rays of `live` that meet something closer than t_max: a shadow ray's test, done as soon as
 * every one is blocked. */
inline rmask_t W(occluded)(const SceneRefs* sc, const W(Ray)* ray, rreal_t t_max, rmask_t live) {
    rmask_t blocked = m_not(live);
#if ST_RAY_WIDTH == 1 && defined(ST_HAS_SHAPE_BLOCKS)
    for (uint k = 0; k < sc->frame->shape_block_count && !blocked; ++k)
        blocked = any_set(block_distances(sc->shape_blocks + k, ray, t_max) > 0);
#endif
    for (uint i = 0; i < sc->frame->shape_count && !m_all(blocked); ++i) {
        if (W(in_shape_block)(sc->shapes + i)) continue;
        rint_t face;
        blocked |= W(intersect_shape)(sc, sc->shapes + i, ray, t_max, &face) > 0;
    }
#ifdef ST_HAS_MESH
    if (!m_all(blocked)) {
        W(Hit) hit = W(no_hit)(t_max);
        W(intersect_mesh)(sc, ray, m_not(blocked), &hit, true);
        blocked |= m_int(hit.triangle >= 0);
    }
#endif
    return live & blocked;
}
