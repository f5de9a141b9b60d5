/* Visibility between two points, over a ray width (kernels/ray_width.cl), for every shadow ray and
 * camera connection: a segment from a surface point (its origin offset off the surface) to a
 * target, and what crosses it. No include guard: included once per width. */

/* The ray from surface point p (its error scale from surface_point), offset to the side of
 * normal `side`, towards `target`; dist is the distance from that origin to the target, dist2 its
 * square. */
typedef struct {
    W(Ray) ray;
    rreal_t dist, dist2;
} W(Segment);

inline W(Segment) W(segment_to)(rvec3_t p, rreal_t scale, rvec3_t side, rvec3_t target) {
    W(Segment) seg;
    seg.ray.origin = W(offset_ray_origin)(p, scale, side);
    const rvec3_t to = v3_sub(target, seg.ray.origin);
    seg.dist2 = v3_dot(to, to);
    seg.dist = v3_length(to);
    seg.ray.direction = v3_div(to, seg.dist);
    return seg;
}

#ifdef ST_HAS_POLARISER
/* The polarisation the polarisers on a segment leave its light in (it enters unpolarised). */
typedef W(Polarisation) W(SheetState);
#else
typedef int W(SheetState); /* nothing: no polarisers */
#endif

/* What reaches distance t_max along each ray in `live`, per lane: 0 behind anything opaque, else
 * the product of the specular transmittances tau_s of the thin sheets it crosses (passing straight
 * through does not bend the ray, so the connection stays exact). More than ST_MAX_SHEETS sheets
 * count as opaque. Without such sheets this is the occlusion test. *state (unless null): what
 * the polarisers did, for light travelling along the ray (a camera link's). */
inline lanes_t W(transmittance_along)(const SceneRefs* sc, const W(Ray)* ray, rreal_t t_max, uint group, rmask_t live,
                                      W(SheetState)* state) {
#ifdef ST_HAS_SPECULAR_TRANSMISSION
    lanes_t through = r_select((lanes_t)(0), (lanes_t)(1), live);
    W(Ray) r = *ray;
#ifdef ST_HAS_POLARISER
    W(Polarisation) pol = W(unpolarised)();
#endif
    const rvec3_t end = v3_add(ray->origin, v3_scale(ray->direction, t_max));
    rreal_t left = t_max;
    for (uint k = 0; m_any(live); ++k) {
        W(Hit) h;
        W(intersect_scene)(sc, &r, left, live, &h);
        live &= W(hit_something)(&h);
        if (!m_any(live)) break;
        rint_t row = (rint_t)((int)ST_NO_SPECTRUM);
#ifdef ST_HAS_POLARISER
        rint_t blocked = (rint_t)((int)ST_NO_SPECTRUM);
        rvec3_t axis = r.direction;
#endif
        ST_EACH_RAY(live) {
            MaterialRef m = sc->materials + ST_RAY_INT(h.material);
            if (has_specular_transmission(m)) ST_PUT_INT(row, (int)sheet_specular_transmittance_row(m));
#ifdef ST_HAS_POLARISER
            if (is_polariser(m)) {
                ST_PUT_INT(row, (int)polariser_transmittance_row(m));
                ST_PUT_INT(blocked, (int)polariser_blocked_row(m));
                ST_PUT_VEC3(axis, polariser_world_axis(m));
            }
#endif
        }
        const rmask_t opaque = live & m_int(row == (int)ST_NO_SPECTRUM);
        through = r_select(through, (lanes_t)(0), k == ST_MAX_SHEETS ? live : opaque);
        live &= m_not(opaque);
        if (k == ST_MAX_SHEETS || !m_any(live)) break;
        rreal_t scale;
        const rvec3_t p = W(surface_point)(sc, &r, &h, live, &scale);
#ifdef ST_HAS_TEXTURES
        rreal_t u, v;
        W(surface_uv)(sc, &h, p, live, &u, &v);
        lanes_t tau = W(surface_spectrum_per_ray)(sc, row, group, u, v, live);
#else
        lanes_t tau = r_spectrum(sc, row, group, live);
#endif
#ifdef ST_HAS_POLARISER
        /* Polarisers in turn: the light leaves the source unpolarised (a shadow ray ends at an
         * unpolarised light, and starts at a scattering vertex, which depolarises), and a
         * polariser's matrix is symmetric, so what reaches the far end is the same read either
         * way along the segment. */
        const rmask_t polarising = live & m_int(blocked != (int)ST_NO_SPECTRUM);
        if (m_any(polarising))
            tau = r_select(tau, W(polariser_factor)(&pol, tau, r_spectrum(sc, blocked, group, polarising), axis, r.direction, false, polarising),
                           polarising);
#endif
        through = r_select(through, through * tau, live);
        const rvec3_t ng = W(geometric_normal)(sc, &h, p, live);
        r.origin = v3_select(r.origin, W(offset_ray_origin)(p, scale, v3_select(v3_neg(ng), ng, v3_dot(ng, r.direction) > 0)), live);
        left = r_select(left, v3_dot(v3_sub(end, r.origin), r.direction), live);
        live &= left > 0;
    }
#ifdef ST_HAS_POLARISER
    if (state) *state = pol;
#endif
    return through;
#else
    (void)state;
    return r_select((lanes_t)(0), (lanes_t)(1), live & m_not(W(occluded)(sc, ray, t_max, live)));
#endif
}

/* What crosses the segment up to distance `reach` from its origin (the target itself is not
 * tested when reach < dist), for the rays in `live`; counts the rays. *state: as
 * transmittance_along's. */
inline lanes_t W(connect)(const SceneRefs* sc, const W(Segment)* seg, rreal_t reach, uint group, rmask_t live, uint* rays,
                          W(SheetState)* state) {
    *rays += r_count(live);
    return W(transmittance_along)(sc, &seg->ray, reach, group, live, state);
}
