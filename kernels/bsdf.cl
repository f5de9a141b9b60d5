/* The non-specular scattering of a surface, with sampling and densities, for every integrator.
 *
 * A surface scatters with up to four parts, each weighted per wavelength lane:
 *   reflect   rho      Lambertian reflection, f = rho/pi on the arriving side;
 *   transmit  tau_d    Lambertian transmission, f = tau_d/pi on the far side (diffuse transmission);
 *   specular_transmittance  tau_s  straight through a thin sheet (a delta; mixed transmission);
 *   lobe      ks       the normalised, energy-conserving modified Phong lobe (Lafortune and
 *                      Willems 1994), ks (n + 2)/(2 pi) cos^n(alpha), alpha measured from the
 *                      mirror direction (glossy) or from the direction back to the source (retro).
 * The host checks rho + tau_d + tau_s + ks <= 1 at every wavelength, so no lane returns more than
 * it receives; what is left is absorbed. Both lobe axes conserve energy alike: the retro axis is
 * the mirror axis turned by 180 degrees about the normal, which leaves the hemisphere's integral
 * unchanged.
 *
 * Sampling picks a part with a probability proportional to a bound on its weight (its largest lane)
 * and then a direction: cosine-weighted about the normal (reflect) or its opposite (transmit), the
 * arriving direction itself (specular transmission), or the lobe about its axis. The weight f |cos| / pdf uses the
 * mixture density of all non-delta parts, so every lane's estimate is unbiased. The lobe's
 * cos(alpha) = u^(1/(n+1)) is exp(ln u/(n+1)) and sin(alpha) is sqrt(-expm1(2 ln u/(n+1))): the
 * textbook 1 - cos^2 loses every digit in float32 once n reaches about 1e6.
 *
 * Conventions: wi is the arriving direction (towards the surface), wo leaves it; n is the shading
 * normal on the arriving side. */
#ifndef SPECTRACE_BSDF_CL
#define SPECTRACE_BSDF_CL

#include "geometry.cl"

#if defined(ST_HAS_GLOSSY) || defined(ST_HAS_RETROREFLECTIVE)
#define ST_HAS_LOBE
#endif

/* A unit vector, uniform over the sphere. */
inline real3 sample_sphere(real u1, real u2) {
    const real z = REAL(1.0) - REAL(2.0) * u1, r = sqrt(fmax(REAL(0.0), REAL(1.0) - z * z));
    return (real3)(r * cos_turn(u2), r * sin_turn(u2), z);
}

/* The material kinds that scatter through this model (phong is the lecture's whitted model;
 * mirror and dielectric are purely specular; emissive absorbs). */
inline bool scatters(uint kind) {
    return kind == ST_MATERIAL_LAMBERT || kind == ST_MATERIAL_CHECKER || kind == ST_MATERIAL_GLOSSY ||
           kind == ST_MATERIAL_RETROREFLECTIVE || kind == ST_MATERIAL_THIN_SHEET;
}

#define ST_RAY_WIDTH 1
#include "width/define.cl"
#include "width/bsdf.cl"
#include "width/undef.cl"

#ifdef ST_WIDTH_16
#define ST_RAY_WIDTH 16
#include "width/define.cl"
#include "width/bsdf.cl"
#include "width/undef.cl"
#endif

#endif
