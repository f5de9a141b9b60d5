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

/* The checkerboard's cell parity at p: cells of size 1/inv_size, counted from half a cell off the
 * surface along n so that a board lying on a cell boundary does not flicker between cells. */
inline bool checker_odd(real3 p, real3 n, real inv_size) {
    const real3 q = floor(p * inv_size + REAL(0.5) * n);
    return (((int)q.x + (int)q.y + (int)q.z) & 1) != 0;
}

typedef struct {
    lanes_t reflect;  /* rho */
    lanes_t transmit; /* tau_d */
    lanes_t specular_transmittance; /* tau_s */
    real lobe;        /* ks */
    real exponent;
    bool retro;       /* the lobe's axis points back along the arriving ray */
    /* The choice probabilities of sampling (they sum to 1 unless nothing scatters). */
    real p_reflect, p_transmit, p_specular_transmittance, p_lobe;
} Scatter;

/* Sets the choice probabilities from the parts' weights. */
inline void scatter_choose_by_weight(Scatter* s) {
    const real r = max_lane(s->reflect), t = max_lane(s->transmit), p = max_lane(s->specular_transmittance), l = s->lobe;
    const real sum = r + t + p + l;
    const real inv = sum > 0 ? REAL(1.0) / sum : REAL(0.0);
    s->p_reflect = r * inv;
    s->p_transmit = t * inv;
    s->p_specular_transmittance = p * inv;
    s->p_lobe = l * inv;
}

/* The material kinds that scatter through this model (phong is the lecture's whitted model;
 * mirror and dielectric are purely specular; emissive absorbs). */
inline bool scatters(uint kind) {
    return kind == ST_MATERIAL_LAMBERT || kind == ST_MATERIAL_CHECKER || kind == ST_MATERIAL_GLOSSY ||
           kind == ST_MATERIAL_RETROREFLECTIVE || kind == ST_MATERIAL_THIN_SHEET;
}

/* The scattering of material mat at point p (geometric normal nf on the arriving side). */
inline Scatter material_scatter(const SceneRefs* sc, __global const StMaterial* mat, real3 p, real3 nf, uint group) {
    Scatter s;
    uint row = reflectance_row(mat);
#ifdef ST_HAS_CHECKER
    if (mat->kind == ST_MATERIAL_CHECKER && checker_odd(p, nf, (real)checker_inv_size(mat))) row = checker_odd_row(mat);
#endif
    s.reflect = spectrum_lanes(sc->spectra, sc->lanes, row, group);
    s.transmit = (lanes_t)(0);
    s.specular_transmittance = (lanes_t)(0);
    s.lobe = 0;
    s.exponent = 1;
    s.retro = false;
#ifdef ST_HAS_LOBE
    if (mat->kind == ST_MATERIAL_GLOSSY || mat->kind == ST_MATERIAL_RETROREFLECTIVE) {
        s.lobe = (real)lobe_weight(mat);
        s.exponent = (real)lobe_exponent(mat);
        s.retro = mat->kind == ST_MATERIAL_RETROREFLECTIVE;
    }
#endif
#ifdef ST_HAS_THIN_SHEET
    if (mat->kind == ST_MATERIAL_THIN_SHEET) {
        s.transmit = spectrum_lanes(sc->spectra, sc->lanes, sheet_diffuse_transmittance_row(mat), group);
        if (has_specular_transmission(mat))
            s.specular_transmittance = spectrum_lanes(sc->spectra, sc->lanes, sheet_specular_transmittance_row(mat), group);
    }
#endif
    scatter_choose_by_weight(&s);
    return s;
}

/* Whether any light reaches the far side diffusely (lights behind the surface matter). */
inline bool scatter_transmits(const Scatter* s) { return s->p_transmit > 0; }

#ifdef ST_HAS_LOBE
inline real3 lobe_axis(const Scatter* s, real3 wi, real3 n) {
    return s->retro ? -wi : wi - REAL(2.0) * dot(wi, n) * n;
}

/* cos^n(alpha) of the lobe towards wo (0 outside the lobe's hemisphere). */
inline real lobe_cos_n(const Scatter* s, real3 wi, real3 wo, real3 n) {
    const real c = dot(wo, lobe_axis(s, wi, n));
    return c > 0 ? pow(c, s->exponent) : REAL(0.0);
}
#endif

/* Shading normals: a surface scatters only what arrives from above its shading normal n (n lies
 * on the arriving side of the geometric normal, so this always holds where they are the same).
 * Where a mesh's interpolated normal leans away from the arriving ray nothing scatters, in both
 * directions of transport alike: camera paths (wi from the viewer) and particles (wi from the
 * light) see one BSDF, f(wi, wo) = 0 unless both directions lie above n (or wo below it, through
 * a transmitting sheet). */
inline bool arrives_above(real3 wi, real3 n) { return !(dot(wi, n) > 0); }

/* f(wi -> wo) of the non-delta parts, per lane (the cosine is not included). */
inline lanes_t scatter_f(const Scatter* s, real3 wi, real3 wo, real3 n) {
    if (!arrives_above(wi, n)) return (lanes_t)(0);
    const real c = dot(wo, n);
    if (c < 0) return s->transmit / ST_PI;
    if (!(c > 0)) return (lanes_t)(0);
    lanes_t f = s->reflect / ST_PI;
#ifdef ST_HAS_LOBE
    if (s->lobe > 0) f += s->lobe * (s->exponent + REAL(2.0)) / (REAL(2.0) * ST_PI) * lobe_cos_n(s, wi, wo, n);
#endif
    return f;
}

/* The solid-angle density with which scatter_sample picks the non-delta direction wo. Lobe samples
 * below the surface are discarded (weight 0), so the lobe counts only above it. */
inline real scatter_pdf(const Scatter* s, real3 wi, real3 wo, real3 n) {
    const real c = dot(wo, n);
    if (c < 0) return s->p_transmit * (-c) / ST_PI;
    if (!(c > 0)) return 0;
    real pdf = s->p_reflect * c / ST_PI;
#ifdef ST_HAS_LOBE
    if (s->p_lobe > 0) pdf += s->p_lobe * (s->exponent + REAL(1.0)) / (REAL(2.0) * ST_PI) * lobe_cos_n(s, wi, wo, n);
#endif
    return pdf;
}

/* Samples wo; returns f |cos| / pdf per lane (tau_s / p_specular_transmittance for the delta part, with *delta set),
 * zero when nothing scatters or a lobe sample falls below the surface. */
inline lanes_t scatter_sample(const Scatter* s, real3 wi, real3 n, real u0, real u1, real u2, real3* wo, bool* delta) {
    *delta = false;
    *wo = n;
    if (!arrives_above(wi, n)) return (lanes_t)(0);
    /* The part: 0 reflect, 1 transmit, 2 specular transmission, 3 lobe; a u0 that rounding puts above the sum of
     * the probabilities goes to the last part there is. */
    uint part = 3;
    if (u0 < s->p_reflect) part = 0;
    else if (u0 < s->p_reflect + s->p_transmit) part = 1;
    else if (u0 < s->p_reflect + s->p_transmit + s->p_specular_transmittance) part = 2;
    if (part == 3 && !(s->p_lobe > 0)) part = s->p_specular_transmittance > 0 ? 2u : s->p_transmit > 0 ? 1u : 0u;
    /* Without a lobe each diffuse part's f |cos| / pdf is its weight over its probability. */
    if (part == 0) {
        if (!(s->p_reflect > 0)) return (lanes_t)(0); /* nothing scatters */
        *wo = sample_cosine_about(n, u1, u2);
        if (!(s->p_lobe > 0)) return s->reflect / s->p_reflect;
    } else if (part == 1) {
        *wo = sample_cosine_about(-n, u1, u2);
        return s->transmit / s->p_transmit; /* the lobe has no density below the surface */
    } else if (part == 2) {
        *delta = true;
        *wo = wi;
        return s->specular_transmittance / s->p_specular_transmittance;
    } else {
#ifdef ST_HAS_LOBE
        *wo = sample_phong_lobe(lobe_axis(s, wi, n), s->exponent, u1, u2);
        if (!(dot(*wo, n) > 0)) return (lanes_t)(0);
#endif
    }
    const real pdf = scatter_pdf(s, wi, *wo, n);
    if (!(pdf > 0)) return (lanes_t)(0);
    return scatter_f(s, wi, *wo, n) * (fabs(dot(*wo, n)) / pdf);
}

#endif
