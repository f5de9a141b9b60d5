/* What a light delivers at a surface point, over a ray width (kernels/ray_width.cl): emission
 * cones, spot cones and a point light's shadowed direct light. No include guard: included once
 * per width. */

/* A cone's factor for a direction at cosine c from its axis: 1 inside cos_inner, 0 outside
 * cos_outer, smooth in between; cos_outer < -1 means no cone. */
inline rreal_t W(cone_factor)(rreal_t c, real cos_outer, real cos_inner) {
    if (cos_outer < REAL(-1.0)) return (rreal_t)(1);
    const rreal_t x = (c - cos_outer) / (cos_inner - cos_outer);
    const rreal_t smooth = r_select(x * x * (REAL(3.0) - REAL(2.0) * x), (rreal_t)(0), c <= cos_outer);
    return r_select(smooth, (rreal_t)(1), c >= cos_inner);
}

/* The factor of an emitting surface's radiance in a direction at cosine c to its normal: its
 * emission cone for an emissive material, 1 otherwise. */
inline rreal_t W(emission_cone)(MaterialRef m, rreal_t c) {
    if (m->kind != ST_MATERIAL_EMISSIVE) return (rreal_t)(1);
    return W(cone_factor)(c, (real)emissive_cone_outer(m), (real)emissive_cone_inner(m));
}

/* A point light's cone factor towards a point in direction l from the point (l towards the light). */
inline rreal_t W(spot_factor)(__global const StPointLight* light, rvec3_t l) {
    return W(cone_factor)(-v3_dotr(l, load_real3(light->direction)), (real)light->direction[3], (real)light->cos_inner);
}

#ifdef ST_HAS_POINT_LIGHT
/* What point light i delivers at p (error scale `scale`, surface_point's), per lane: I cone through / d^2, the irradiance at normal
 * incidence (the Ii of eq. 11), or zero when it lies below the surface (unless both_sides: a
 * surface that transmits), where the shading and geometric normals disagree, outside its cone,
 * or in shadow, for the rays in `in`. *l is the unit direction to it, *ln its cosine to n. Counts
 * the shadow rays. */
inline lanes_t W(point_light_arriving)(const SceneRefs* sc, uint i, rvec3_t p, rreal_t scale, rvec3_t nf, rvec3_t n, rmask_t both_sides,
                                       uint group, rmask_t in, rvec3_t* l, rreal_t* ln, uint* rays) {
    const rvec3_t light = RVEC3(load_real3(sc->lights[i].position));
    /* Shading uses the true point; only the shadow ray starts from the offset origin. */
    const rvec3_t to_light = v3_sub(light, p);
    const rreal_t dist2 = v3_dot(to_light, to_light);
    *l = v3_scale(to_light, rsqrt(dist2));
    *ln = v3_dot(*l, n);
    const rreal_t cone = W(spot_factor)(sc->lights + i, *l);
    const rmask_t ok = in & ((*ln > 0) | (both_sides & (*ln < 0))) & ((v3_dot(*l, nf) > 0) == (*ln > 0)) & (cone > 0);
    if (!m_any(ok)) return (lanes_t)(0);
    const W(Segment) shadow = W(segment_to)(p, scale, v3_select(v3_neg(nf), nf, *ln > 0), light);
    const lanes_t through = W(connect)(sc, &shadow, shadow.dist, group, ok, rays, 0);
    return r_select((lanes_t)(0), spectrum_lanes(sc->spectra, sc->lanes, sc->lights[i].spectrum, group) * through * (cone / dist2),
                    ok);
}
#endif

/* Density, per solid angle at the receiving point, of choosing a point of an emitter of the given
 * area by next-event estimation: 1/N for the emitter, 1/area for the point, d^2/|cos| for the
 * measure. */
inline rreal_t W(emitter_pdf)(const SceneRefs* sc, rreal_t area, rreal_t dist2, rreal_t cos_l) {
    return dist2 / ((real)sc->frame->emitter_count * area * fmax(fabs(cos_l), (rreal_t)(1e-30)));
}
