/* A branch of a path, over a ray width (kernels/ray_width.cl): a ray (or a packet's rays) with
 * its wavelength weights and the state only camera paths or only particles keep, and one step to
 * the next surface. At width 1 the branch's wavelength lanes share the ray (or it carries one lane
 * alone, `lane`); at width 16 ray l carries wavelength lane l. No include guard: included once per
 * width. */

/* What only a camera path keeps (path tracer; whitted uses eta_scale through the shared crossing code). */
typedef struct {
    rreal_t eta_scale;            /* the (eta_t/eta_i)^2 factors taken out again, for roulette */
    rreal_t last_pdf;             /* solid-angle density of the last sampled direction; 0 after the
                                     camera or a specular interaction (no light sampling competes) */
    rreal_t transmitted_distance; /* travelled through specular transmissions since then */
#ifdef ST_VISIBLE_POINTS
    rreal_t travelled; /* from the camera: a visible point's radius grows with it */
    rint_t bent;       /* a mirror or dielectric came before: its first scattering vertex is a visible point */
#endif
} W(CameraPathState);

/* What only a particle keeps (light tracer). */
typedef struct {
    rint_t via_specular; /* the first interaction that bent it was specular (hybrid's ownership) */
    rint_t bends;        /* interactions other than specular transmission straight through */
} W(ParticleState);

/* A branch holds only its integrator's state: camera paths' (ST_CAMERA_PATH_STATE, path.cl) or
 * particles' (ST_PARTICLE_STATE, light.cl); whitted needs neither. */
typedef struct {
    W(Ray) ray;
    lanes_t weight;        /* throughput (camera paths) or power (particles) per lane; 0: ended */
    uint depth;            /* interactions so far (StFrame.max_depth): every live ray takes one per step */
    int lane;              /* width 1: -1, every lane shares the ray; else the single lane it carries */
    ruint_t branch;        /* names the branch's random stream */
#if defined(ST_CAMERA_PATH_STATE) || defined(ST_PARTICLE_STATE)
    rint_t diffuse_depth;  /* of them, scattering at non-specular surfaces (StFrame.max_diffuse_depth) */
#endif
#ifdef ST_CAMERA_PATH_STATE
    W(CameraPathState) cam;
#endif
#ifdef ST_PARTICLE_STATE
    W(ParticleState) particle;
#endif
#ifdef ST_HAS_POLARISATION
    W(Polarisation) pol; /* per lane, the Stokes state whose S0 is `weight` (width/polarisation.cl) */
#endif
} W(Branch);

/* The rays that still carry light. */
inline rmask_t W(branch_live)(const W(Branch)* b) { return r_carried(b->weight) > 0; }

/* The rays of `live` by the material they met, one material at a time, so that a vertex sees one
 * material (a packet's lanes may meet several):
 *   for (W(MaterialGroups) g = W(material_groups)(live); W(next_material)(sc, &s, &g, &mat, &in);) */
typedef struct {
    rint_t todo;
} W(MaterialGroups);

inline W(MaterialGroups) W(material_groups)(rmask_t live) {
    W(MaterialGroups) g = {i_select((rint_t)(0), (rint_t)(-1), live)};
    return g;
}

inline bool W(next_material)(const SceneRefs* sc, const W(Surface)* s, W(MaterialGroups)* g, MaterialRef* mat, rmask_t* in) {
#if ST_RAY_WIDTH == 1
    if (!g->todo) return false;
    g->todo = 0;
    *mat = s->mat;
    *in = 1;
#else
    if (!any_set(g->todo)) return false;
    uint bits = lane_bits(ST_LMASK(g->todo));
    const int m = lint_of(s->material, next_lane(&bits)); /* the first waiting lane's */
    const lint_t same = g->todo & (s->material == m);
    g->todo &= ~same;
    *mat = sc->materials + m;
    *in = ST_LMASK(same);
#endif
    return true;
}

/* A uniform number for dimension `dim` of random stream `stream` of a pattern (a pixel's or a
 * particle's, kernels/camera.cl and light.cl); each integrator names its branches' streams. */
inline rreal_t W(stream_random)(uint pattern, ruint_t stream, uint dim) {
    return r_unit(r_hash_combine(r_hash_combine((ruint_t)(pattern), stream), (ruint_t)(dim)));
}

/* Beer-Lambert over the segment of length t just travelled, in the medium it crossed: inside a
 * dielectric when leaving it, its outside when entering it, else the scene's medium. */
inline void W(attenuate)(const SceneRefs* sc, const W(Surface)* s, rreal_t t, uint group, rmask_t met, lanes_t* weight) {
#ifdef ST_HAS_ATTENUATION
    rint_t row = (rint_t)((int)sc->frame->scene_medium_attenuation);
    ST_EACH_RAY(met) {
#if ST_RAY_WIDTH == 1
        MaterialRef m = s->mat;
#else
        MaterialRef m = sc->materials + ST_RAY_INT(s->material);
#endif
        if (m->kind == ST_MATERIAL_DIELECTRIC)
            ST_PUT_INT(row, (int)(ST_RAY_MASK(s->front) ? dielectric_attenuation_outside_row(m)
                                                          : dielectric_attenuation_inside_row(m)));
    }
    const rmask_t absorbing = met & m_int(row != (int)ST_NO_SPECTRUM);
    if (m_any(absorbing)) *weight = r_select(*weight, *weight * exp(-r_spectrum(sc, row, group, absorbing) * t), absorbing);
#endif
}

/* Traces each live ray of a branch to the next surface it meets and attenuates its weight over the
 * way: the rays that met one (the others left the scene). Counts the rays. */
inline rmask_t W(next_surface)(const SceneRefs* sc, W(Branch)* b, uint group, W(Hit)* hit, W(Surface)* s, uint* rays) {
    const rmask_t live = W(branch_live)(b);
    *rays += r_count(live);
    W(intersect_scene)(sc, &b->ray, (rreal_t)(INFINITY), live, hit);
    const rmask_t met = live & W(hit_something)(hit);
    if (!m_any(met)) return met;
    W(surface_at)(sc, &b->ray, hit, met, s);
    W(attenuate)(sc, s, hit->t, group, met, &b->weight);
    return met;
}

/* The power heuristic (Veach 1995, beta = 2) for a sample of density a against b, computed from
 * the ratio of the smaller density to the larger: squaring a density first overflows float for a
 * grazing or distant emitter (a pdf beyond 1.8e19), and inf / inf is NaN. */
inline rreal_t W(power_heuristic)(rreal_t a, rreal_t b) {
    const rmask_t a_larger = a >= b;
    const rreal_t r = r_select(a / b, b / a, a_larger);
    const rreal_t h = r_select(r * r / (REAL(1.0) + r * r), REAL(1.0) / (REAL(1.0) + r * r), a_larger);
    return r_select(r_select(h, (rreal_t)(1), m_not(b > 0)), (rreal_t)(0), m_not(a > 0));
}

/* Adds the unpolarised radiance l that the rays in `escaped` bring from beyond the scene, times
 * their weight and `weight` (and with polarised output each Stokes row's share, ST_ADD_LIGHT). */
inline void W(add_escaped)(Radiance* radiance, const W(Branch)* b, rreal_t weight, rmask_t escaped, lanes_t l) {
    ST_RADIANCE(*radiance) += r_select((lanes_t)(0), b->weight * weight, escaped) * l; /* one expression: the fused multiply-add as before */
#ifdef ST_STOKES_ROWS
    for (int k = 0; k < 3; ++k) radiance->s[k + 1] += r_select((lanes_t)(0), b->weight * weight * b->pol.rows[k][0], escaped) * l;
#endif
}

#ifdef ST_HAS_ENVIRONMENT
/* Adds the environment's light that the rays in `escaped` bring, times their weight: the map's
 * radiance towards them, with the MIS weight of light found by a path's own direction after a
 * scattering vertex against next-event estimation to the map there (environment_direct); 1 after
 * the camera or a specular interaction, and for integrators without next-event estimation to the
 * map. In hybrid, 0 where a mirror or dielectric came after the last scattering vertex, if the
 * light part starts particles from the map: that light (L S+ D ... E) is its (kernels/light.cl).
 * Each ray's (u, v) on the map is found once for both the lookup and the density. */
inline void W(environment_escape)(const SceneRefs* sc, const W(Branch)* b, uint group, rmask_t escaped, Radiance* radiance) {
    __constant const StFrame* f = sc->frame;
    W(TexelSpectra) texels = W(no_texel_spectra)();
    rreal_t weight = (rreal_t)(1);
#ifdef ST_CAMERA_PATH_STATE
    const rmask_t sampled = escaped & (b->cam.last_pdf > 0);
    rreal_t light = (rreal_t)(0);
#endif
    ST_EACH_RAY(escaped) {
        const real3 d = ST_RAY_VEC3(b->ray.direction);
        const real2 uv = environment_uv(f, d);
        const TexelTaps taps = environment_taps_at(f, uv);
        W(put_taps)(&texels, ST_LANE, sc->environment, &taps);
#ifdef ST_CAMERA_PATH_STATE
        if (ST_RAY_MASK(sampled)) ST_PUT_REAL(light, environment_pdf_at(f, sc->environment, uv, d));
#endif
    }
#ifdef ST_CAMERA_PATH_STATE
    if (m_any(sampled)) weight = r_select(weight, W(power_heuristic)(b->cam.last_pdf, light), sampled);
#ifdef ST_HYBRID
    if (f->environment_target[3] > 0) weight = r_select(weight, (rreal_t)(0), escaped & m_not(sampled) & m_int(b->diffuse_depth > 0));
#endif
#endif
    const lanes_t l = W(texel_spectra_sum)(sc, &texels, group) * spectrum_lanes(sc->spectra, sc->lanes, f->environment_white_row, group);
    W(add_escaped)(radiance, b, weight, escaped, l);
}
#endif

/* The same for a camera branch: the rays that leave the scene add the background's radiance and end. */
inline rmask_t W(camera_next_surface)(const SceneRefs* sc, W(Branch)* b, uint group, W(Hit)* hit, W(Surface)* s,
                                      uint* rays, Radiance* radiance) {
    const rmask_t met = W(next_surface)(sc, b, group, hit, s, rays);
    const rmask_t escaped = W(branch_live)(b) & m_not(met);
#ifdef ST_VISIBLE_POINTS
    b->cam.travelled = r_select(b->cam.travelled, b->cam.travelled + hit->t, met);
#endif
#ifdef ST_HAS_BACKGROUND
    if (sc->frame->background_spectrum != ST_NO_SPECTRUM && m_any(escaped))
#ifdef ST_HAS_ENVIRONMENT
        if (sc->frame->environment_width > 0)
            W(environment_escape)(sc, b, group, escaped, radiance);
        else
#endif
        W(add_escaped)(radiance, b, (rreal_t)(1), escaped, spectrum_lanes(sc->spectra, sc->lanes, sc->frame->background_spectrum, group));
#endif
    b->weight = r_select(b->weight, (lanes_t)(0), escaped);
    return met;
}
