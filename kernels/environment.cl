/* An environment map (StFrame.environment_*): an equirectangular image around the scene, each texel
 * an RGB emitter upsampled on the host (host/spectral/emitter_table.h) to four floats
 * (kernels/texels.cl): the sigmoid's coefficients and a scale; its spectrum is scale x sigmoid x
 * D65 of unit luminance. The image's centre looks along
 * -z, its top is +y, u grows towards +x; the map turns about +y by StFrame.environment_rotation. */
#ifndef SPECTRACE_ENVIRONMENT_CL
#define SPECTRACE_ENVIRONMENT_CL

#include "texels.cl"

/* Next-event estimation to the map draws from a random stream of its own (kernels/width/path.cl). */
#define ST_ENVIRONMENT_STREAM 0x2f8b1d6du

/* The map's (u, v) in [0, 1]^2 of direction d: d turned back into the map's own frame. */
inline real2 environment_uv(__constant const StFrame* f, real3 d) {
    const real c = (real)f->environment_rotation[0], s = (real)f->environment_rotation[1];
    const real x = c * d.x - s * d.z, z = s * d.x + c * d.z;
    return equirectangular_uv(x, -z, d.y);
}

/* The four texels around the map's (u, v) (u wraps, v is held at the poles). */
inline TexelTaps environment_taps_at(__constant const StFrame* f, real2 uv) {
    return bilinear_taps(uv.x * (real)f->environment_width, uv.y * (real)f->environment_height, f->environment_width,
                         f->environment_height, false);
}

/* The same around direction d. */
inline TexelTaps environment_taps(__constant const StFrame* f, real3 d) { return environment_taps_at(f, environment_uv(f, d)); }

/* The texel of (u, v) in [0, 1)^2 (nearest, for densities), and the map's frame turned to the world's. */
inline uint environment_texel(__constant const StFrame* f, real u, real v) {
    const uint x = min((uint)(u * (real)f->environment_width), f->environment_width - 1u);
    const uint y = min((uint)(v * (real)f->environment_height), f->environment_height - 1u);
    return y * f->environment_width + x;
}

/* The density over the unit square of (u, v) that environment_sample draws texel t with: its row's
 * step of the rows' CDF times its step of the row's CDF, times the texels. */
inline real environment_texel_density(__constant const StFrame* f, __global const float* env, uint t) {
    const uint w = f->environment_width, h = f->environment_height, y = t / w, x = t % w;
    __global const float* rows = env + ST_ENVIRONMENT_ROW_CDF(w, h);
    __global const float* cdf = env + ST_ENVIRONMENT_TEXEL_CDF(w, h) + (size_t)y * (w + 1u);
    return (real)(rows[y + 1] - rows[y]) * (real)(cdf[x + 1] - cdf[x]) * (real)w * (real)h;
}

/* The largest index i < n with cdf[i] <= u (cdf[0] = 0 <= u < 1 = cdf[n]). */
inline uint environment_search(__global const float* cdf, uint n, real u) {
    uint lo = 0, hi = n;
    while (hi - lo > 1) {
        const uint mid = (lo + hi) / 2;
        if ((real)cdf[mid] <= u) lo = mid;
        else hi = mid;
    }
    return lo;
}

/* A direction drawn by the map's importance (rows by their share, a texel in the row by its
 * share, uniformly inside the texel), with its density per solid angle (*pdf; 0 at the poles). */
inline real3 environment_sample(__constant const StFrame* f, __global const float* env, real u1, real u2, real* pdf) {
    const uint w = f->environment_width, h = f->environment_height;
    __global const float* rows = env + ST_ENVIRONMENT_ROW_CDF(w, h);
    const uint y = environment_search(rows, h, u1);
    __global const float* cdf = env + ST_ENVIRONMENT_TEXEL_CDF(w, h) + (size_t)y * (w + 1u);
    const uint x = environment_search(cdf, w, u2);
    const real dy = (real)(rows[y + 1] - rows[y]), dx = (real)(cdf[x + 1] - cdf[x]);
    const real v = ((real)y + clamp((u1 - (real)rows[y]) / dy, REAL(0.0), REAL(1.0))) / (real)h;
    const real u = ((real)x + clamp((u2 - (real)cdf[x]) / dx, REAL(0.0), REAL(1.0))) / (real)w;
    /* theta = pi v, phi = 2 pi (u - 1/2) */
    const real sin_theta = sinpi(v), phi_turn = u - REAL(0.5);
    const real xm = sin_theta * sin_turn(phi_turn), zm = -sin_theta * cos_turn(phi_turn);
    const real c = (real)f->environment_rotation[0], s = (real)f->environment_rotation[1];
    *pdf = sin_theta > 0 ? dy * dx * (real)w * (real)h / (REAL(2.0) * ST_PI * ST_PI * sin_theta) : REAL(0.0);
    return (real3)(c * xm + s * zm, cospi(v), -s * xm + c * zm);
}

/* The density per solid angle with which environment_sample draws direction d, at the map's (u, v) of d. */
inline real environment_pdf_at(__constant const StFrame* f, __global const float* env, real2 uv, real3 d) {
    const real sin_theta = sqrt(fmax(REAL(0.0), REAL(1.0) - d.y * d.y));
    if (!(sin_theta > 0)) return REAL(0.0);
    return environment_texel_density(f, env, environment_texel(f, uv.x, uv.y)) / (REAL(2.0) * ST_PI * ST_PI * sin_theta);
}

/* The same for direction d. */
inline real environment_pdf(__constant const StFrame* f, __global const float* env, real3 d) {
    return environment_pdf_at(f, env, environment_uv(f, d), d);
}

#endif
