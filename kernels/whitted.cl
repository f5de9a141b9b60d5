/* The whitted integrator: deterministic given its seed. One work-item traces one camera sample of
 * one pixel for one lane group (16 wavelengths). At mirrors the path reflects; at dielectrics it
 * follows both the reflected and the refracted branch, weighted by Fresnel, up to max_depth
 * interactions, keeping the branches it has not followed yet on a small stack. The first
 * non-specular hit is shaded locally (Phong, Lambert or checker, with shadow rays) or adds its
 * emission. No two work-items write the same memory (camera.cl), so repeated renders are
 * bit-identical.
 *
 * Lanes: while a path meets only non-dispersive interfaces, its 16 lanes share one ray. At a
 * dispersive interface the reflected branch stays shared (reflection does not depend on the
 * index), and every lane's refracted ray becomes a branch of its own that carries only that lane:
 * no lane is dropped for a "hero" wavelength. */
#include "camera.cl"
#include "shading.cl"
#include "optics.cl"

#ifndef ST_BRANCH_STACK
#define ST_BRANCH_STACK 24
#endif

typedef struct {
    Ray ray;
    lanes_t throughput;
    uint depth; /* specular interactions so far */
    int lane;   /* -1: every lane shares the ray; else the single lane it carries */
} Branch;

/* Keeps a branch for later unless it is too faint to matter; counts what the full stack loses. */
inline void push_branch(Branch* stack, int* top, const Branch* b, real min_weight, __global StCounters* c) {
    if (!(max_lane(b->throughput) > min_weight)) return;
    if (*top >= ST_BRANCH_STACK) {
        c->dropped += 1;
        return;
    }
    stack[(*top)++] = *b;
}

__kernel void render_whitted(__constant const StFrame* frame, __global const StShape* shapes,
                             __global const StMaterial* materials, __global const StPointLight* lights,
                             __global const float* spectra, __global float* accum,
                             __global StCounters* counters, const uint sample_index, const float2 subpixel,
                             __global const StPlane* planes, __global const StTriangle* triangles,
                             __global const float* normals, __global const StBvhNode* nodes) {
    const WorkItem w = work_item(frame);
    if (!w.active) return;
    const uint group = w.group, lanes = w.lanes;
    const SceneRefs sc = {frame, shapes, planes, triangles, normals, nodes, materials, lights, spectra, lanes};
    __global StCounters* counter = counters + get_global_id(0);

    Branch stack[ST_BRANCH_STACK];
    int top = 0;
    stack[top].ray = camera_ray(frame, w.pixel, sample_index, subpixel);
    stack[top].throughput = (lanes_t)(1);
    stack[top].depth = 0;
    stack[top].lane = -1;
    ++top;
    const real min_weight = (real)frame->prune_throughput;

    lanes_t radiance = (lanes_t)(0);
    uint rays = 0;
    while (top > 0) {
        Branch b = stack[--top];
        for (;;) {
            ++rays;
            const Hit hit = intersect_scene(&sc, &b.ray, INFINITY);
            if (hit.shape < 0 && hit.triangle < 0) {
#ifdef ST_HAS_BACKGROUND
                if (frame->background_spectrum != ST_NO_SPECTRUM)
                    radiance += b.throughput * spectrum_lanes(spectra, lanes, frame->background_spectrum, group);
#endif
                break;
            }
            __global const StMaterial* mat = materials + hit_material(&sc, &hit);
            const real3 p = b.ray.origin + hit.t * b.ray.direction;
            const real3 ng = geometric_normal(&sc, &hit, p);
            const bool front = dot(ng, b.ray.direction) < 0;
            const real3 nf = front ? ng : -ng;          /* geometric normal facing the ray */
            const real3 n = shading_normal(&sc, &hit, nf); /* shading normal, same side */
#ifdef ST_HAS_ATTENUATION
            {
                /* Beer-Lambert over the segment just travelled, in the medium it crossed: inside a
                 * dielectric when leaving it, its outside when entering, else the scene's medium. */
                uint att = frame->scene_medium_attenuation;
                if (mat->kind == ST_MATERIAL_DIELECTRIC) att = front ? mat->spectrum_d : mat->spectrum_c;
                if (att != ST_NO_SPECTRUM) b.throughput *= exp(-spectrum_lanes(spectra, lanes, att, group) * hit.t);
            }
#endif
            const real3 v = -b.ray.direction;
#ifdef ST_HAS_EMISSIVE
            if (mat->kind == ST_MATERIAL_EMISSIVE) {
                radiance += b.throughput * spectrum_lanes(spectra, lanes, mat->spectrum_a, group);
                break;
            }
#endif
#ifdef ST_HAS_MIRROR
            if (mat->kind == ST_MATERIAL_MIRROR) {
                if (b.depth >= frame->max_depth) break;
                b.throughput *= spectrum_lanes(spectra, lanes, mat->spectrum_a, group);
                b.ray.origin = offset_ray_origin(p, nf);
                b.ray.direction = normalize(reflect_direction(b.ray.direction, n));
                ++b.depth;
                if (!(max_lane(b.throughput) > min_weight)) break;
                continue;
            }
#endif
#ifdef ST_HAS_DIELECTRIC
            if (mat->kind == ST_MATERIAL_DIELECTRIC) {
                if (b.depth >= frame->max_depth) break;
                const lanes_t n_in = spectrum_lanes(spectra, lanes, mat->spectrum_a, group);
                const lanes_t n_out = spectrum_lanes(spectra, lanes, mat->spectrum_b, group);
                const lanes_t eta = front ? n_out / n_in : n_in / n_out; /* incident over transmitted */
                const real cos_i = fmin(REAL(1.0), fmax(REAL(0.0), -dot(b.ray.direction, n)));
                const lanes_t fr = fresnel_dielectric(cos_i, eta);
                const lanes_t c2 = cos_t_squared(cos_i, eta);
                /* Reflection: one shared ray, weighted per lane. */
                Branch refl = b;
                refl.throughput = b.throughput * fr;
                refl.ray.origin = offset_ray_origin(p, nf);
                refl.ray.direction = normalize(reflect_direction(b.ray.direction, n));
                refl.depth = b.depth + 1;
                /* Transmission: the radiance scales by (eta_i / eta_t)^2 (the camera side over the
                 * light side). Under total internal reflection a lane transmits nothing. */
                const lanes_t trans = b.throughput * ((lanes_t)(1) - fr) * eta * eta;
                const real3 t_origin = offset_ray_origin(p, -nf);
#ifdef ST_HAS_DISPERSION
                const bool shared = b.lane >= 0 || !(mat->flags & ST_MATERIAL_DISPERSIVE);
#else
                const bool shared = true; /* no dispersive interface: lanes never diverge */
#endif
                if (shared) {
                    /* One index for the whole branch: lane l's when it carries one lane. */
                    const uint l = b.lane >= 0 ? (uint)b.lane : 0u;
                    const real c2l = lane_of(c2, l);
                    push_branch(stack, &top, &refl, min_weight, counter);
                    if (c2l <= 0) break; /* total internal reflection: the reflected branch is all */
                    b.throughput = trans;
                    b.ray.origin = t_origin;
                    b.ray.direction = refract_direction(b.ray.direction, n, cos_i, lane_of(eta, l), sqrt(c2l));
                    ++b.depth;
                    if (!(max_lane(b.throughput) > min_weight)) break;
                    continue;
                }
#ifdef ST_HAS_DISPERSION
                /* Dispersive: every lane refracts in its own direction, on a branch of its own. */
                counter->splits += 1;
                push_branch(stack, &top, &refl, min_weight, counter);
                for (uint l = 0; l < ST_LANE_WIDTH; ++l) {
                    const real c2l = lane_of(c2, l);
                    if (c2l <= 0) continue;
                    Branch lane_branch;
                    lane_branch.throughput = select((lanes_t)(0), trans, lane_mask(l));
                    lane_branch.ray.origin = t_origin;
                    lane_branch.ray.direction = refract_direction(b.ray.direction, n, cos_i, lane_of(eta, l), sqrt(c2l));
                    lane_branch.depth = b.depth + 1;
                    lane_branch.lane = (int)l;
                    push_branch(stack, &top, &lane_branch, min_weight, counter);
                }
                break;
#endif
            }
#endif
            radiance += b.throughput * shade_local(&sc, mat, group, p, n, v, &rays);
            break;
        }
    }

    accumulate(&w, radiance, rays, accum, counter);
}

#include "resolve.cl"
