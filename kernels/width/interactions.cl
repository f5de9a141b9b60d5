/* What happens to a branch's rays at a surface, over a ray width (kernels/ray_width.cl): Russian
 * roulette, a mirror, a dielectric interface (exact Fresnel reflectance, Snell refraction, total
 * internal reflection) passed by Fresnel probability, and leaving a scattering surface. Each acts
 * on the rays in `in` and leaves the others as they were. At width 1 a branch's lanes share one
 * index unless it carries one lane (`lane`): r_own takes that lane's value of a spectrum, where a
 * packet's ray l has lane l's. No include guard: included once per width. */

/* Russian roulette after ST_RR_START interactions: each ray survives with probability
 * min(0.95, its largest weight x scale / reference) and is reweighted; the others end (weight 0).
 * The random number is dimension `dim` of the ray's stream (drawn only when needed). */
inline rmask_t W(survives_roulette)(W(Branch)* b, rreal_t scale, real reference, uint pattern, ruint_t stream, uint dim,
                                    rmask_t in) {
    if (b->depth < ST_RR_START) return in;
    const rreal_t q = fmin((rreal_t)(0.95), r_carried(b->weight) * scale / reference);
    const rmask_t survive = in & (W(stream_random)(pattern, stream, dim) < q);
    b->weight = r_select(b->weight, r_select((lanes_t)(0), b->weight / q, survive), in);
    return survive;
}

/* The mirror direction of unit d about unit normal n. */
inline rvec3_t W(mirror_direction)(rvec3_t d, rvec3_t n) {
    return v3_normalize(v3_sub(d, v3_scale(n, REAL(2.0) * v3_dot(d, n))));
}

/* The refracted direction for incident unit direction d, unit normal n facing the incident side
 * (dot(d, n) < 0), relative index eta and cos_t (>= 0). */
inline rvec3_t W(refracted_direction)(rvec3_t d, rvec3_t n, rreal_t cos_i, rreal_t eta, rreal_t cos_t) {
    return v3_normalize(v3_add(v3_scale(d, eta), v3_scale(n, eta * cos_i - cos_t)));
}

#ifdef ST_HAS_COATING
/* A material's thin film at the surface point: its index n2 and its phase factor k0 d = 2 pi d / lambda. */
inline void W(coating_at)(const SceneRefs* sc, MaterialRef mat, const W(Surface)* s, uint group, lanes_t* n2, lanes_t* k0d) {
    const rreal_t t = clamp((s->p.y - coating_y0(mat)) / (coating_y1(mat) - coating_y0(mat)), (rreal_t)(0), (rreal_t)(1));
    const rreal_t nm = coating_nm0(mat) + t * (coating_nm1(mat) - coating_nm0(mat));
    *n2 = spectrum_lanes(sc->spectra, sc->lanes, coating_index_row(mat), group);
    *k0d = spectrum_lanes(sc->spectra, sc->lanes, coating_wavenumber_row(mat), group) * nm;
}

/* The reflectance of a material's thin film at the surface point, over a substrate of index
 * n3 + i k3, seen from index n1 at incidence cosine cos_i (kernels/optics.cl, film_reflectance). */
inline lanes_t W(coated_reflectance)(const SceneRefs* sc, MaterialRef mat, const W(Surface)* s, rreal_t cos_i, lanes_t n1,
                                     lanes_t n3, lanes_t k3, uint group) {
    lanes_t n2, k0d;
    W(coating_at)(sc, mat, s, group, &n2, &k0d);
    return film_reflectance((lanes_t)(cos_i), n1, n2, n3, k3, k0d);
}
#endif

/* What a mirror reflects per lane: its reflectance, or for a conductor exact Fresnel of its
 * complex index at the ray's angle to the shading normal (either side: a metal sheet reflects on both). */
inline lanes_t W(mirror_reflectance)(const SceneRefs* sc, const W(Branch)* b, const W(Surface)* s, MaterialRef mat,
                                     uint group) {
#ifdef ST_HAS_CONDUCTOR
    if (is_conductor(mat)) {
        const lanes_t n_out = spectrum_lanes(sc->spectra, sc->lanes, conductor_index_outside_row(mat), group);
        const lanes_t n = spectrum_lanes(sc->spectra, sc->lanes, conductor_eta_row(mat), group);
        const lanes_t k = spectrum_lanes(sc->spectra, sc->lanes, conductor_k_row(mat), group);
        const rreal_t cos_i = fmin((rreal_t)(1), fabs(v3_dot(b->ray.direction, s->n)));
#ifdef ST_HAS_COATING
        if (has_coating(mat)) return W(coated_reflectance)(sc, mat, s, cos_i, n_out, n, k, group);
#endif
        return fresnel_conductor((lanes_t)(cos_i), n / n_out, k / n_out);
    }
#endif
    return W(surface_spectrum)(sc, reflectance_row(mat), group, s);
}

#ifdef ST_HAS_POLARISATION
/* What a mirror reflects per lane of the branch's polarisation, which it turns (kernels/polarisation.cl):
 * a conductor's (or its film's) exact matrix, or a plain mirror's reflectance as a perfect conductor's. */
inline lanes_t W(polarised_mirror_reflectance)(const SceneRefs* sc, W(Branch)* b, const W(Surface)* s, MaterialRef mat,
                                               uint group, bool adjoint, rmask_t in) {
    const rvec3_t axis = W(incidence_axis)(b->ray.direction, s->n, b->pol.frame);
    const rvec3_t k = W(light_direction)(b->ray.direction, adjoint);
#ifdef ST_HAS_CONDUCTOR
    if (is_conductor(mat)) {
        const lanes_t n_out = spectrum_lanes(sc->spectra, sc->lanes, conductor_index_outside_row(mat), group);
        const lanes_t n = spectrum_lanes(sc->spectra, sc->lanes, conductor_eta_row(mat), group) / n_out;
        const lanes_t kk = spectrum_lanes(sc->spectra, sc->lanes, conductor_k_row(mat), group) / n_out;
        const lanes_t cos_i = (lanes_t)(fmin((rreal_t)(1), fabs(v3_dot(b->ray.direction, s->n))));
        Mueller m = conductor_mueller(cos_i, n, kk);
#ifdef ST_HAS_COATING
        if (has_coating(mat)) {
            lanes_t n2, k0d;
            W(coating_at)(sc, mat, s, group, &n2, &k0d);
            m = film_mueller(cos_i, n_out, n2, n * n_out, kk * n_out, k0d);
        }
#endif
        return W(polarise)(&b->pol, &b->pol, &m, axis, k, adjoint, in);
    }
#endif
    const Mueller m = ideal_mirror_mueller();
    return W(surface_spectrum)(sc, reflectance_row(mat), group, s) * W(polarise)(&b->pol, &b->pol, &m, axis, k, adjoint, in);
}
#endif

/* A mirror: the reflectance per lane, the mirror direction of the shading normal. adjoint: a
 * camera path (its polarisation is the adjoint). */
inline void W(reflect_at_mirror)(const SceneRefs* sc, W(Branch)* b, const W(Surface)* s, MaterialRef mat, uint group,
                                 bool adjoint, rmask_t in) {
#ifdef ST_HAS_POLARISATION
    const lanes_t r = W(polarised_mirror_reflectance)(sc, b, s, mat, group, adjoint, in);
#else
    const lanes_t r = W(mirror_reflectance)(sc, b, s, mat, group);
#endif
    b->weight = r_select(b->weight, b->weight * r, in);
    b->ray.origin = v3_select(b->ray.origin, W(offset_ray_origin)(s->p, s->scale, s->nf), in);
    b->ray.direction = v3_select(b->ray.direction, W(mirror_direction)(b->ray.direction, s->n), in);
}

/* A dielectric interface as the rays' lanes see it: relative index (incident over transmitted),
 * reflectance, cos^2 of the refraction angle (<= 0 under total internal reflection). */
typedef struct {
    lanes_t eta, fr, c2;
    rreal_t cos_i;
#ifdef ST_HAS_COATING
    bool coated; /* a thin film: fr swings across the lanes */
#endif
#ifdef ST_HAS_POLARISATION
    W(Polarisation) reflected, refracted; /* the branch's state after each way (branch_interface) */
#endif
} W(Interface);

inline W(Interface) W(dielectric_interface)(const SceneRefs* sc, MaterialRef mat, const W(Surface)* s, const W(Ray)* ray,
                                            uint group) {
    W(Interface) it;
    const lanes_t n_in = spectrum_lanes(sc->spectra, sc->lanes, dielectric_index_inside_row(mat), group);
    const lanes_t n_out = spectrum_lanes(sc->spectra, sc->lanes, dielectric_index_outside_row(mat), group);
    it.eta = r_select(n_in / n_out, n_out / n_in, s->front);
    it.cos_i = fmin((rreal_t)(1), fmax((rreal_t)(0), -v3_dot(ray->direction, s->n)));
    it.fr = fresnel_dielectric((lanes_t)(it.cos_i), it.eta);
    it.c2 = cos_t_squared((lanes_t)(it.cos_i), it.eta);
#ifdef ST_HAS_COATING
    /* A film on the outside face, seen from either side; the refracted direction is the bare
     * interface's (the film is parallel), total internal reflection stays total. */
    it.coated = has_coating(mat);
    if (it.coated) {
        const lanes_t n_i = r_select(n_in, n_out, s->front), n_t = r_select(n_out, n_in, s->front);
        const lanes_t film = W(coated_reflectance)(sc, mat, s, it.cos_i, n_i, n_t, (lanes_t)(0), group);
        it.fr = select(film, (lanes_t)(1), it.c2 <= (lanes_t)(0));
    }
#endif
    return it;
}

/* A branch meets a dielectric: the interface as its lanes see it. With polarisation its
 * reflectance is the one the branch's state sees, a + b q of the Fresnel matrix (kernels/
 * polarisation.cl; transmission takes the rest, 1 - that), and it carries the state after each
 * way. adjoint: a camera path. */
inline W(Interface) W(branch_interface)(const SceneRefs* sc, MaterialRef mat, const W(Surface)* s, const W(Branch)* b,
                                        uint group, bool adjoint) {
    W(Interface) it = W(dielectric_interface)(sc, mat, s, &b->ray, group);
#ifdef ST_HAS_POLARISATION
    const rvec3_t axis = W(incidence_axis)(b->ray.direction, s->n, b->pol.frame);
    const rvec3_t k = W(light_direction)(b->ray.direction, adjoint);
    const lanes_t cos_i = (lanes_t)(it.cos_i);
    Mueller r = dielectric_reflection_mueller(cos_i, it.eta, it.c2);
    Mueller t = transmission_mueller(&r);
#ifdef ST_HAS_COATING
    if (it.coated) {
        const lanes_t n_in = spectrum_lanes(sc->spectra, sc->lanes, dielectric_index_inside_row(mat), group);
        const lanes_t n_out = spectrum_lanes(sc->spectra, sc->lanes, dielectric_index_outside_row(mat), group);
        lanes_t n2, k0d;
        W(coating_at)(sc, mat, s, group, &n2, &k0d);
        const lanes_t n1 = r_select(n_in, n_out, s->front), n3 = r_select(n_out, n_in, s->front);
        const Mueller film = film_mueller(cos_i, n1, n2, n3, (lanes_t)(0), k0d);
        const lmask_t tir = it.c2 <= (lanes_t)(0);
        r.a = select(film.a, (lanes_t)(1), tir);
        r.b = select(film.b, (lanes_t)(0), tir);
        r.c = film.c;
        r.d = film.d;
        t = film_transmission_mueller(&r, cos_i, n1, n2, n3, k0d);
    }
#endif
    it.fr = W(polarise)(&b->pol, &it.reflected, &r, axis, k, adjoint, ST_ALL_RAYS);
    W(polarise)(&b->pol, &it.refracted, &t, axis, k, adjoint, ST_ALL_RAYS);
#endif
    return it;
}

/* The refracted direction of each ray at the interface, in its own index. */
inline rvec3_t W(refracted)(const W(Branch)* b, const W(Surface)* s, const W(Interface)* it) {
    const rreal_t c2 = r_own(it->c2, b->lane);
    return W(refracted_direction)(b->ray.direction, s->n, it->cos_i, r_own(it->eta, b->lane), sqrt(fmax(c2, (rreal_t)(0))));
}

/* A ray with one index passes a dielectric: reflection with the probability F of its own lane
 * (always under total internal reflection), refraction otherwise, weighted so that the estimate
 * stays unbiased; radiance (camera paths) crosses with the eta^2 factor, power (particles) without. */
inline void W(choose_fresnel)(W(Branch)* b, const W(Interface)* it, const W(Surface)* s, rreal_t u, bool radiance,
                              rmask_t in) {
    rreal_t f = r_own(it->fr, b->lane);
    const rreal_t c2 = r_own(it->c2, b->lane), e = r_own(it->eta, b->lane);
#ifdef ST_HAS_COATING
    if (it->coated) f = r_choice(it->fr, b->lane);
#endif
    const rmask_t refl = in & ((c2 <= 0) | (u < f));
    const rmask_t refr = in & m_not(refl);
    const lanes_t w_refl = b->weight * (it->fr / fmax(f, (rreal_t)(1e-30))); /* = 1 in the ray's own lane */
    const lanes_t w_refr = transmitted(b->weight, it->fr, it->eta, radiance) / ((rreal_t)(1) - f);
    b->weight = r_select(r_select(b->weight, w_refr, refr), w_refl, refl);
#ifdef ST_HAS_POLARISATION
    W(select_polarisation)(&b->pol, &b->pol, &it->refracted, refr);
    W(select_polarisation)(&b->pol, &b->pol, &it->reflected, refl);
#endif
#ifdef ST_CAMERA_PATH_STATE
    if (radiance) b->cam.eta_scale = r_select(b->cam.eta_scale, b->cam.eta_scale / (e * e), refr);
#endif
    b->ray.origin = v3_select(v3_select(b->ray.origin, W(offset_ray_origin)(s->p, s->scale, v3_neg(s->nf)), refr),
                              W(offset_ray_origin)(s->p, s->scale, s->nf), refl);
    b->ray.direction = v3_select(v3_select(b->ray.direction, W(refracted)(b, s, it), refr),
                                 W(mirror_direction)(b->ray.direction, s->n), refl);
}

/* Leaves a scattering surface in the sampled direction wo: the rays in `in` whose wo lies below the
 * geometric surface (shading normals) or that carry nothing end. Returns the rays that go on. */
inline rmask_t W(leave_surface)(W(Branch)* b, const W(Surface)* s, rvec3_t wo, rmask_t in) {
    const rreal_t side = v3_dot(wo, s->nf);
    const rmask_t ok = in & (fabs(side) > 0) & ((side > 0) == (v3_dot(wo, s->n) > 0)) & (r_carried(b->weight) > 0);
    b->ray.origin = v3_select(b->ray.origin, W(offset_ray_origin)(s->p, s->scale, v3_select(v3_neg(s->nf), s->nf, side > 0)), ok);
    b->ray.direction = v3_select(b->ray.direction, wo, ok);
    b->weight = r_select(b->weight, (lanes_t)(0), in & m_not(ok));
    return ok;
}

/* The reflected part of each ray in `in` at the interface, weighted by F, into *refl (the other
 * rays of *refl are left as they were). */
inline void W(take_reflection)(W(Branch)* refl, const W(Branch)* b, const W(Interface)* it, const W(Surface)* s,
                               rmask_t in) {
    refl->weight = r_select(refl->weight, b->weight * it->fr, in);
#ifdef ST_HAS_POLARISATION
    W(select_polarisation)(&refl->pol, &refl->pol, &it->reflected, in);
#endif
    refl->ray.origin = v3_select(refl->ray.origin, W(offset_ray_origin)(s->p, s->scale, s->nf), in);
    refl->ray.direction = v3_select(refl->ray.direction, W(mirror_direction)(b->ray.direction, s->n), in);
}

/* The refracted part of each ray in `in`, weighted by (1 - F) and eta^2 (radiance): whitted follows
 * both parts; under total internal reflection nothing is refracted (weight 0). */
inline void W(take_refraction)(W(Branch)* b, const W(Interface)* it, const W(Surface)* s, rmask_t in) {
    const rmask_t through = in & (r_own(it->c2, b->lane) > 0);
    b->weight = r_select(b->weight, r_select((lanes_t)(0), transmitted(b->weight, it->fr, it->eta, true), through), in);
#ifdef ST_HAS_POLARISATION
    W(select_polarisation)(&b->pol, &b->pol, &it->refracted, in);
#endif
    b->ray.direction = v3_select(b->ray.direction, W(refracted)(b, s, it), in);
    b->ray.origin = v3_select(b->ray.origin, W(offset_ray_origin)(s->p, s->scale, v3_neg(s->nf)), in);
}

#ifdef ST_HAS_POLARISER
/* A polariser sheet: the rays in `in` go straight through, weighted by what it passes. */
inline void W(pass_polariser)(const SceneRefs* sc, W(Branch)* b, const W(Surface)* s, MaterialRef mat, uint group, bool adjoint,
                              rmask_t in) {
    const lanes_t k1 = spectrum_lanes(sc->spectra, sc->lanes, polariser_transmittance_row(mat), group);
    const lanes_t k2 = spectrum_lanes(sc->spectra, sc->lanes, polariser_blocked_row(mat), group);
    const lanes_t f = W(polariser_factor)(&b->pol, k1, k2, RVEC3(polariser_world_axis(mat)), b->ray.direction, adjoint, in);
    b->weight = r_select(b->weight, b->weight * f, in);
    b->ray.origin = v3_select(b->ray.origin, W(offset_ray_origin)(s->p, s->scale, v3_neg(s->nf)), in);
}
#endif
