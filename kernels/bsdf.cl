/* Reflection models with sampling and densities, for the path and light integrators.
 *
 * glossy: the normalised, energy-conserving modified Phong model (Lafortune and Willems 1994),
 *   f(wi, wo) = kd/pi + ks (n + 2)/(2 pi) cos^n(alpha),  alpha the angle between wo and the mirror
 *   direction of wi, with kd + ks <= 1 (checked on load), so no lane returns more than it receives.
 * Sampling picks the diffuse part with probability Pd = mean(kd) / (mean(kd) + ks), else the lobe
 * about the mirror direction, and weights by f cos / pdf with the mixture density, so every lane's
 * estimate is unbiased. The lobe's cos(alpha) = u^(1/(n+1)) is computed as exp(ln u/(n+1)) and
 * sin(alpha) as sqrt(-expm1(2 ln u/(n+1))): the textbook 1 - cos^2 loses every digit in float32
 * once n reaches about 1e6. */
#ifndef SPECTRACE_BSDF_CL
#define SPECTRACE_BSDF_CL

#include "common.cl"

inline void onb(real3 n, real3* t, real3* b) {
    const real sign = copysign(REAL(1.0), n.z);
    const real a = REAL(-1.0) / (sign + n.z);
    const real c = n.x * n.y * a;
    *t = (real3)(REAL(1.0) + sign * n.x * n.x * a, sign * c, -sign * n.x);
    *b = (real3)(c, sign + n.y * n.y * a, -n.y);
}

/* A unit vector, uniform over the sphere. */
inline real3 sample_sphere(real u1, real u2) {
    const real z = REAL(1.0) - REAL(2.0) * u1, r = sqrt(fmax(REAL(0.0), REAL(1.0) - z * z));
    const real phi = REAL(2.0) * ST_PI * u2;
    return (real3)(r * cos(phi), r * sin(phi), z);
}

/* A direction about axis with density cos(theta)/pi over the hemisphere of axis (Malley's method
 * over a branchless orthonormal basis, Duff et al. 2017). */
inline real3 sample_cosine_about(real3 axis, real u1, real u2) {
    real3 t, b;
    onb(axis, &t, &b);
    const real r = sqrt(u1), phi = REAL(2.0) * ST_PI * u2;
    return normalize(r * cos(phi) * t + r * sin(phi) * b + sqrt(fmax(REAL(0.0), REAL(1.0) - u1)) * axis);
}

/* A direction about axis with density (n+1)/(2 pi) cos^n(alpha), stable for huge n. */
inline real3 sample_phong_lobe(real3 axis, real exponent, real u1, real u2) {
    real3 t, b;
    onb(axis, &t, &b);
    const real l = log(fmax(u1, REAL(1e-30))) / (exponent + REAL(1.0));
    const real cos_a = exp(l);
    const real sin_a = sqrt(fmax(REAL(0.0), -expm1(REAL(2.0) * l)));
    const real phi = REAL(2.0) * ST_PI * u2;
    return normalize(sin_a * cos(phi) * t + sin_a * sin(phi) * b + cos_a * axis);
}

inline real phong_lobe_cos(real3 wo, real3 r) { return fmax(REAL(0.0), dot(wo, r)); }

/* f(wi -> wo) cos(theta_o) is not included. wi points towards the surface (the arriving
 * direction), wo away from it; n faces wo's side. */
inline lanes_t glossy_f(lanes_t kd, real ks, real exponent, real3 wi, real3 wo, real3 n) {
    if (dot(wo, n) <= 0) return (lanes_t)(0);
    const real3 r = wi - REAL(2.0) * dot(wi, n) * n; /* mirror direction of the arriving ray */
    const real c = phong_lobe_cos(wo, r);
    const real lobe = c > 0 ? ks * (exponent + REAL(2.0)) / (REAL(2.0) * ST_PI) * pow(c, exponent) : REAL(0.0);
    return kd / ST_PI + lobe;
}

inline real glossy_diffuse_probability(lanes_t kd, real ks) {
    const real d = max_lane(kd); /* a bound on every lane's diffuse part */
    return d + ks > 0 ? d / (d + ks) : REAL(1.0);
}

inline real glossy_pdf(lanes_t kd, real ks, real exponent, real3 wi, real3 wo, real3 n) {
    if (dot(wo, n) <= 0) return 0;
    const real pd = glossy_diffuse_probability(kd, ks);
    const real3 r = wi - REAL(2.0) * dot(wi, n) * n;
    const real c = phong_lobe_cos(wo, r);
    const real lobe = c > 0 ? (exponent + REAL(1.0)) / (REAL(2.0) * ST_PI) * pow(c, exponent) : REAL(0.0);
    return pd * dot(wo, n) / ST_PI + (REAL(1.0) - pd) * lobe;
}

/* Samples wo; returns f cos / pdf per lane (zero when the direction falls below the surface). */
inline lanes_t glossy_sample(lanes_t kd, real ks, real exponent, real3 wi, real3 n, real u0, real u1, real u2,
                             real3* wo) {
    const real pd = glossy_diffuse_probability(kd, ks);
    const real3 r = wi - REAL(2.0) * dot(wi, n) * n;
    *wo = u0 < pd ? sample_cosine_about(n, u1, u2) : sample_phong_lobe(r, exponent, u1, u2);
    const real cos_o = dot(*wo, n);
    if (cos_o <= 0) return (lanes_t)(0);
    const real pdf = glossy_pdf(kd, ks, exponent, wi, *wo, n);
    if (!(pdf > 0)) return (lanes_t)(0);
    return glossy_f(kd, ks, exponent, wi, *wo, n) * (cos_o / pdf);
}

#endif
