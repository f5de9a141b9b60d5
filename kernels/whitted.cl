/* The whitted integrator: deterministic given its seed. One work-item traces one camera sample of
 * one pixel for one lane group (16 wavelengths), follows mirror reflections up to max_depth, shades
 * the first non-mirror hit locally (Phong or Lambert with shadow rays) and adds the result to the
 * pixel's accumulator. Work-item id = pixel * lane_groups + group, so no two work-items write the
 * same memory and repeated renders are bit-identical. */
#include "shading.cl"

__kernel void render_whitted(__constant const StFrame* frame, __global const StShape* shapes,
                             __global const StMaterial* materials, __global const StPointLight* lights,
                             __global const float* spectra, __global float* accum,
                             __global StCounters* counters, const uint sample_index, const float2 subpixel) {
    const uint id = get_global_id(0);
    const uint groups = ST_LANE_GROUPS; /* a compile-time constant: the divisions below become cheap */
    const uint pixel = id / groups;
    const uint group = id % groups;
    if (pixel >= frame->width * frame->height) return;
    const uint lanes = groups * ST_LANES_PER_GROUP;
    const uint px = pixel % frame->width, py = pixel / frame->width;

    /* Sub-pixel position: the pass's multi-jittered position (shared by all pixels, see
     * host/render/subpixel_schedule.h) plus this pixel's random toroidal shift for this half. */
    const uint half_index = sample_index & 1u; /* "half" is an OpenCL type name */
    const uint pattern = hash_combine(hash_combine(hash_u32(pixel), frame->seed), half_index);
    const real2 shifted = (real2)((real)subpixel.x + u32_to_unit(hash_u32(pattern ^ 0x2545f491u)),
                                  (real)subpixel.y + u32_to_unit(hash_u32(pattern ^ 0x9e3779b9u)));
    const real2 jitter = shifted - floor(shifted);
    const real s = ((real)px + jitter.x) / (real)frame->width;
    const real t = ((real)py + jitter.y) / (real)frame->height;
    Ray ray;
    ray.origin = load_real3c(frame->origin);
    ray.direction = normalize(load_real3c(frame->top_left) + s * load_real3c(frame->horizontal) +
                              t * load_real3c(frame->vertical));

    real16 throughput = (real16)(1);
    real16 radiance = (real16)(0);
    uint rays = 0;
    for (uint depth = 0;; ++depth) {
        ++rays;
        const Hit hit = intersect_scene(shapes, frame->shape_count, &ray, INFINITY);
        if (hit.shape < 0) {
#ifdef ST_HAS_BACKGROUND
            if (frame->background_spectrum != ST_NO_SPECTRUM)
                radiance += throughput * spectrum_lanes(spectra, lanes, frame->background_spectrum, group);
#endif
            break;
        }
        __global const StShape* shape = shapes + hit.shape;
        __global const StMaterial* mat = materials + shape->material;
        const real3 p = ray.origin + hit.t * ray.direction;
        real3 n = shape_normal(shape, p);
        if (dot(n, ray.direction) > 0) n = -n; /* two-sided: face the incoming ray */
        const real3 v = -ray.direction;
#ifdef ST_HAS_MIRROR
        if (mat->kind == ST_MATERIAL_MIRROR) {
            if (depth >= frame->max_depth) break;
            throughput *= spectrum_lanes(spectra, lanes, mat->spectrum_a, group);
            ray.origin = offset_ray_origin(p, n);
            ray.direction = normalize(ray.direction - REAL(2.0) * dot(ray.direction, n) * n);
            continue;
        }
#endif
        radiance += throughput * shade_local(frame, shapes, mat, lights, spectra, lanes, group, p, n, v, &rays);
        break;
    }

    /* NaN or Inf must never reach the image: count each bad lane (a bug to report) and drop it. */
    const uint nonfinite = drop_nonfinite(&radiance);
    __global float* dst = accum + (size_t)pixel * lanes + (size_t)group * ST_LANES_PER_GROUP;
    vstore16(vload16(0, dst) + convert_float16(radiance), 0, dst);
    counters[id].rays += rays;
    counters[id].nonfinite += nonfinite;
}

#include "resolve.cl"
