/* Images of upsampled texels (environment maps, kernels/environment.cl; image textures,
 * kernels/texture.cl): 4 floats a texel, the coefficients c0, c1, c2 of sigmoid(c0 t^2 + c1 t + c2)
 * over t = (wavelength - 360) / 470 nm (StFrame.sigmoid_t_row) and a weight. Looked up bilinearly
 * from the texel centres, rows from the top. */
#ifndef SPECTRACE_TEXELS_CL
#define SPECTRACE_TEXELS_CL

#include "common.cl"

/* The four texels around a point and their bilinear weights. */
typedef struct {
    uint texel[4];
    real weight[4];
} TexelTaps;

/* Coordinate i wrapped into [0, n). */
inline int wrap_texel(int i, int n) {
    const int m = i % n;
    return m < 0 ? m + n : m;
}

/* A whole texel coordinate f (a floor) wrapped into [0, n): in integers where f fits an int, else
 * the float's remainder first (fmod: exact, but 40x an integer remainder in PoCL). */
inline int wrap_texel_of(real f, int n) {
    return wrap_texel(fabs(f) < REAL(1.0e9) ? (int)f : (int)fmod(f, (real)n), n);
}

/* The equirectangular (u, v) in [0, 1]^2 of a unit direction whose component along the pole is
 * y: u = 1/2 + atan2(a, b) / 2 pi around it, v = acos(y) / pi from it (environment maps, sphere
 * textures). atan2pi and acospi divide by pi inside: PoCL's atan2 costs 6x atan2pi, acos 4x acospi
 * (docs/performance.md, "Built-in maths"). */
inline real2 equirectangular_uv(real a, real b, real y) {
    return (real2)(REAL(0.5) + REAL(0.5) * atan2pi(a, b), acospi(clamp(y, REAL(-1.0), REAL(1.0))));
}

/* The taps around (x, y), in texels from the image's top left corner: x wraps; y wraps
 * (textures) or is held at the top and bottom rows (maps: the poles). */
inline TexelTaps bilinear_taps(real x, real y, uint width, uint height, bool wrap_y) {
    const real px = x - REAL(0.5), py = y - REAL(0.5);
    const real fx = floor(px), fy = floor(py);
    const real ax = px - fx, ay = py - fy;
    const int w = (int)width, h = (int)height;
    const int x0 = wrap_texel_of(fx, w), x1 = wrap_texel(x0 + 1, w);
    int y0, y1;
    if (wrap_y) {
        y0 = wrap_texel_of(fy, h);
        y1 = wrap_texel(y0 + 1, h);
    } else {
        y0 = clamp((int)fy, 0, h - 1);
        y1 = clamp((int)fy + 1, 0, h - 1);
    }
    TexelTaps t;
    t.texel[0] = (uint)(y0 * w + x0);
    t.texel[1] = (uint)(y0 * w + x1);
    t.texel[2] = (uint)(y1 * w + x0);
    t.texel[3] = (uint)(y1 * w + x1);
    t.weight[0] = (REAL(1.0) - ax) * (REAL(1.0) - ay);
    t.weight[1] = ax * (REAL(1.0) - ay);
    t.weight[2] = (REAL(1.0) - ax) * ay;
    t.weight[3] = ax * ay;
    return t;
}

/* 1/2 + x / (2 sqrt(1 + x^2)), as the host's sigmoid (rgb_upsampling.h). */
inline lanes_t sigmoid_lanes(lanes_t x) { return REAL(0.5) + REAL(0.5) * x / sqrt((lanes_t)(1) + x * x); }

#endif
