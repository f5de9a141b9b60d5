/* What every integrator does per work-item: find its pixel and lane group, generate the camera
 * ray of its sample, and add its radiance to the pixel's accumulator. */
#ifndef SPECTRACE_CAMERA_CL
#define SPECTRACE_CAMERA_CL

#include "geometry.cl"

typedef struct {
    uint pixel, group, lanes;
    bool active; /* false for the padding work-items past the last pixel */
} WorkItem;

/* Work-item id = pixel * lane_groups + group, so no two work-items write the same memory. */
inline WorkItem work_item(__constant const StFrame* frame) {
    WorkItem w;
    const uint id = get_global_id(0);
    const uint groups = ST_LANE_GROUPS; /* a compile-time constant: the divisions below become cheap */
    w.pixel = id / groups;
    w.group = id % groups;
    w.lanes = groups * ST_LANE_WIDTH;
    w.active = w.pixel < frame->width * frame->height;
    return w;
}

/* The per-pixel, per-half random pattern; the two halves of the samples are independent. */
inline uint pixel_pattern(__constant const StFrame* frame, uint pixel, uint sample_index) {
    return hash_combine(hash_combine(hash_u32(pixel), frame->seed), sample_index & 1u);
}

/* The camera ray of a sample: the pass's multi-jittered sub-pixel position (shared by all pixels,
 * see host/render/subpixel_schedule.h) plus this pixel's random toroidal shift for this half. */
inline Ray camera_ray(__constant const StFrame* frame, uint pixel, uint sample_index, float2 subpixel) {
    const uint px = pixel % frame->width, py = pixel / frame->width;
    const uint pattern = pixel_pattern(frame, pixel, sample_index);
    const real2 shifted = (real2)((real)subpixel.x + u32_to_unit(hash_u32(pattern ^ 0x2545f491u)),
                                  (real)subpixel.y + u32_to_unit(hash_u32(pattern ^ 0x9e3779b9u)));
    const real2 jitter = shifted - floor(shifted);
    const real s = ((real)px + jitter.x) / (real)frame->width;
    const real t = ((real)py + jitter.y) / (real)frame->height;
    Ray ray;
    ray.origin = load_real3c(frame->origin);
    ray.direction = normalize(load_real3c(frame->top_left) + s * load_real3c(frame->horizontal) +
                              t * load_real3c(frame->vertical));
    return ray;
}

/* Adds a sample's radiance to its pixel; NaN or Inf must never reach the image: each bad lane is
 * counted (a bug to report) and dropped. */
inline void accumulate(const WorkItem* w, lanes_t radiance, uint rays, __global float* accum,
                       __global StCounters* counter) {
    const uint nonfinite = drop_nonfinite(&radiance);
    __global float* dst = accum + (size_t)w->pixel * w->lanes + (size_t)w->group * ST_LANE_WIDTH;
    ST_STORE_LANES(ST_LOAD_LANES(dst) + ST_FLOAT_LANES(radiance), dst);
    counter->rays += rays;
    counter->nonfinite += nonfinite;
}

#endif
