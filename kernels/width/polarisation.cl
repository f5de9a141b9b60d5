/* A branch's polarisation over a ray width (kernels/ray_width.cl; the matrices are
 * kernels/polarisation.cl): per wavelength lane the Stokes vector divided by its S0, whose S0 is the
 * branch's weight, in the frame of the unit axis `frame` across the ray (its second axis k x
 * frame, k the direction light travels). Kept divided so that every scalar factor (a BSDF's, a
 * probability's, an attenuation's) leaves it alone: only the interfaces and polarisers change it,
 * and scattering vertices reset it. For a camera path it is the adjoint (kernels/polarisation.cl).
 * At width 1 the lanes share the ray's frame; at width 16 ray l has its own. No include guard:
 * included once per width. */

typedef struct {
    lanes_t q, u, v;   /* S1 / S0, S2 / S0, S3 / S0 */
    rvec3_t frame;     /* the axis S1 is measured along (meaningless while q = u = v = 0) */
#ifdef ST_STOKES_ROWS
    /* A camera path's adjoint rows of the camera's S1, S2, S3 (kernels/camera.cl, camera_branch),
     * each divided by the branch weight as (1, q, u, v) is: what each Stokes component of the
     * light arriving here adds to the pixel's S1, S2, S3 (kernels/polarisation.cl, ST_STOKES_ROWS). */
    lanes_t rows[3][4];
#endif
} W(Polarisation);

inline W(Polarisation) W(unpolarised)(void) {
    W(Polarisation) p = {(lanes_t)(0), (lanes_t)(0), (lanes_t)(0), V3((rreal_t)(1), (rreal_t)(0), (rreal_t)(0))};
#ifdef ST_STOKES_ROWS
    for (int k = 0; k < 3; ++k)
        for (int i = 0; i < 4; ++i) p.rows[k][i] = (lanes_t)(0);
#endif
    return p;
}

/* Into *to, b's state where m holds and a's elsewhere; to may be a. Through pointers, since a state
 * passed or returned by value is copied (384 bytes or more at a width of 16). */
inline void W(select_polarisation)(W(Polarisation)* to, const W(Polarisation)* a, const W(Polarisation)* b, rmask_t m) {
    to->q = r_select(a->q, b->q, m);
    to->u = r_select(a->u, b->u, m);
    to->v = r_select(a->v, b->v, m);
    to->frame = v3_select(a->frame, b->frame, m);
#ifdef ST_STOKES_ROWS
    for (int k = 0; k < 3; ++k)
        for (int i = 0; i < 4; ++i) to->rows[k][i] = r_select(a->rows[k][i], b->rows[k][i], m);
#endif
}

/* A scattering vertex's reflection is unpolarised (every BSDF here depolarises). */
inline void W(depolarise)(W(Polarisation)* p, rmask_t m) {
    p->q = r_select(p->q, (lanes_t)(0), m);
    p->u = r_select(p->u, (lanes_t)(0), m);
    p->v = r_select(p->v, (lanes_t)(0), m);
#ifdef ST_STOKES_ROWS
    for (int k = 0; k < 3; ++k)
        for (int i = 1; i < 4; ++i) p->rows[k][i] = r_select(p->rows[k][i], (lanes_t)(0), m);
#endif
}

inline rvec3_t W(v3_cross)(rvec3_t a, rvec3_t b) {
    return V3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}

/* Vector a made perpendicular to unit direction d (unnormalised), or any axis across d where a
 * has no part across it. */
inline rvec3_t W(across)(rvec3_t a, rvec3_t d) {
    const rvec3_t f = v3_sub(a, v3_scale(d, v3_dot(a, d)));
    const rmask_t none = m_not(v3_dot(f, f) > (rreal_t)(REAL(1e-12)));
    if (!m_any(none)) return f;
    rvec3_t t, b;
    W(onb)(d, &t, &b);
    return v3_select(f, t, none);
}

/* The s axis of the plane of incidence of direction d on normal n, normalize(n x d); at normal
 * incidence (no plane) the state's own axis made perpendicular to d, or any axis across d. */
inline rvec3_t W(incidence_axis)(rvec3_t d, rvec3_t n, rvec3_t frame) {
    rvec3_t s = W(v3_cross)(n, d);
    const rmask_t none = v3_dot(s, s) < (rreal_t)(REAL(1e-12));
    if (m_any(none)) s = v3_select(s, W(across)(frame, d), none);
    return v3_normalize(s);
}

/* The state *p of the rays in `in` turned into the frame of `axis` (across k, the direction light
 * travels there), then through matrix m, into *to (the other rays keep p's state; to may be p):
 * returns each lane's factor S0' / S0 = a + b q (0 where nothing passes, the state then
 * unpolarised). adjoint: a camera path's (the transpose). */
inline lanes_t W(polarise)(const W(Polarisation)* p, W(Polarisation)* to, const Mueller* m, rvec3_t axis, rvec3_t k, bool adjoint,
                           rmask_t in) {
    const rreal_t c = v3_dot(p->frame, axis), s = v3_dot(axis, W(v3_cross)(k, p->frame));
    const rreal_t r = c * c + s * s;
    const rmask_t turn = r > 0;
    const rreal_t cos2 = r_select((rreal_t)(1), (c * c - s * s) / r, turn);
    const rreal_t sin2 = r_select((rreal_t)(0), REAL(2.0) * c * s / r, turn);
    const lanes_t q = cos2 * p->q + sin2 * p->u, u = cos2 * p->u - sin2 * p->q;
    const lanes_t g = m->a + m->b * q;
    const lanes_t inv = select((lanes_t)(0), (lanes_t)(1) / g, g > (lanes_t)(0));
    const lanes_t d = adjoint ? -m->d : m->d;
    W(Polarisation) out;
    out.q = (m->b + m->a * q) * inv;
    out.u = (m->c * u + d * p->v) * inv;
    out.v = (m->c * p->v - d * u) * inv;
    out.frame = axis;
#ifdef ST_STOKES_ROWS
    /* The rows turn and meet the matrix as the state does, each divided by the same factor. */
    for (int k = 0; k < 3; ++k) {
        const lanes_t r1 = cos2 * p->rows[k][1] + sin2 * p->rows[k][2], r2 = cos2 * p->rows[k][2] - sin2 * p->rows[k][1];
        out.rows[k][0] = (m->a * p->rows[k][0] + m->b * r1) * inv;
        out.rows[k][1] = (m->b * p->rows[k][0] + m->a * r1) * inv;
        out.rows[k][2] = (m->c * r2 + d * p->rows[k][3]) * inv;
        out.rows[k][3] = (m->c * p->rows[k][3] - d * r2) * inv;
    }
#endif
    W(select_polarisation)(to, p, &out, in);
    return fmax(g, (lanes_t)(0));
}

/* The direction light travels along a branch's ray: its own for particles, the reverse for camera paths. */
inline rvec3_t W(light_direction)(rvec3_t d, bool adjoint) { return adjoint ? v3_neg(d) : d; }

#ifdef ST_HAS_POLARISER
/* The factor a linear polariser of transmittances k1 along and k2 across its axis (a world
 * vector; the ray sees its part across the ray) passes per lane of the rays in `in` of direction
 * d, turning their state (adjoint: a camera path's). Seen along its axis, any axis across. */
inline lanes_t W(polariser_factor)(W(Polarisation)* p, lanes_t k1, lanes_t k2, rvec3_t axis, rvec3_t d, bool adjoint, rmask_t in) {
    const Mueller m = polariser_mueller(k1, k2);
    return W(polarise)(p, p, &m, v3_normalize(W(across)(axis, d)), W(light_direction)(d, adjoint), adjoint, in);
}
#endif

#ifdef ST_POLARISED_OUTPUT
/* The camera's frame for a ray of direction d through it: its right vector (StFrame.horizontal)
 * across d. Light arrives along -d, so the frame's second axis, (-d) x right, is the image's up:
 * S1 > 0 horizontal, S2 > 0 at +45 degrees from right towards up. */
inline rvec3_t W(camera_axis)(__constant const StFrame* f, rvec3_t d) {
    return v3_normalize(W(across)(RVEC3(load_real3c(f->horizontal)), d));
}

/* A camera path's first state: the unpolarised measurement of S0 (the branch's weight), and the
 * unit rows of S1, S2, S3 in the camera's frame. */
inline W(Polarisation) W(camera_polarisation)(__constant const StFrame* f, rvec3_t d) {
    W(Polarisation) p = W(unpolarised)();
    p.frame = W(camera_axis)(f, d);
#ifdef ST_STOKES_ROWS
    for (int k = 0; k < 3; ++k) p.rows[k][k + 1] = (lanes_t)(1);
#endif
    return p;
}

/* The state of light arriving at the camera along k (the direction it travels) turned into the
 * camera's frame, for the rays in `in`. */
inline void W(to_camera_frame)(W(Polarisation)* p, __constant const StFrame* f, rvec3_t k, rmask_t in) {
    const Mueller identity = {(lanes_t)(1), (lanes_t)(0), (lanes_t)(1), (lanes_t)(0)};
    W(polarise)(p, p, &identity, W(camera_axis)(f, k), k, false, in);
}
#endif
