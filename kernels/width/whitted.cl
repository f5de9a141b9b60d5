/* The whitted integrator's non-specular vertices over a ray width (kernels/ray_width.cl). The rays
 * in `in` met material mat; the others are left as they were. No include guard: included once
 * per width. */

/* Emission seen directly: the rays returned end there. */
inline rmask_t W(whitted_emission)(const SceneRefs* sc, const W(Branch)* b, const W(Surface)* s, MaterialRef mat, uint group,
                                   rmask_t in, lanes_t* radiance) {
#ifdef ST_HAS_EMISSIVE
    if (mat->kind == ST_MATERIAL_EMISSIVE) {
        ST_ADD_WHERE(*radiance, in, b->weight * spectrum_lanes(sc->spectra, sc->lanes, emissive_radiance_row(mat), group),
                     W(emission_cone)(mat, -v3_dot(b->ray.direction, s->nf)));
        return in;
    }
#endif
    return m_not(ST_ALL_RAYS);
}

/* The light leaving a non-specular surface towards the viewer (shade_local), and the rays that go
 * on straight through a mixed transmitter (weighted by its specular transmittance; they take one
 * interaction, counted by the caller). */
inline rmask_t W(whitted_shade)(const SceneRefs* sc, W(Branch)* b, const W(Surface)* s, MaterialRef mat, uint group,
                                real min_weight, rmask_t in, lanes_t* radiance, uint* rays) {
    ST_ADD_WHERE(*radiance, in, b->weight, W(shade_local)(sc, mat, group, s->p, s->nf, s->n, v3_neg(b->ray.direction), in, rays));
#ifdef ST_HAS_SPECULAR_TRANSMISSION
    if (has_specular_transmission(mat) && b->depth < sc->frame->max_depth) {
        b->weight = r_select(b->weight, b->weight * spectrum_lanes(sc->spectra, sc->lanes, sheet_specular_transmittance_row(mat), group),
                             in);
        b->ray.origin = v3_select(b->ray.origin, W(offset_ray_origin)(s->p, v3_neg(s->nf)), in);
        return in & (r_carried(b->weight) > min_weight);
    }
#endif
    return m_not(ST_ALL_RAYS);
}
