/* Scalar and vector types, sampling and hashing shared by every kernel.
 * ST_FP64 builds the whole kernel in double precision for reference checks; buffers stay float. */
#ifndef SPECTRACE_COMMON_CL
#define SPECTRACE_COMMON_CL

#include "shared/layout.h"
#include "materials.cl"

/* Wavelength lanes per lane group: 16 (one float16), or 1 (scalar, to measure what the lanes cost). */
#ifndef ST_LANE_WIDTH
#define ST_LANE_WIDTH 16
#endif
#if ST_LANE_WIDTH != 16 && ST_LANE_WIDTH != 1
#error "ST_LANE_WIDTH must be 16 or 1"
#endif
#if ST_LANE_WIDTH == 1 && defined(ST_FP64)
#error "the 1-lane build is float32 only"
#endif

#ifdef ST_FP64
#pragma OPENCL EXTENSION cl_khr_fp64 : enable
typedef double real;
typedef double2 real2;
typedef double4 real4;
typedef double8 real8;
typedef double3 real3;
typedef double16 lanes_t;
typedef long16 lmask_t; /* what relational built-ins return for lanes_t */
typedef long8 mask8_t;  /* ... and for real8 */
#define convert_lanes convert_double16
#define load_real8(p) convert_double8(vload8(0, p))
#define REAL(x) ((double)(x))
#else
typedef float real;
typedef float2 real2;
typedef float4 real4;
typedef float8 real8;
typedef float3 real3;
typedef int8 mask8_t;
#define load_real8(p) vload8(0, p)
#if ST_LANE_WIDTH == 16
typedef float16 lanes_t;
typedef int16 lmask_t;
#define convert_lanes convert_float16
#else
typedef float lanes_t;
typedef int lmask_t;
#define convert_lanes convert_float
#endif
#define REAL(x) ((float)(x))
#endif

#define ST_PI REAL(3.14159265358979323846)

/* sin and cos of the angle 2 pi u, for a fraction of a turn u (a sampled azimuth). sinpi and
 * cospi reduce their argument exactly by dropping whole turns; sin(2 pi u) rounds 2 pi u first and
 * then pays a full argument reduction: in PoCL, sincos costs 3.4x (float16: 3.1x) the pair
 * (spectrace_bench's maths_ rows; docs/performance.md, "Built-in maths"). Any real or vector type. */
#define sin_turn(u) sinpi(REAL(2.0) * (u))
#define cos_turn(u) cospi(REAL(2.0) * (u))

/* x^e for x > 0 (callers take x <= 0 apart): exp2(e log2 x), as Mitsuba's dr::pow. PoCL's pow and
 * powr evaluate in extended precision at 6.9x (float16: 4.5x) the cost. The relative error is about
 * |e log2 x| * 3e-7 (3 ulp each of log2 and exp2, carried through the product): 3e-5 where the
 * result is down to 1e-30, far below any render's noise. Any real or vector type. */
#define pow_positive(x, e) exp2((e) * log2(x))

/* any() and all() of a vector mask (a comparison's result: a lane counts where its sign bit is
 * set) in one reduction. PoCL's built-ins test the lanes one at a time, a branch each (16 for a
 * packet's mask); Clang's reductions compile to one vector movemask. Other compilers keep the
 * built-ins. Vectors only: a scalar comparison gives 1, which any() would not count. */
#ifdef __has_builtin
#if __has_builtin(__builtin_reduce_or) && __has_builtin(__builtin_reduce_and)
#define ST_VECTOR_REDUCTIONS
#endif
#endif
#ifdef ST_VECTOR_REDUCTIONS
#define any_set(m) (__builtin_reduce_or(m) < 0)
#define all_set(m) (__builtin_reduce_and(m) < 0)
#else
#define any_set(m) any(m)
#define all_set(m) all(m)
#endif

/* Integer lanes (indices per ray of a packet, kernels/packet.cl). Masks from comparisons of
 * lanes_t are lmask_t (long16 in the fp64 build), those of int16 are int16: these convert. */
typedef int16 lint_t;
#ifdef ST_FP64
#define ST_LMASK(m) convert_long16(m)
#define ST_IMASK(m) convert_int16(m)
#else
#define ST_LMASK(m) (m)
#define ST_IMASK(m) (m)
#endif

inline real3 load_real3(__global const float* p) { return (real3)(p[0], p[1], p[2]); }
inline real3 load_real3c(__constant const float* p) { return (real3)(p[0], p[1], p[2]); }

#if ST_LANE_WIDTH == 16
/* Aligned whole-vector access: every lane group starts at a multiple of 16 floats (64 bytes) of a
 * buffer, and OpenCL buffers are at least that aligned; vload16 would assume nothing. */
#define ST_LOAD_LANES(p) (*(__global const float16*)(p))
#define ST_STORE_LANES(v, p) (*(__global float16*)(p) = (v))
#define ST_FLOAT_LANES(v) convert_float16(v) /* to the float buffers' precision */
#else
#define ST_LOAD_LANES(p) (*(p))
#define ST_STORE_LANES(v, p) (*(p) = (v))
#define ST_FLOAT_LANES(v) ((float)(v))
#endif

/* Row `row` of the per-pass spectrum table, lane group `group`. */
inline lanes_t spectrum_lanes(__global const float* spectra, uint lanes, uint row, uint group) {
    return convert_lanes(ST_LOAD_LANES(spectra + (size_t)row * lanes + (size_t)group * ST_LANE_WIDTH));
}

#if ST_LANE_WIDTH == 16
/* The largest lane. */
inline real max_lane(lanes_t v) {
    const real8 a = fmax(v.lo, v.hi);
    const real4 b = fmax(a.lo, a.hi);
    const real2 c = fmax(b.lo, b.hi);
    return fmax(c.x, c.y);
}

/* The mean of the lanes. */
inline real mean_lane(lanes_t v) {
    const real8 a = v.lo + v.hi;
    const real4 b = a.lo + a.hi;
    const real2 c = b.lo + b.hi;
    return (c.x + c.y) * REAL(0.0625);
}

/* All ones in lane l, zero elsewhere (a select() mask). */
inline lmask_t lane_mask(uint l) {
    const int16 idx = (int16)(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
#ifdef ST_FP64
    return convert_long16(idx == (int)l);
#else
    return idx == (int)l;
#endif
}

/* Zeroes every NaN or Inf lane of v and returns how many there were. */
inline uint drop_nonfinite(lanes_t* v) {
    const lmask_t bad = isnan(*v) | isinf(*v);
    if (!any_set(bad)) return 0;
    const int16 b = convert_int16(bad); /* -1 where bad */
    const int8 h = b.lo + b.hi;
    const int4 q = h.lo + h.hi;
    const int2 d = q.lo + q.hi;
    *v = select(*v, (lanes_t)(0), bad);
    return (uint)(-(d.x + d.y));
}
#else
inline real max_lane(lanes_t v) { return v; }
inline real mean_lane(lanes_t v) { return v; }
inline lmask_t lane_mask(uint l) { return l == 0 ? -1 : 0; }
inline uint drop_nonfinite(lanes_t* v) {
    if (isfinite(*v)) return 0;
    *v = 0;
    return 1;
}
#endif

/* ---- hashing: counter-based, so every value depends only on (pixel, sample, dimension, seed) ---- */

/* "lowbias32" integer hash (Chris Wellons, hash-prospector), and a combination of two values;
 * written once for uint and for uint16 (one hash per lane of a packet, kernels/packet.cl). */
#define ST_LOWBIAS32(x) \
    x ^= x >> 16;       \
    x *= 0x7feb352du;   \
    x ^= x >> 15;       \
    x *= 0x846ca68bu;   \
    x ^= x >> 16;       \
    return x
#define ST_HASH_COMBINE(hash, a, b) return hash(a ^ (b + 0x9e3779b9u + (a << 6) + (a >> 2)))

inline uint hash_u32(uint x) { ST_LOWBIAS32(x); }
inline uint hash_combine(uint a, uint b) { ST_HASH_COMBINE(hash_u32, a, b); }
inline uint16 hash_u32_lanes(uint16 x) { ST_LOWBIAS32(x); }
inline uint16 hash_combine_lanes(uint16 a, uint16 b) { ST_HASH_COMBINE(hash_u32_lanes, a, b); }

/* A uniform float in [0, 1) from 24 random bits. */
inline real u32_to_unit(uint x) { return (real)(x >> 8) * REAL(5.9604644775390625e-8); }

#endif
