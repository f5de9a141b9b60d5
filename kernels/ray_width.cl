/* The second generic axis beside the wavelength lanes: the ray width. A kernel traces rays one at a
 * time (width 1: a branch whose 16 wavelength lanes share one ray) and, in dispersive scenes, 16 at
 * a time (width 16: a packet, lane l of every vector belonging to ray l, which carries wavelength
 * lane l alone). Geometry and the interactions along a ray are written once, in kernels/width/,
 * over the names this file and width/define.cl give, and compiled for each width:
 *
 *   #define ST_RAY_WIDTH 1       (then 16)
 *   #include "width/define.cl"   the width's types (rreal_t, rint_t, rmask_t, rvec3_t) and operations
 *   #include "width/<layer>.cl"  the layer's one definition; W(name) names it for the width
 *   #include "width/undef.cl"
 *
 * At width 1 the operations are the built-ins on real and real3, so the one-ray code compiles as
 * before the packets existed; at width 16 they are the lanes3 functions below. A packet's
 * wavelength weight is a lanes_t like a branch's: lane l is ray l's own wavelength. */
#ifndef SPECTRACE_RAY_WIDTH_CL
#define SPECTRACE_RAY_WIDTH_CL

#include "common.cl"

/* ST_PACKETS (the host's flag table, Features::packets): the lanes of a dispersive split go on as
 * a packet; a one-lane build has nothing to split, and the hero baseline keeps one lane instead.
 * The probes build both widths to compare them. */
#if defined(ST_PACKETS) && (ST_LANE_WIDTH != 16 || !defined(ST_HAS_DISPERSION) || defined(ST_DISPERSION_HERO))
#error "ST_PACKETS needs 16 lanes and dispersion, and no hero baseline"
#endif
#if ST_LANE_WIDTH == 16 && (defined(ST_PACKETS) || defined(ST_PROBES))
#define ST_WIDTH_16 /* the width-16 forms are compiled */
#endif

/* Lane l of a vector, and writing it (private memory: a cast, not a switch). */
inline real lane_of(lanes_t v, uint l) { return ((const real*)&v)[l]; }

/* Bit i set where lane i of m is. */
inline uint bits8(mask8_t m) {
    const mask8_t b = m & (mask8_t)(1, 2, 4, 8, 16, 32, 64, 128);
    return (uint)(b.s0 | b.s1 | b.s2 | b.s3 | b.s4 | b.s5 | b.s6 | b.s7);
}

/* Lanes 0 to count - 1. */
inline mask8_t first_lanes8(uint count) { return (mask8_t)(0, 1, 2, 3, 4, 5, 6, 7) < (mask8_t)((int)count); }

/* The lane of the nearest positive distance in t (the first of equals), or -1. */
inline int nearest_lane8(real8 t) {
    uint bits = bits8(t > 0);
    if (bits == 0) return -1;
    const real* ts = (const real*)&t;
    uint k = 31u - clz(bits & (0u - bits));
    for (bits &= bits - 1u; bits != 0; bits &= bits - 1u) {
        const uint j = 31u - clz(bits & (0u - bits));
        if (ts[j] < ts[k]) k = j;
    }
    return (int)k;
}

#if ST_LANE_WIDTH == 16
inline void set_lane(lanes_t* v, uint l, real x) { ((real*)v)[l] = x; }
inline void set_lint(lint_t* v, uint l, int x) { ((int*)v)[l] = x; }
inline int lint_of(lint_t v, uint l) { return ((const int*)&v)[l]; }
inline bool mask_of(lmask_t m, uint l) { return lint_of(ST_IMASK(m), l) != 0; }

/* A vector of 16 three-vectors, one per lane. */
typedef struct {
    lanes_t x, y, z;
} lanes3;

inline lanes3 make3(lanes_t x, lanes_t y, lanes_t z) {
    lanes3 r = {x, y, z};
    return r;
}
inline lanes3 lanes3_of(real3 v) { return make3((lanes_t)(v.x), (lanes_t)(v.y), (lanes_t)(v.z)); }
inline lanes3 add3(lanes3 a, lanes3 b) { return make3(a.x + b.x, a.y + b.y, a.z + b.z); }
inline lanes3 sub3(lanes3 a, lanes3 b) { return make3(a.x - b.x, a.y - b.y, a.z - b.z); }
inline lanes3 scale3(lanes3 a, lanes_t s) { return make3(a.x * s, a.y * s, a.z * s); }
inline lanes3 neg3(lanes3 a) { return make3(-a.x, -a.y, -a.z); }
inline lanes_t dot3(lanes3 a, lanes3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline lanes_t dot3r(lanes3 a, real3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline lanes3 normalize3(lanes3 a) { return scale3(a, rsqrt(dot3(a, a))); }
inline lanes3 select3(lanes3 a, lanes3 b, lmask_t m) { return make3(select(a.x, b.x, m), select(a.y, b.y, m), select(a.z, b.z, m)); }
inline real3 lane3_of(lanes3 v, uint l) { return (real3)(lane_of(v.x, l), lane_of(v.y, l), lane_of(v.z, l)); }
inline void set_lane3(lanes3* v, uint l, real3 x) {
    set_lane(&v->x, l, x.x);
    set_lane(&v->y, l, x.y);
    set_lane(&v->z, l, x.z);
}

/* The lanes set in m as the bits of an integer (bit l: lane l), to visit only those lanes:
 *   for (uint bits = lane_bits(m); bits;) { const uint l = next_lane(&bits); ... } */
inline uint lane_bits(lmask_t m) {
    const lint_t b = ST_IMASK(m) & (lint_t)(1, 2, 4, 8, 16, 32, 64, 128, 256, 512, 1024, 2048, 4096, 8192, 16384, 32768);
    const int8 h = b.lo | b.hi;
    const int4 q = h.lo | h.hi;
    const int2 d = q.lo | q.hi;
    return (uint)(d.x | d.y);
}
inline uint next_lane(uint* bits) {
    const uint l = 31u - clz(*bits & (0u - *bits));
    *bits &= *bits - 1u;
    return l;
}
inline uint popcount_lanes(lmask_t m) { return popcount(lane_bits(m)); }

/* Lane l of row rows[l] of the spectrum table at lane group `group`, for the lanes in mask (0
 * elsewhere): each ray of a packet reads its own wavelength of its own row. */
inline lanes_t spectrum_gather(__global const float* spectra, uint lanes, lint_t rows, uint group, lmask_t mask) {
    lanes_t v = (lanes_t)(0);
    for (uint bits = lane_bits(mask); bits;) {
        const uint l = next_lane(&bits);
        set_lane(&v, l, (real)spectra[(size_t)lint_of(rows, l) * lanes + (size_t)group * ST_LANE_WIDTH + l]);
    }
    return v;
}
#endif

#endif
