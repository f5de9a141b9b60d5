/* The surface record of a hit, over a ray width (kernels/ray_width.cl): the point put back on its
 * surface, the geometric and shading normals turned towards the arriving ray, the material, the
 * texture coordinates where textures are used, and a material's spectra there. A
 * packet's rays that met triangles gather their vertices lane by lane (the one-ray formulas below,
 * run per lane); everything else is computed across the lanes. No include guard: included once
 * per width. */

typedef struct {
    rvec3_t p;
    rreal_t scale; /* p lies within a few float32 ulps of this size off its surface (surface_point) */
    rvec3_t nf;    /* geometric normal, turned to face the arriving ray */
    rvec3_t n;     /* shading normal, same side */
    rmask_t front; /* the ray arrived on the side the geometric normal points to */
#ifdef ST_HAS_TEXTURES
    rreal_t u, v; /* texture coordinates (kernels/texture.cl) */
#endif
#if ST_RAY_WIDTH == 1
    MaterialRef mat;
#else
    rint_t material; /* -1 for a ray that met nothing */
#endif
} W(Surface);

/* The hit point of each ray in `met`, put back on the surface it hit. o + t d carries rounding
 * error of the size of |o| and t (a few ulps of each), not of |p|: a point near the world origin,
 * seen from afar, lay off its surface by more than offset_ray_origin's 2^-17 |p|, and its next ray
 * met the same surface again (a plane through the origin had a dark pixel there, a slab at the
 * origin lost 6 % of its light). Made again from the surface's own parameters, its error is of the
 * size of |p| and of those: a plane's or a face's point is moved along the normal onto it, a
 * sphere's to its radius, a triangle's is made from its barycentric coordinates.
 * What is left is a few ulps of the largest magnitude the point is made from, *scale: |p| for
 * planes and faces (their offset d is no larger), but the centre and radius of a sphere, and the
 * vertices of a triangle, which may be far larger than |p| (a point near the world origin on a
 * sphere of radius 1000, or on a triangle 2000 across: tested in Origins.*). */
inline rvec3_t W(surface_point)(const SceneRefs* sc, const W(Ray)* ray, const W(Hit)* hit, rmask_t met, rreal_t* scale) {
    rvec3_t p = v3_add(ray->origin, v3_scale(ray->direction, r_select((rreal_t)(0), hit->t, met)));
    *scale = (rreal_t)(0);
    const rmask_t shape = met & m_int(hit->shape >= 0);
    const rmask_t sphere = shape & m_int(hit->sphere != 0);
    if (m_any(sphere)) {
        const rvec3_t c = hit->normal;
        p = v3_select(p, v3_add(c, v3_scale(v3_normalize(v3_sub(p, c)), hit->param)), sphere);
        *scale = r_select(*scale, fmax(fmax(fabs(c.x), fabs(c.y)), fabs(c.z)) + hit->param, sphere);
    }
    const rmask_t flat = shape & m_not(sphere);
    if (m_any(flat)) {
        const rvec3_t n = hit->normal;
        p = v3_select(p, v3_sub(p, v3_scale(n, v3_dot(n, p) - hit->param)), flat);
    }
#ifdef ST_HAS_MESH
    ST_EACH_RAY(met & m_int(hit->triangle >= 0)) {
        __global const StTriangle* t = sc->triangles + ST_RAY_INT(hit->triangle);
        const real u = ST_RAY_REAL(hit->u), v = ST_RAY_REAL(hit->v);
        const real3 a = (real3)(t->v0[0], t->v0[1], t->v0[2]), b = (real3)(t->v1[0], t->v1[1], t->v1[2]),
                    c = (real3)(t->v2[0], t->v2[1], t->v2[2]);
        ST_PUT_VEC3(p, (REAL(1.0) - u - v) * a + u * b + v * c);
        const real3 m = fmax(fmax(fabs(a), fabs(b)), fabs(c));
        ST_PUT_REAL(*scale, fmax(fmax(m.x, m.y), m.z));
    }
#endif
    return p;
}

/* The geometric normal at p of each ray's hit in `met` (unit length, not yet turned towards the
 * viewer). The sphere's is normalize(p - c): in the x-z slice through the centre that is the
 * lecture's [x/r0, 0, sqrt(1 - x^2/r0^2)]; normalize() rather than /r, since p carries rounding
 * error and a unit normal matters more. */
inline rvec3_t W(geometric_normal)(const SceneRefs* sc, const W(Hit)* hit, rvec3_t p, rmask_t met) {
    const rmask_t sphere = met & m_int((hit->shape >= 0) & (hit->sphere != 0));
    rvec3_t ng = v3_select(hit->normal, v3_normalize(v3_sub(p, hit->normal)), sphere);
#ifdef ST_HAS_MESH
    ST_EACH_RAY(met & m_int(hit->triangle >= 0)) {
        __global const StTriangle* t = sc->triangles + ST_RAY_INT(hit->triangle);
        const real3 a = (real3)(t->v0[0], t->v0[1], t->v0[2]);
        const real3 b = (real3)(t->v1[0], t->v1[1], t->v1[2]);
        const real3 c = (real3)(t->v2[0], t->v2[1], t->v2[2]);
        ST_PUT_VEC3(ng, normalize(cross(b - a, c - a)));
    }
#endif
    return ng;
}

/* The shading normal on the side of nf: a mesh's interpolated vertex normals where it has them,
 * the geometric normal elsewhere. */
inline rvec3_t W(shading_normal)(const SceneRefs* sc, const W(Hit)* hit, rvec3_t nf, rmask_t met) {
    rvec3_t n = nf;
#ifdef ST_HAS_MESH
    ST_EACH_RAY(met & m_int(hit->triangle >= 0)) {
        __global const StTriangle* t = sc->triangles + ST_RAY_INT(hit->triangle);
        if (t->normals != ST_NO_NORMALS) {
            __global const float* nn = sc->attributes + (size_t)t->normals * 4;
            const real u = ST_RAY_REAL(hit->u), v = ST_RAY_REAL(hit->v);
            const real3 s = normalize((REAL(1.0) - u - v) * load_real3(nn) + u * load_real3(nn + 4) + v * load_real3(nn + 8));
            ST_PUT_VEC3(n, dot(s, ST_RAY_VEC3(nf)) < 0 ? -s : s);
        }
    }
#endif
    return n;
}

#ifdef ST_HAS_TEXTURES
/* The texture coordinates at p of each ray's hit in `met` whose material has a texture
 * (kernels/texture.cl); 0 elsewhere (the rest never read them). */
inline void W(surface_uv)(const SceneRefs* sc, const W(Hit)* hit, rvec3_t p, rmask_t met, rreal_t* u, rreal_t* v) {
    *u = *v = (rreal_t)(0);
    ST_EACH_RAY(met) {
        real2 uv = (real2)(0, 0);
        const int shape = ST_RAY_INT(hit->shape);
        const real3 q = ST_RAY_VEC3(p);
        if ((sc->materials[ST_RAY_INT(hit->material)].flags & ST_MATERIAL_TEXTURED) == 0u) {
            /* nothing to look up */
        } else if (shape >= 0) {
            __global const StShape* s = sc->shapes + shape;
            if (s->kind == ST_SHAPE_SPHERE) uv = sphere_uv(normalize(q - load_real3(s->a)));
            else if (s->kind == ST_SHAPE_RECTANGLE) uv = rectangle_uv(s, q);
            else uv = planar_uv(q, ST_RAY_VEC3(hit->normal)); /* a plane's or a face's normal */
        }
#ifdef ST_HAS_MESH
        else if (ST_RAY_INT(hit->triangle) >= 0) {
            uv = triangle_uv(sc->triangles + ST_RAY_INT(hit->triangle), sc->attributes, ST_RAY_REAL(hit->u), ST_RAY_REAL(hit->v));
        }
#endif
        ST_PUT_REAL(*u, uv.x);
        ST_PUT_REAL(*v, uv.y);
    }
}

/* Ray `lane`'s four taps of texture `row` at (u, v), into t (within ST_EACH_RAY: ST_LANE). */
inline void W(put_texture_taps)(const SceneRefs* sc, W(TexelSpectra)* t, uint lane, uint row, real u, real v) {
    const TexelTaps taps = texture_taps(sc->textures, row, (real2)(u, v));
    W(put_taps)(t, lane, sc->textures + texture_of(sc->textures, row)->first, &taps);
}
#endif

/* A material's reflectance or transmittance at each ray's surface: its spectrum row, or the
 * texture a row with ST_TEXTURE_ROW names, at the surface's coordinates. */
inline lanes_t W(surface_spectrum)(const SceneRefs* sc, uint row, uint group, const W(Surface)* s) {
#ifdef ST_HAS_TEXTURES
    if (row != ST_NO_SPECTRUM && (row & ST_TEXTURE_ROW) != 0u) {
        W(TexelSpectra) t = W(no_texel_spectra)();
        ST_EACH_RAY(ST_ALL_RAYS) { W(put_texture_taps)(sc, &t, ST_LANE, row, ST_RAY_REAL(s->u), ST_RAY_REAL(s->v)); }
        return W(texel_spectra_sum)(sc, &t, group);
    }
#endif
    return spectrum_lanes(sc->spectra, sc->lanes, row, group);
}

/* The same with a row per ray (rows of ST_NO_SPECTRUM left out of mask), at (u, v). */
inline lanes_t W(surface_spectrum_per_ray)(const SceneRefs* sc, rint_t rows, uint group, rreal_t u, rreal_t v, rmask_t mask) {
#ifdef ST_HAS_TEXTURES
    const rmask_t textured = mask & m_int((rows & (int)ST_TEXTURE_ROW) != 0);
    if (m_any(textured)) {
        W(TexelSpectra) t = W(no_texel_spectra)();
        ST_EACH_RAY(textured) { W(put_texture_taps)(sc, &t, ST_LANE, (uint)ST_RAY_INT(rows), ST_RAY_REAL(u), ST_RAY_REAL(v)); }
        const rmask_t plain = mask & m_not(textured);
        const lanes_t from_rows = r_spectrum(sc, i_select(rows, (rint_t)(0), textured), group, plain);
        return r_select(from_rows, W(texel_spectra_sum)(sc, &t, group), textured);
    }
#endif
    return r_spectrum(sc, rows, group, mask);
}

/* The surface each ray in `met` met, written into *s (a returned Surface would be copied, 768 bytes
 * at a width of 16). */
inline void W(surface_at)(const SceneRefs* sc, const W(Ray)* ray, const W(Hit)* hit, rmask_t met, W(Surface)* s) {
#if ST_RAY_WIDTH == 1
    s->mat = sc->materials + hit->material;
#else
    s->material = i_select((rint_t)(-1), hit->material, met);
#endif
    s->p = W(surface_point)(sc, ray, hit, met, &s->scale);
    const rvec3_t ng = W(geometric_normal)(sc, hit, s->p, met);
    s->front = v3_dot(ng, ray->direction) < 0;
    s->nf = v3_select(v3_neg(ng), ng, s->front);
    s->n = W(shading_normal)(sc, hit, s->nf, met);
#ifdef ST_HAS_TEXTURES
    W(surface_uv)(sc, hit, s->p, met, &s->u, &s->v);
#endif
}

/* Moves p off the surface along the geometric normal n by an amount proportional to the larger of
 * p's largest coordinate and `scale` (surface_point's), so a ray leaving p cannot hit the same
 * surface again at t ~ 0 at any scene scale. A hit point's rounding error is a few ulps of that
 * magnitude (it is put back on its surface, above), in every component: per-component ulp offsets (Ray Tracing Gems ch. 6) fail on
 * a plane through y = 0 far from the origin, where y is tiny but its error is not; and a fixed
 * offset near the origin fails for tiny scenes. The offset is 2^-17 of the magnitude, about 64
 * float32 ulps, in the fp64 build too: the scene's geometry is stored in float32 for both. */
inline rvec3_t W(offset_ray_origin)(rvec3_t p, rreal_t scale, rvec3_t n) {
    const rreal_t m = fmax(fmax(fmax(fabs(p.x), fabs(p.y)), fabs(p.z)), scale);
    return v3_add(p, v3_scale(n, m * REAL(7.62939453125e-6) + REAL(1e-30)));
}
