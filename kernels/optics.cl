/* Smooth dielectric interfaces: exact unpolarised Fresnel reflectance and Snell refraction, per
 * wavelength lane. eta = eta_i / eta_t, the index on the incident side over the other. */
#ifndef SPECTRACE_OPTICS_CL
#define SPECTRACE_OPTICS_CL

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

#endif
