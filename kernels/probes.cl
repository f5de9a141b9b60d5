/* Kernels that expose single device functions to the tests, so physics is checked where it runs
 * (in the kernel, in its precision), not only in a host re-implementation. Built with every
 * feature on. One work-item per probe. */
#include "shading.cl"

/* shade_local at given points: per probe, point p, viewer direction v (towards the viewer) and the
 * shape the point lies on; writes lane group 0 (16 floats) per probe. */
__kernel void probe_shade_local(__constant const StFrame* frame, __global const StShape* shapes,
                                __global const StMaterial* materials, __global const StPointLight* lights,
                                __global const float* spectra, __global const float* points,
                                __global const float* views, __global const uint* shape_ids,
                                __global float* out) {
    const uint i = get_global_id(0);
    const real3 p = load_real3(points + 4 * i);
    const real3 v = normalize(load_real3(views + 4 * i));
    __global const StShape* s = shapes + shape_ids[i];
    real3 n = shape_normal(s, p);
    if (dot(n, v) < 0) n = -n;
    uint rays = 0;
    const uint lanes = frame->lane_groups * ST_LANES_PER_GROUP;
    const real16 r = shade_local(frame, shapes, materials + s->material, lights, spectra, lanes, 0, p, n, v, &rays);
    vstore16(convert_float16(r), i, out);
}

/* shape_normal at given points of given shapes (4 floats per probe out). */
__kernel void probe_shape_normal(__global const StShape* shapes, __global const float* points,
                                 __global const uint* shape_ids, __global float* out) {
    const uint i = get_global_id(0);
    const real3 n = shape_normal(shapes + shape_ids[i], load_real3(points + 4 * i));
    out[4 * i + 0] = (float)n.x;
    out[4 * i + 1] = (float)n.y;
    out[4 * i + 2] = (float)n.z;
    out[4 * i + 3] = 0;
}

/* The nearest hit of rays (origin, direction per probe) with the scene: t, or -1 for a miss. */
__kernel void probe_intersect(__constant const StFrame* frame, __global const StShape* shapes,
                              __global const float* origins, __global const float* directions,
                              __global float* t_out) {
    const uint i = get_global_id(0);
    Ray ray = {load_real3(origins + 4 * i), normalize(load_real3(directions + 4 * i))};
    const Hit h = intersect_scene(shapes, frame->shape_count, &ray, INFINITY);
    t_out[i] = h.shape < 0 ? -1.0f : (float)h.t;
}
