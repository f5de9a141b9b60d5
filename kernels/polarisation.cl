/* Polarisation (ST_HAS_POLARISATION): the Mueller matrices of the interfaces, per wavelength lane,
 * and (kernels/width/polarisation.cl) a branch's Stokes state over a ray width.
 *
 * Every matrix here has one form in the frame (s, p) of its plane of incidence, s the axis
 * normal to that plane (for a polariser: its transmission axis):
 *
 *       | a  b  0  0 |      a = (|r_s|^2 + |r_p|^2) / 2     (the unpolarised factor)
 *   M = | b  a  0  0 |      b = (|r_s|^2 - |r_p|^2) / 2     (diattenuation)
 *       | 0  0  c  d |      c + i d = r_s conj(r_p)          (retardance: the phase between s and p)
 *       | 0  0 -d  c |
 *
 * with Stokes S1 = |E_s|^2 - |E_p|^2 and S2, S3 from E_s conj(E_p), p = k x s for every beam (so
 * that a mirror at normal incidence has r_s = -r_p, and turns circular light's handedness).
 * Camera paths carry the adjoint, the row vector that measures what reaches the camera: it meets
 * each matrix transposed, which for this form is d -> -d. Sources: Born & Wolf, Principles of
 * Optics, sec. 1.5; Collett, Field Guide to Polarization (2005). */
#ifndef SPECTRACE_POLARISATION_CL
#define SPECTRACE_POLARISATION_CL

#include "bsdf.cl" /* onb */
#include "optics.cl"

/* Included unconditionally, and empty without ST_HAS_POLARISATION: the host inlines each file at
 * its first #include whatever the conditionals around it (host/device/kernel_sources.cpp), so a
 * first include inside some other #ifdef would hide it from the rest. */
#ifdef ST_HAS_POLARISATION

/* With polarised output (ST_POLARISED_OUTPUT) camera paths measure S1..S3 with three more rows of
 * the adjoint each (width/polarisation.cl); particles carry the Stokes vector itself, so the
 * light tracer's programs keep none. */
#if defined(ST_POLARISED_OUTPUT) && !defined(ST_PARTICLE_STATE)
#define ST_STOKES_ROWS
#endif

typedef struct {
    lanes_t a, b, c, d;
} Mueller;

/* The matrix of reflection with complex amplitudes r_s, r_p (or of transmission with t_s, t_p
 * scaled to intensities). */
inline Mueller mueller_of_amplitudes(clanes_t rs, clanes_t rp) {
    const lanes_t ns = c_norm(rs), np = c_norm(rp);
    Mueller m = {REAL(0.5) * (ns + np), REAL(0.5) * (ns - np), rs.re * rp.re + rs.im * rp.im, rs.im * rp.re - rs.re * rp.im};
    return m;
}

/* Zero where `none` holds: no interface (eta = 1) reflects nothing, and its transmission
 * (transmission_mueller) is then the identity. */
inline Mueller select_none(Mueller m, lmask_t none) {
    m.a = select(m.a, (lanes_t)(0), none);
    m.b = select(m.b, (lanes_t)(0), none);
    m.c = select(m.c, (lanes_t)(0), none);
    m.d = select(m.d, (lanes_t)(0), none);
    return m;
}

/* Reflection at a dielectric of relative index eta (incident over transmitted) for incidence
 * cosine cos_i, with c2 = cos^2 of the refraction angle (cos_t_squared): real amplitudes, or
 * under total internal reflection (c2 <= 0) unit ones whose phases part s from p (a Fresnel
 * rhomb's quarter wave). The same amplitudes as fresnel_dielectric. */
inline Mueller dielectric_reflection_mueller(lanes_t cos_i, lanes_t eta, lanes_t c2) {
    const clanes_t cos_t = c_make(sqrt(fmax(c2, (lanes_t)(0))), sqrt(fmax(-c2, (lanes_t)(0))));
    const clanes_t ec = c_make(eta * cos_i, (lanes_t)(0)), ci = c_make(cos_i, (lanes_t)(0));
    const clanes_t et = c_scale(cos_t, eta);
    Mueller m = mueller_of_amplitudes(c_div(c_sub(ec, cos_t), c_add(ec, cos_t)), c_div(c_sub(ci, et), c_add(ci, et)));
    const lmask_t tir = c2 <= (lanes_t)(0);
    m.a = select(m.a, (lanes_t)(1), tir); /* |r| = 1 exactly: nothing refracts */
    m.b = select(m.b, (lanes_t)(0), tir);
    return select_none(m, eta == (lanes_t)(1));
}

/* Transmission through a lossless interface whose reflection is r: T_s = 1 - R_s and T_p = 1 - R_p
 * (the eta^2 of radiance is the caller's), with t_s conj(t_p) real and positive (a bare
 * interface: no retardance; a film's phase is film_transmission_mueller's). */
inline Mueller transmission_mueller(const Mueller* r) {
    const lanes_t ts = (lanes_t)(1) - (r->a + r->b), tp = (lanes_t)(1) - (r->a - r->b);
    Mueller m = {(lanes_t)(1) - r->a, -r->b, sqrt(fmax(ts * tp, (lanes_t)(0))), (lanes_t)(0)};
    return m;
}

/* Reflection at a conductor of relative complex index n + i k (incident medium 1): q = cos_i and
 * q_m = sqrt((n + ik)^2 - sin^2) in amplitude_s and amplitude_p, with Re(q_m^2) in the same
 * cancellation-free form as fresnel_conductor. */
inline Mueller conductor_mueller(lanes_t cos_i, lanes_t n, lanes_t k) {
    const lanes_t t = (n - (lanes_t)(1)) * (n + (lanes_t)(1)) - k * k + cos_i * cos_i, nk2 = (lanes_t)(2) * n * k;
    const clanes_t qm = c_sqrt(c_make(t, nk2)), em = c_make((n - k) * (n + k), nk2);
    const clanes_t one = c_make((lanes_t)(1), (lanes_t)(0)), qi = c_make(cos_i, (lanes_t)(0));
    return mueller_of_amplitudes(amplitude_s(qi, qm), amplitude_p(qi, one, qm, em));
}

/* A thin film's reflection (film_amplitudes): its s and p amplitudes from Airy's sum. */
inline Mueller film_mueller(lanes_t cos_i, lanes_t n1, lanes_t n2, lanes_t n3, lanes_t k3, lanes_t k0d) {
    clanes_t rs, rp;
    film_amplitudes(cos_i, n1, n2, n3, k3, k0d, &rs, &rp);
    return mueller_of_amplitudes(rs, rp);
}

/* Transmission through a thin film (film_transmission_phase): the bare form with the film's phase
 * between t_s and t_p, c + i d = sqrt(T_s T_p) e^(i delta). */
inline Mueller film_transmission_mueller(const Mueller* r, lanes_t cos_i, lanes_t n1, lanes_t n2, lanes_t n3, lanes_t k0d) {
    Mueller m = transmission_mueller(r);
    const clanes_t u = film_transmission_phase(cos_i, n1, n2, n3, k0d);
    m.d = m.c * u.im;
    m.c = m.c * u.re;
    return m;
}

/* A linear polariser (in the frame of its transmission axis): intensity transmittance k1 along
 * the axis and k2 across it (an ideal sheet: 1 and 0), no retardance. */
inline Mueller polariser_mueller(lanes_t k1, lanes_t k2) {
    Mueller m = {REAL(0.5) * (k1 + k2), REAL(0.5) * (k1 - k2), sqrt(k1 * k2), (lanes_t)(0)};
    return m;
}

/* A mirror of reflectance r taken as a perfect conductor scaled by r: r_s = -r_p, so S2 and S3
 * turn sign (a unit matrix; the caller weighs by r as without polarisation). */
inline Mueller ideal_mirror_mueller(void) {
    Mueller m = {(lanes_t)(1), (lanes_t)(0), (lanes_t)(-1), (lanes_t)(0)};
    return m;
}

/* A polariser's transmission axis (kernels/materials.cl), in real precision. */
inline real3 polariser_world_axis(MaterialRef mat) {
    const float3 a = polariser_axis(mat);
    return (real3)(a.x, a.y, a.z);
}

#define ST_RAY_WIDTH 1
#include "width/define.cl"
#include "width/polarisation.cl"
#include "width/undef.cl"

#ifdef ST_WIDTH_16
#define ST_RAY_WIDTH 16
#include "width/define.cl"
#include "width/polarisation.cl"
#include "width/undef.cl"
#endif

#endif /* ST_HAS_POLARISATION */

#endif
