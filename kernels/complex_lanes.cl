/* Complex numbers per wavelength lane, for interfaces whose amplitudes carry a phase (thin films,
 * kernels/optics.cl). Only what the film needs. */
#ifndef SPECTRACE_COMPLEX_LANES_CL
#define SPECTRACE_COMPLEX_LANES_CL

#include "common.cl"

typedef struct {
    lanes_t re, im;
} clanes_t;

inline clanes_t c_make(lanes_t re, lanes_t im) {
    clanes_t z = {re, im};
    return z;
}
inline clanes_t c_add(clanes_t a, clanes_t b) { return c_make(a.re + b.re, a.im + b.im); }
inline clanes_t c_sub(clanes_t a, clanes_t b) { return c_make(a.re - b.re, a.im - b.im); }
inline clanes_t c_mul(clanes_t a, clanes_t b) { return c_make(a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re); }
inline clanes_t c_scale(clanes_t a, lanes_t s) { return c_make(a.re * s, a.im * s); }
inline lanes_t c_norm(clanes_t a) { return a.re * a.re + a.im * a.im; } /* |a|^2 */

/* a / b; 0 / 0 (a degenerate interface met at grazing incidence) gives 0, not NaN. */
inline clanes_t c_div(clanes_t a, clanes_t b) {
    const lanes_t d = fmax(c_norm(b), (lanes_t)(REAL(1e-30)));
    return c_make((a.re * b.re + a.im * b.im) / d, (a.im * b.re - a.re * b.im) / d);
}

/* The principal square root (real part >= 0, imaginary part of the sign of z's): for a negative
 * real z it is +i sqrt(-z), the root whose wave decays. Each part from whichever of (|z| +- re)/2
 * has no cancellation. */
inline clanes_t c_sqrt(clanes_t z) {
    const lanes_t m = hypot(z.re, z.im);
    const lanes_t big = sqrt(REAL(0.5) * (m + fabs(z.re)));
    const lanes_t small = select(REAL(0.5) * fabs(z.im) / big, (lanes_t)(0), big == (lanes_t)(0));
    const lmask_t positive = z.re >= (lanes_t)(0);
    const lanes_t re = select(small, big, positive);
    const lanes_t im = copysign(select(big, small, positive), z.im);
    return c_make(re, im);
}

/* e^(i z). */
inline clanes_t c_exp_i(clanes_t z) {
    const lanes_t decay = exp(-z.im);
    lanes_t c;
    const lanes_t s = sincos(z.re, &c);
    return c_make(decay * c, decay * s);
}

#endif
