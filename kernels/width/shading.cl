/* Local shading for the whitted integrator over a ray width (kernels/ray_width.cl): the lecture's
 * Phong model (eq. 11), and every other non-specular material through its scattering model. No
 * include guard: included once per width. */

/* Eq. 11 for one light, with L, N, V unit vectors and the cosines clamped at zero:
 * Ii (Kd (L.N) + Ks (R.V)^n), R = 2 (L.N) N - L the mirror direction of L. */
inline lanes_t W(phong_direct)(lanes_t ii, lanes_t kd, real ks, real exponent, rvec3_t l, rvec3_t n, rvec3_t v) {
    const rreal_t ln = v3_dot(l, n);
    const rvec3_t r = v3_sub(v3_scale(n, REAL(2.0) * ln), l);
    const rreal_t rv = fmax(v3_dot(r, v), (rreal_t)(0));
    /* An exponent of 0 gives ks even at rv = 0, as the formula says (0^0 is taken apart). */
    rreal_t spec = (rreal_t)(0);
    if (ks > 0) spec = exponent == 0 ? (rreal_t)(ks) : r_select((rreal_t)(0), ks * pow_positive(rv, (rreal_t)(exponent)), rv > 0);
    return r_select((lanes_t)(0), ii * (kd * ln + spec), ln > 0);
}

/* Radiance leaving surface s towards the viewer (v towards the viewer; the surface's normals are
 * on the viewer's side) for the rays in `in`: the ambient term plus every unshadowed point light,
 * on either side of a surface that transmits. Counts the shadow rays. */
inline lanes_t W(shade_local)(const SceneRefs* sc, MaterialRef mat, uint group, const W(Surface)* s, rvec3_t v, rmask_t in,
                              uint* rays) {
    __constant const StFrame* frame = sc->frame;
    const rvec3_t p = s->p, nf = s->nf, n = s->n;
    const bool phong = mat->kind == ST_MATERIAL_PHONG;
    lanes_t ka = (lanes_t)(0), kd = (lanes_t)(0);
    W(Scatter) bs;
#ifdef ST_HAS_PHONG
    if (phong) {
        ka = W(surface_spectrum)(sc, phong_ambient_row(mat), group, s);
        kd = W(surface_spectrum)(sc, phong_diffuse_row(mat), group, s);
    } else
#endif
    {
        bs = W(material_scatter)(sc, mat, s, group);
        /* Under a uniform ambient radiance Ia, a diffuse surface returns (rho + tau_d) Ia. */
        ka = bs.reflect + bs.transmit;
    }
    lanes_t out = (lanes_t)(0);
#if defined(ST_HAS_LAMBERT) && defined(ST_HAS_EMISSIVE)
    if (lambert_emits(mat)) out = spectrum_lanes(sc->spectra, sc->lanes, lambert_emission_row(mat), group); /* a glowing surface */
#endif
#ifdef ST_HAS_AMBIENT
    /* The generic kernel has the ambient term compiled in for scenes without one. */
    if (frame->ambient_spectrum != ST_NO_SPECTRUM) out += spectrum_lanes(sc->spectra, sc->lanes, frame->ambient_spectrum, group) * ka;
#endif
#ifdef ST_HAS_POINT_LIGHT
    const rmask_t both_sides = phong ? m_not(ST_ALL_RAYS) : W(scatter_transmits)(&bs);
    for (uint i = 0; i < frame->point_light_count; ++i) {
        rvec3_t l;
        rreal_t ln;
        const lanes_t ii = W(point_light_arriving)(sc, i, p, s->scale, nf, n, both_sides, group, in, &l, &ln, rays);
        const rmask_t lit = in & (r_carried(ii) > 0);
        if (!m_any(lit)) continue;
#ifdef ST_HAS_PHONG
        if (phong) {
            out += r_select((lanes_t)(0), W(phong_direct)(ii, kd, (real)phong_ks(mat), (real)phong_exponent(mat), l, n, v), lit);
            continue;
        }
#endif
        ST_ADD_WHERE(out, lit, ii * W(scatter_f)(&bs, v3_neg(v), l, n), fabs(ln));
    }
#endif
    return out;
}
