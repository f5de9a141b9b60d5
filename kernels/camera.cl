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
 * the image: each bad lane is counted (a bug to report) and dropped. */
inline void accumulate(__constant const StFrame* frame, const WorkItem* w, uint sample_index, lanes_t radiance, uint rays,
                       __global float* accum, __global float* batches, __global const float* xyz_rows,
                       __global StCounters* counter) {
    const uint nonfinite = drop_nonfinite(&radiance);
    __global float* dst = accum + (size_t)w->pixel * w->lanes + (size_t)w->group * ST_LANE_WIDTH;
    ST_STORE_LANES(ST_LOAD_LANES(dst) + ST_FLOAT_LANES(radiance), dst);
    add_to_batch(frame, w->pixel, w->group, w->lanes, sample_index, radiance, batches, set_xyz_rows(w, xyz_rows));
    counter->rays += rays;
    counter->nonfinite += nonfinite;
}

#endif
