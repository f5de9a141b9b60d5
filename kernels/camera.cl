/* What every integrator does per work-item: find its pixel and lane group, generate the camera
 * ray of its sample, and add its radiance to the pixel's accumulator. */
#ifndef SPECTRACE_CAMERA_CL
#define SPECTRACE_CAMERA_CL

#include "geometry.cl"

typedef struct {
    uint pixel, group, lanes;
    uint set; /* the pixel's wavelength set */
    bool active; /* false for the padding work-items past the last pixel, and for pixels that
                    adaptive sampling has stopped */
} WorkItem;

/* Work-item id = pixel * lane_groups + group, so no two work-items write the same memory. */
inline WorkItem work_item(__constant const StFrame* frame, __global const uchar* sampling) {
    WorkItem w;
    const uint id = get_global_id(0);
    const uint groups = ST_LANE_GROUPS; /* a compile-time constant: the divisions below become cheap */
    w.pixel = id / groups;
    w.group = id % groups;
    w.lanes = groups * ST_LANE_WIDTH;
    w.active = w.pixel < frame->width * frame->height && sampling[w.pixel] != 0;
    /* A set per pixel by a hash: neighbouring pixels draw their wavelengths apart. */
    w.set = hash_combine(hash_u32(w.pixel), frame->seed ^ 0x3c6ef372u) % frame->wavelength_sets;
    return w;
}

/* The work-item's wavelength set's spectrum table, and its colour weights. */
inline __global const float* set_spectra(__constant const StFrame* frame, const WorkItem* w, __global const float* spectra) {
    return spectra + (size_t)w->set * frame->spectrum_rows * w->lanes;
}
inline __global const float* set_xyz_rows(const WorkItem* w, __global const float* xyz_rows) {
    return xyz_rows + (size_t)w->set * 3 * w->lanes;
}

/* A camera sample's light per lane: its radiance, or with polarised output (--polarised) its
 * Stokes vector S0..S3 in the camera's frame (kernels/width/polarisation.cl, camera_polarisation).
 * ST_RADIANCE is its S0. */
#ifdef ST_POLARISED_OUTPUT
typedef struct {
    lanes_t s[4];
} Radiance;
#define ST_RADIANCE(r) ((r).s[0])
inline Radiance no_radiance(void) {
    Radiance r = {{(lanes_t)(0), (lanes_t)(0), (lanes_t)(0), (lanes_t)(0)}};
    return r;
}
/* acc += w x (ST_ADD_WHERE) for branch b's rays in mask, and each of S1..S3 its share: the light
 * added is unpolarised (emitters, and what a scattering vertex reflects), so the adjoint rows'
 * first components (x evaluated once: it may trace shadow rays). */
#define ST_ADD_LIGHT(acc, mask, b, w, x)                                                         \
    do {                                                                                         \
        if (m_any(mask)) {                                                                       \
            const lanes_t w_ = (w), x_ = (x);                                                    \
            ST_ADD_WHERE((acc).s[0], mask, w_, x_);                                              \
            for (int k_ = 0; k_ < 3; ++k_) ST_ADD_WHERE((acc).s[k_ + 1], mask, w_ * (b)->pol.rows[k_][0], x_); \
        }                                                                                        \
    } while (0)
#else
typedef lanes_t Radiance;
#define ST_RADIANCE(r) (r)
inline Radiance no_radiance(void) { return (lanes_t)(0); }
#define ST_ADD_LIGHT(acc, mask, b, w, x) ST_ADD_WHERE(acc, mask, w, x)
#endif

/* The per-pixel, per-batch random pattern; the batches of the samples are independent. */
inline uint pixel_pattern(__constant const StFrame* frame, uint pixel, uint sample_index) {
    return hash_combine(hash_combine(hash_u32(pixel), frame->seed), sample_index % ST_BATCHES);
}

/* The camera ray of a sample: the pass's sub-pixel position (shared by all pixels, stratified at
 * every prefix of its batch: host/render/progressive_sequence.h) plus this pixel's random
 * toroidal shift for that batch. */
inline Ray camera_ray(__constant const StFrame* frame, uint pixel, uint sample_index, float2 subpixel) {
    const uint px = pixel % frame->width, py = pixel / frame->width;
    const uint pattern = pixel_pattern(frame, pixel, sample_index);
    const real2 shifted = (real2)((real)subpixel.x + u32_to_unit(hash_u32(pattern ^ 0x2545f491u)),
                                  (real)subpixel.y + u32_to_unit(hash_u32(pattern ^ 0x9e3779b9u)));
    /* The fractional part of a sum in [0, 2): exactly shifted - floor(shifted), without floor. */
    const real2 jitter = select(shifted, shifted - (real2)(1), shifted >= (real2)(1));
    const real s = ((real)px + jitter.x) / (real)frame->width;
    const real t = ((real)py + jitter.y) / (real)frame->height;
    Ray ray;
    ray.origin = load_real3c(frame->origin);
    ray.direction = normalize(load_real3c(frame->top_left) + s * load_real3c(frame->horizontal) +
                              t * load_real3c(frame->vertical));
    return ray;
}

/* The sum of the lanes. */
inline float sum_lanes(lanes_t v) {
#if ST_LANE_WIDTH == 16
    const real8 a = v.lo + v.hi;
    const real4 b = a.lo + a.hi;
    const real2 c = b.lo + b.hi;
    return (float)(c.x + c.y);
#else
    return (float)v;
#endif
}

/* Adds v to *p, also when other work-items add to it at the same time (OpenCL 1.2 has no float
 * atomics: a compare-and-swap loop on the bits). */
inline void atomic_add_float(volatile __global float* p, float v) {
    union {
        uint u;
        float f;
    } old, sum;
    do {
        old.f = *p;
        sum.f = old.f + v;
    } while (atomic_cmpxchg((volatile __global uint*)p, old.u, sum.u) != old.u);
}

/* Adds a sample's XYZ (its lanes of this lane group, weighted by xyz_rows) to its pixel in the
 * sample's batch. The lane groups of a pixel add to the same three floats, so with more than one
 * group the additions are atomic. */
inline void add_to_batch(__constant const StFrame* frame, uint pixel, uint group, uint lanes, uint sample_index,
                         lanes_t radiance, __global float* batches, __global const float* xyz_rows) {
    float xyz[3];
    for (uint c = 0; c < 3; ++c)
        xyz[c] = sum_lanes(radiance * convert_lanes(ST_LOAD_LANES(xyz_rows + (size_t)c * lanes + (size_t)group * ST_LANE_WIDTH)));
    __global float* dst = batches + ((size_t)(sample_index % ST_BATCHES) * frame->width * frame->height + pixel) * 3;
    for (uint c = 0; c < 3; ++c) {
        if (xyz[c] == 0) continue;
#if ST_LANE_GROUPS == 1
        dst[c] += xyz[c];
#else
        atomic_add_float(dst + c, xyz[c]);
#endif
    }
}

/* Adds a sample's radiance to its pixel (and its XYZ to its batch); NaN or Inf must never reach
 * the image: each bad lane is counted (a bug to report) and dropped. With polarised output the
 * accumulator holds S0 and then S1, S2, S3, each a plane of pixels x lanes. */
inline void accumulate(__constant const StFrame* frame, const WorkItem* w, uint sample_index, Radiance radiance, uint rays,
                       __global float* accum, __global float* batches, __global const float* xyz_rows,
                       __global StCounters* counter) {
    uint nonfinite = drop_nonfinite(&ST_RADIANCE(radiance));
    __global float* dst = accum + (size_t)w->pixel * w->lanes + (size_t)w->group * ST_LANE_WIDTH;
    ST_STORE_LANES(ST_LOAD_LANES(dst) + ST_FLOAT_LANES(ST_RADIANCE(radiance)), dst);
#ifdef ST_POLARISED_OUTPUT
    const size_t plane = (size_t)frame->width * frame->height * w->lanes;
    for (uint k = 1; k < 4; ++k) {
        nonfinite += drop_nonfinite(&radiance.s[k]);
        __global float* sk = dst + k * plane;
        ST_STORE_LANES(ST_LOAD_LANES(sk) + ST_FLOAT_LANES(radiance.s[k]), sk);
    }
#endif
    add_to_batch(frame, w->pixel, w->group, w->lanes, sample_index, ST_RADIANCE(radiance), batches, set_xyz_rows(w, xyz_rows));
    counter->rays += rays;
    counter->nonfinite += nonfinite;
}

#endif
