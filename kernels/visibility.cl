/* Visibility between two points, for every shadow ray and camera connection: a segment from a
 * surface point (its origin offset off the surface, kernels/common.cl) to a target, and what
 * crosses it: nothing behind anything opaque, the specular transmittance of every thin sheet it
 * passes straight through. */
#ifndef SPECTRACE_VISIBILITY_CL
#define SPECTRACE_VISIBILITY_CL

#include "geometry.cl"

/* The ray from surface point p, offset to the side of normal `side`, towards `target`; dist is
 * the distance from that origin to the target, dist2 its square. */
typedef struct {
    Ray ray;
    real dist, dist2;
} Segment;

inline Segment segment_to(real3 p, real3 side, real3 target) {
    Segment seg;
    seg.ray.origin = offset_ray_origin(p, side);
    const real3 to = target - seg.ray.origin;
    seg.dist2 = dot(to, to);
    seg.dist = length(to);
    seg.ray.direction = to / seg.dist;
    return seg;
}

/* What reaches distance t_max along a ray, per lane: 0 behind anything opaque, else the product
 * of the specular transmittances tau_s of the thin sheets it crosses (passing straight through
 * does not bend the ray, so the connection stays exact). More than ST_MAX_SHEETS sheets count as
 * opaque. Without such sheets this is the occlusion test. */
#define ST_MAX_SHEETS 8u
inline lanes_t transmittance_along(const SceneRefs* sc, const Ray* ray, real t_max, uint group) {
#ifdef ST_HAS_SPECULAR_TRANSMISSION
    lanes_t through = (lanes_t)(1);
    Ray r = *ray;
    const real3 end = ray->origin + t_max * ray->direction;
    real left = t_max;
    for (uint k = 0;; ++k) {
        const Hit h = intersect_scene(sc, &r, left, true);
        if (!hit_something(&h)) return through;
        __global const StMaterial* m = sc->materials + h.material;
        if (k == ST_MAX_SHEETS || !has_specular_transmission(m)) return (lanes_t)(0);
        through *= spectrum_lanes(sc->spectra, sc->lanes, sheet_specular_transmittance_row(m), group);
        const real3 p = surface_point(sc, &r, &h, true);
        const real3 ng = geometric_normal(sc, &h, p, true);
        r.origin = offset_ray_origin(p, dot(ng, r.direction) > 0 ? ng : -ng);
        left = dot(end - r.origin, r.direction);
        if (!(left > 0)) return through;
    }
#else
    return occluded(sc, ray, t_max, true) ? (lanes_t)(0) : (lanes_t)(1);
#endif
}

/* What crosses the segment up to distance `reach` from its origin (the target itself is not
 * tested when reach < dist); counts the ray. */
inline lanes_t connect(const SceneRefs* sc, const Segment* seg, real reach, uint group, uint* rays) {
    ++*rays;
    return transmittance_along(sc, &seg->ray, reach, group);
}

#endif
