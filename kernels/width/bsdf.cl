/* The scattering model of kernels/bsdf.cl over a ray width (kernels/ray_width.cl): sampling
 * directions, a material's parts at a point, f, the sampling density and the sampled weight. At
 * width 16 every lane is a ray of its own wavelength: its part is chosen by its own weights, and
 * the parts' directions are computed for the lanes that chose them. No include guard: included
 * once per width. */

/* A branchless orthonormal basis (t, b) about unit n (Duff et al. 2017). */
inline void W(onb)(rvec3_t n, rvec3_t* t, rvec3_t* b) {
    const rreal_t sign = copysign((rreal_t)(1), n.z);
    const rreal_t a = REAL(-1.0) / (sign + n.z);
    const rreal_t c = n.x * n.y * a;
    *t = V3(REAL(1.0) + sign * n.x * n.x * a, sign * c, -sign * n.x);
    *b = V3(c, sign + n.y * n.y * a, -n.y);
}

/* A direction about axis with density cos(theta)/pi over the hemisphere of axis (Malley's method). */
inline rvec3_t W(sample_cosine_about)(rvec3_t axis, rreal_t u1, rreal_t u2) {
    rvec3_t t, b;
    W(onb)(axis, &t, &b);
    const rreal_t r = sqrt(u1), cos_phi = cos_turn(u2), sin_phi = sin_turn(u2);
    return v3_normalize(v3_add(v3_add(v3_scale(t, r * cos_phi), v3_scale(b, r * sin_phi)),
                               v3_scale(axis, sqrt(fmax((rreal_t)(0), REAL(1.0) - u1)))));
}

/* A direction about axis with density (n+1)/(2 pi) cos^n(alpha), stable for huge n. */
inline rvec3_t W(sample_phong_lobe)(rvec3_t axis, real exponent, rreal_t u1, rreal_t u2) {
    rvec3_t t, b;
    W(onb)(axis, &t, &b);
    const rreal_t l = log(fmax(u1, (rreal_t)(1e-30))) / (exponent + REAL(1.0));
    const rreal_t cos_a = exp(l);
    const rreal_t sin_a = sqrt(fmax((rreal_t)(0), -expm1(REAL(2.0) * l)));
    const rreal_t cos_phi = cos_turn(u2), sin_phi = sin_turn(u2);
    return v3_normalize(v3_add(v3_add(v3_scale(t, sin_a * cos_phi), v3_scale(b, sin_a * sin_phi)), v3_scale(axis, cos_a)));
}

/* The checkerboard's cell parity at p: cells of size 1/inv_size, counted from half a cell off the
 * surface along n so that a board lying on a cell boundary does not flicker between cells. */
inline rmask_t W(checker_odd)(rvec3_t p, rvec3_t n, real inv_size) {
    const rint_t q = r_to_int(floor(p.x * inv_size + REAL(0.5) * n.x)) + r_to_int(floor(p.y * inv_size + REAL(0.5) * n.y)) +
                     r_to_int(floor(p.z * inv_size + REAL(0.5) * n.z));
    return m_int((q & 1) != 0);
}

typedef struct {
    lanes_t reflect;                /* rho */
    lanes_t transmit;               /* tau_d */
    lanes_t specular_transmittance; /* tau_s */
    real lobe;                      /* ks */
    real exponent;
    bool retro; /* the lobe's axis points back along the arriving ray */
    /* The choice probabilities of sampling (they sum to 1 unless nothing scatters). */
    rreal_t p_reflect, p_transmit, p_specular_transmittance, p_lobe;
} W(Scatter);

/* Sets the choice probabilities from the parts' weights: the largest a ray carries. */
inline void W(scatter_choose_by_weight)(W(Scatter)* s) {
    const rreal_t r = r_carried(s->reflect), t = r_carried(s->transmit), p = r_carried(s->specular_transmittance);
    const rreal_t sum = r + t + p + s->lobe;
    const rreal_t inv = r_select((rreal_t)(0), REAL(1.0) / sum, sum > 0);
    s->p_reflect = r * inv;
    s->p_transmit = t * inv;
    s->p_specular_transmittance = p * inv;
    s->p_lobe = s->lobe * inv;
}

/* The scattering of material mat at surface sf. */
inline W(Scatter) W(material_scatter)(const SceneRefs* sc, MaterialRef mat, const W(Surface)* sf, uint group) {
    W(Scatter) s;
    s.reflect = W(surface_spectrum)(sc, reflectance_row(mat), group, sf);
#ifdef ST_HAS_CHECKER
    if (mat->kind == ST_MATERIAL_CHECKER) {
        const rmask_t odd = W(checker_odd)(sf->p, sf->nf, (real)checker_inv_size(mat));
        if (m_any(odd)) s.reflect = r_select(s.reflect, spectrum_lanes(sc->spectra, sc->lanes, checker_odd_row(mat), group), odd);
    }
#endif
    s.transmit = (lanes_t)(0);
    s.specular_transmittance = (lanes_t)(0);
    s.lobe = 0;
    s.exponent = 1;
    s.retro = false;
#ifdef ST_HAS_LOBE
    if (mat->kind == ST_MATERIAL_GLOSSY || mat->kind == ST_MATERIAL_RETROREFLECTIVE) {
        s.lobe = (real)lobe_weight(mat);
        s.exponent = (real)lobe_exponent(mat);
        s.retro = mat->kind == ST_MATERIAL_RETROREFLECTIVE;
    }
#endif
#ifdef ST_HAS_THIN_SHEET
    if (mat->kind == ST_MATERIAL_THIN_SHEET) {
        s.transmit = W(surface_spectrum)(sc, sheet_diffuse_transmittance_row(mat), group, sf);
        if (has_specular_transmission(mat)) s.specular_transmittance = W(surface_spectrum)(sc, sheet_specular_transmittance_row(mat), group, sf);
    }
#endif
    W(scatter_choose_by_weight)(&s);
    return s;
}

/* The rays for which any light reaches the far side diffusely (lights behind the surface matter). */
inline rmask_t W(scatter_transmits)(const W(Scatter)* s) { return s->p_transmit > 0; }

#ifdef ST_HAS_LOBE
inline rvec3_t W(lobe_axis)(const W(Scatter)* s, rvec3_t wi, rvec3_t n) {
    return s->retro ? v3_neg(wi) : v3_sub(wi, v3_scale(n, REAL(2.0) * v3_dot(wi, n)));
}

/* cos^n(alpha) of the lobe towards wo (0 outside the lobe's hemisphere). */
inline rreal_t W(lobe_cos_n)(const W(Scatter)* s, rvec3_t wi, rvec3_t wo, rvec3_t n) {
    const rreal_t c = v3_dot(wo, W(lobe_axis)(s, wi, n));
    return r_select((rreal_t)(0), pow_positive(c, (rreal_t)(s->exponent)), c > 0);
}
#endif

/* Shading normals: a surface scatters only what arrives from above its shading normal n (n lies
 * on the arriving side of the geometric normal, so this always holds where they are the same).
 * Where a mesh's interpolated normal leans away from the arriving ray nothing scatters, in both
 * directions of transport alike: camera paths (wi from the viewer) and particles (wi from the
 * light) see one BSDF, f(wi, wo) = 0 unless both directions lie above n (or wo below it, through
 * a transmitting sheet). */
inline rmask_t W(arrives_above)(rvec3_t wi, rvec3_t n) { return m_not(v3_dot(wi, n) > 0); }

/* f(wi -> wo) of the non-delta parts, per lane (the cosine is not included). */
inline lanes_t W(scatter_f)(const W(Scatter)* s, rvec3_t wi, rvec3_t wo, rvec3_t n) {
    const rreal_t c = v3_dot(wo, n);
    lanes_t f = s->reflect / ST_PI;
#ifdef ST_HAS_LOBE
    if (s->lobe > 0) f += s->lobe * (s->exponent + REAL(2.0)) / (REAL(2.0) * ST_PI) * W(lobe_cos_n)(s, wi, wo, n);
#endif
    f = r_select((lanes_t)(0), f, c > 0);
    f = r_select(f, s->transmit / ST_PI, c < 0);
    return r_select((lanes_t)(0), f, W(arrives_above)(wi, n));
}

/* The solid-angle density with which scatter_sample picks the non-delta direction wo. Lobe samples
 * below the surface are discarded (weight 0), so the lobe counts only above it. */
inline rreal_t W(scatter_pdf)(const W(Scatter)* s, rvec3_t wi, rvec3_t wo, rvec3_t n) {
    const rreal_t c = v3_dot(wo, n);
    rreal_t pdf = s->p_reflect * c / ST_PI;
#ifdef ST_HAS_LOBE
    if (m_any(s->p_lobe > 0)) pdf += s->p_lobe * (s->exponent + REAL(1.0)) / (REAL(2.0) * ST_PI) * W(lobe_cos_n)(s, wi, wo, n);
#endif
    pdf = r_select((rreal_t)(0), pdf, c > 0);
    return r_select(pdf, s->p_transmit * (-c) / ST_PI, c < 0);
}

/* Samples wo; returns f |cos| / pdf per lane (tau_s / p_specular_transmittance for the delta part,
 * with *delta set), zero when nothing scatters or a lobe sample falls below the surface. Each ray
 * chooses its part with u0: 0 reflect, 1 transmit, 2 specular transmission, 3 lobe; a u0 that
 * rounding puts above the sum of the probabilities goes to the last part there is. */
inline lanes_t W(scatter_sample)(const W(Scatter)* s, rvec3_t wi, rvec3_t n, rreal_t u0, rreal_t u1, rreal_t u2,
                                 rvec3_t* wo, rmask_t* delta) {
    const rmask_t above = W(arrives_above)(wi, n);
    rint_t part = i_select((rint_t)(3), (rint_t)(2), u0 < s->p_reflect + s->p_transmit + s->p_specular_transmittance);
    part = i_select(part, (rint_t)(1), u0 < s->p_reflect + s->p_transmit);
    part = i_select(part, (rint_t)(0), u0 < s->p_reflect);
    const rint_t last = i_select(i_select((rint_t)(0), (rint_t)(1), s->p_transmit > 0), (rint_t)(2), s->p_specular_transmittance > 0);
    part = i_select(part, last, m_int(part == 3) & m_not(s->p_lobe > 0));
    const rmask_t reflect = above & m_int(part == 0), transmit = above & m_int(part == 1);
    const rmask_t specular = above & m_int(part == 2), lobe = above & m_int(part == 3);
    *delta = specular;
    *wo = n;
    if (m_any(reflect)) *wo = v3_select(*wo, W(sample_cosine_about)(n, u1, u2), reflect);
    if (m_any(transmit)) *wo = v3_select(*wo, W(sample_cosine_about)(v3_neg(n), u1, u2), transmit);
    if (m_any(specular)) *wo = v3_select(*wo, wi, specular);
#ifdef ST_HAS_LOBE
    if (m_any(lobe)) *wo = v3_select(*wo, W(sample_phong_lobe)(W(lobe_axis)(s, wi, n), s->exponent, u1, u2), lobe);
#endif
    /* With a lobe, reflection's and the lobe's weight is f |cos| over the mixture density; without
     * one each diffuse part's is its weight over its probability. */
    const rmask_t mixture = (reflect & (s->p_lobe > 0)) | (lobe & (v3_dot(*wo, n) > 0));
    lanes_t w = (lanes_t)(0);
    if (m_any(mixture)) {
        const rreal_t pdf = W(scatter_pdf)(s, wi, *wo, n);
        w = r_select(w, W(scatter_f)(s, wi, *wo, n) * (fabs(v3_dot(*wo, n)) / pdf), mixture & (pdf > 0));
    }
    w = r_select(w, s->reflect / s->p_reflect, reflect & m_not(s->p_lobe > 0) & (s->p_reflect > 0));
    w = r_select(w, s->transmit / s->p_transmit, transmit);
    return r_select(w, s->specular_transmittance / s->p_specular_transmittance, specular);
}
