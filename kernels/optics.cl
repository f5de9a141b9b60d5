/* Smooth dielectric interfaces: exact unpolarised Fresnel reflectance and Snell refraction, per
 * wavelength lane. eta = eta_i / eta_t, the index on the incident side over the other. */
#ifndef SPECTRACE_OPTICS_CL
#define SPECTRACE_OPTICS_CL

#include "complex_lanes.cl"
#include "ray_width.cl"

/* cos theta_t^2 = 1 - eta^2 (1 - cos_i^2), negative under total internal reflection. Evaluated
 * as (1 - eta)(1 + eta) + eta^2 cos_i^2: for eta near 1 at grazing incidence the textbook form
 * subtracts two numbers near 1 and loses most digits in float32; this form has no cancellation
 * (1 - eta is exact there). */
inline lanes_t cos_t_squared(lanes_t cos_i, lanes_t eta) {
    const lanes_t c2 = ((lanes_t)(1) - eta) * ((lanes_t)(1) + eta) + eta * eta * (cos_i * cos_i);
    /* eta = 1 is no interface: the ray goes straight on, exactly. */
    return select(c2, cos_i * cos_i, eta == (lanes_t)(1));
}

/* Unpolarised reflectance (|r_s|^2 + |r_p|^2) / 2 of an interface with relative index eta for
 * incidence cosine cos_i >= 0; 1 under total internal reflection. At eta = 1 it is exactly 0.
 * Per lane: a shared ray passes one cosine to every lane, a packet one per ray. */
inline lanes_t fresnel_dielectric(lanes_t cos_i, lanes_t eta) {
    const lanes_t c2 = cos_t_squared(cos_i, eta);
    const lmask_t tir = c2 <= 0;
    const lanes_t cos_t = sqrt(fmax(c2, (lanes_t)(0)));
    /* r_s = (eta cos_i - cos_t) / (eta cos_i + cos_t), r_p = (cos_i - eta cos_t) / (cos_i + eta cos_t) */
    const lanes_t rs = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
    const lanes_t rp = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
    lanes_t r = REAL(0.5) * (rs * rs + rp * rp);
    /* The ratios are finite for every eta > 0 (the host forbids eta = 0); eta = 1 reflects nothing. */
    r = select(r, (lanes_t)(0), eta == (lanes_t)(1));
    return select(r, (lanes_t)(1), tir);
}

/* Unpolarised reflectance (R_s + R_p) / 2 of a smooth conductor of relative complex index
 * n + i k (the metal's over the incident medium's) for incidence cosine cos_i in [0, 1]. With
 * a^2 - b^2 = n^2 - k^2 - sin^2 and 2ab = 2nk (a + ib the complex cosine of refraction times
 * the index), R_s = ((a - cos)^2 + b^2) / ((a + cos)^2 + b^2) and R_p = R_s ((a cos - sin^2)^2 +
 * b^2 cos^2) / ((a cos + sin^2)^2 + b^2 cos^2). a^2 and b^2 are taken from whichever of
 * (|w| +- t) / 2 has no cancellation, the other as n^2 k^2 over it, so that k -> 0 leaves the
 * dielectric's reflectance (total reflection where n < sin) and a tiny k keeps its digits.
 * Grazing incidence gives 1. */
inline lanes_t fresnel_conductor(lanes_t cos_i, lanes_t n, lanes_t k) {
    const lanes_t c2 = cos_i * cos_i, s2 = (lanes_t)(1) - c2;
    /* t = n^2 - k^2 - sin^2, as (n - 1)(n + 1) - k^2 + cos^2: no cancellation for n near 1 at grazing. */
    const lanes_t t = (n - (lanes_t)(1)) * (n + (lanes_t)(1)) - k * k + c2, nk2 = (n * k) * (n * k);
    const lanes_t w = hypot(t, (lanes_t)(2) * n * k);
    const lanes_t big = REAL(0.5) * (w + fabs(t));
    const lanes_t small = select(nk2 / big, (lanes_t)(0), big == (lanes_t)(0));
    const lmask_t t_positive = t >= (lanes_t)(0);
    const lanes_t a2 = select(small, big, t_positive), b2 = select(big, small, t_positive);
    const lanes_t a = sqrt(a2);
    /* Both quotients are 0 / 0 only for n = 1, k = 0 (no interface) met at grazing: 0 there. */
    const lanes_t tiny = (lanes_t)(REAL(1e-30));
    const lanes_t rs = ((a - cos_i) * (a - cos_i) + b2) / fmax((a + cos_i) * (a + cos_i) + b2, tiny);
    const lanes_t ac = a * cos_i, bc2 = b2 * c2;
    const lanes_t rp = rs * (((ac - s2) * (ac - s2) + bc2) / fmax((ac + s2) * (ac + s2) + bc2, tiny));
    return REAL(0.5) * (rs + rp);
}

/* Fresnel amplitudes for s and p from medium i to medium j, in the form that needs no cosines:
 * q = n cos(theta) = sqrt(n^2 - (n_1 sin theta_1)^2) in each medium (complex where the wave is
 * evanescent or the medium absorbs), e = n^2. r_s = (q_i - q_j) / (q_i + q_j),
 * r_p = (e_j q_i - e_i q_j) / (e_j q_i + e_i q_j): one sign convention for every interface. */
inline clanes_t amplitude_s(clanes_t qi, clanes_t qj) { return c_div(c_sub(qi, qj), c_add(qi, qj)); }
inline clanes_t amplitude_p(clanes_t qi, clanes_t ei, clanes_t qj, clanes_t ej) {
    const clanes_t a = c_mul(ej, qi), b = c_mul(ei, qj);
    return c_div(c_sub(a, b), c_add(a, b));
}

/* Airy's sum of a film's multiple reflections: r = (r12 + r23 z) / (1 + r12 r23 z), z = e^(2i beta). */
inline clanes_t film_amplitude(clanes_t r12, clanes_t r23, clanes_t z) {
    const clanes_t r23z = c_mul(r23, z);
    return c_div(c_add(r12, r23z), c_add(c_make((lanes_t)(1), (lanes_t)(0)), c_mul(r12, r23z)));
}

/* One polarisation's |r|^2 from real amplitudes a = r12, b = r23 and the film's phase 2 beta
 * (its cosine and sine): |a + b e^(2i beta)|^2 / |1 + ab e^(2i beta)|^2, each a sum of squares, so
 * that a ~ -b (a film between equal media) cannot cancel below 0. */
inline lanes_t film_norm_real(lanes_t a, lanes_t b, lanes_t cos_phase, lanes_t sin_phase) {
    const lanes_t ab = a * b;
    const lanes_t num = (a + b * cos_phase) * (a + b * cos_phase) + (b * sin_phase) * (b * sin_phase);
    const lanes_t den = ((lanes_t)(1) + ab * cos_phase) * ((lanes_t)(1) + ab * cos_phase) + (ab * sin_phase) * (ab * sin_phase);
    return num / den;
}

/* A thin film's complex s and p amplitudes (film_reflectance has the arguments), in the general
 * form: complex roots and quotients, every case of total reflection and absorption included. */
inline void film_amplitudes(lanes_t cos_i, lanes_t n1, lanes_t n2, lanes_t n3, lanes_t k3, lanes_t k0d, clanes_t* rs,
                            clanes_t* rp) {
    const lanes_t q1 = n1 * cos_i, q1sq = q1 * q1;
    const lanes_t q2r = (n2 - n1) * (n2 + n1) + q1sq;
    const lanes_t q3r = (n3 - n1) * (n3 + n1) - k3 * k3 + q1sq;
    const clanes_t e1 = c_make(n1 * n1, (lanes_t)(0)), e2 = c_make(n2 * n2, (lanes_t)(0));
    const clanes_t e3 = c_make((n3 - k3) * (n3 + k3), (lanes_t)(2) * n3 * k3);
    const clanes_t q2 = c_sqrt(c_make(q2r, (lanes_t)(0)));
    const clanes_t q3 = c_sqrt(c_make(q3r, e3.im));
    const clanes_t z = c_exp_i(c_scale(q2, (lanes_t)(2) * k0d));
    const clanes_t cq1 = c_make(q1, (lanes_t)(0));
    *rs = film_amplitude(amplitude_s(cq1, q2), amplitude_s(q2, q3), z);
    *rp = film_amplitude(amplitude_p(cq1, e1, q2, e2), amplitude_p(q2, e2, q3, e3), z);
}

/* The phase between a thin film's transmitted s and p amplitudes (dielectric media: k3 = 0), as
 * the unit complex t_s conj(t_p) / |t_s conj(t_p)|. Airy: t = t12 t23 e^(i beta) / (1 + r12 r23 z),
 * and with real indices each t_ij is 1 + r_ij times a real positive factor, so only those and the
 * denominators carry phase (e^(i beta) is common to s and p). 1 where nothing is transmitted. */
inline clanes_t film_transmission_phase(lanes_t cos_i, lanes_t n1, lanes_t n2, lanes_t n3, lanes_t k0d) {
    const lanes_t q1 = n1 * cos_i, q1sq = q1 * q1;
    const clanes_t e1 = c_make(n1 * n1, (lanes_t)(0)), e2 = c_make(n2 * n2, (lanes_t)(0)), e3 = c_make(n3 * n3, (lanes_t)(0));
    const clanes_t q2 = c_sqrt(c_make((n2 - n1) * (n2 + n1) + q1sq, (lanes_t)(0)));
    const clanes_t q3 = c_sqrt(c_make((n3 - n1) * (n3 + n1) + q1sq, (lanes_t)(0)));
    const clanes_t z = c_exp_i(c_scale(q2, (lanes_t)(2) * k0d)), cq1 = c_make(q1, (lanes_t)(0));
    const clanes_t one = c_make((lanes_t)(1), (lanes_t)(0));
    const clanes_t s12 = amplitude_s(cq1, q2), s23 = amplitude_s(q2, q3);
    const clanes_t p12 = amplitude_p(cq1, e1, q2, e2), p23 = amplitude_p(q2, e2, q3, e3);
    const clanes_t ts = c_div(c_mul(c_add(one, s12), c_add(one, s23)), c_add(one, c_mul(c_mul(s12, s23), z)));
    const clanes_t tp = c_div(c_mul(c_add(one, p12), c_add(one, p23)), c_add(one, c_mul(c_mul(p12, p23), z)));
    const clanes_t u = c_mul(ts, c_make(tp.re, -tp.im));
    const lanes_t m = sqrt(c_norm(u));
    const lmask_t none = !(m > (lanes_t)(0));
    return c_make(select(u.re / m, (lanes_t)(1), none), select(u.im / m, (lanes_t)(0), none));
}

/* Unpolarised reflectance (|r_s|^2 + |r_p|^2) / 2 of a thin film of index n2 and thickness d on a
 * substrate of complex index n3 + i k3 (k3 = 0: a dielectric), seen from a medium of index n1 at
 * incidence cosine cos_i; k0d = 2 pi d / wavelength (all indices relative to air, at air
 * wavelengths: n / lambda is the same in vacuum). The film's phase is beta = k0d q2. Exact for
 * every angle: total internal reflection at either face (q imaginary) and a film too thick or too
 * thin to see included; d = 0 gives the bare substrate. q^2 = n^2 - (n1 sin)^2 is evaluated as
 * (n - n1)(n + n1) + (n1 cos)^2: exact where a medium's index equals the incident one's, and free
 * of cancellation at grazing incidence. */
inline lanes_t film_reflectance(lanes_t cos_i, lanes_t n1, lanes_t n2, lanes_t n3, lanes_t k3, lanes_t k0d) {
    const lanes_t q1 = n1 * cos_i, q1sq = q1 * q1;
    const lanes_t q2r = (n2 - n1) * (n2 + n1) + q1sq;
    const lanes_t q3r = (n3 - n1) * (n3 + n1) - k3 * k3 + q1sq; /* the real part of q3^2 */
    if (max_lane(k3) == 0 && max_lane(-q2r) < 0 && max_lane(-q3r) < 0) {
        /* Every amplitude real (a dielectric substrate, no total reflection in any lane): the
         * classic form, with a sine and a cosine in place of complex roots and quotients. */
        const lanes_t q2 = sqrt(q2r), q3 = sqrt(q3r);
        const lanes_t e1 = n1 * n1, e2 = n2 * n2, e3 = n3 * n3;
        lanes_t c;
        const lanes_t sn = sincos(REAL(2.0) * k0d * q2, &c);
        const lanes_t rs = film_norm_real((q1 - q2) / (q1 + q2), (q2 - q3) / (q2 + q3), c, sn);
        const lanes_t rp = film_norm_real((e2 * q1 - e1 * q2) / (e2 * q1 + e1 * q2), (e3 * q2 - e2 * q3) / (e3 * q2 + e2 * q3), c, sn);
        return fmin((lanes_t)(1), REAL(0.5) * (rs + rp));
    }
    clanes_t rs, rp;
    film_amplitudes(cos_i, n1, n2, n3, k3, k0d, &rs, &rp);
    return fmin((lanes_t)(1), REAL(0.5) * (c_norm(rs) + c_norm(rp)));
}

#endif
