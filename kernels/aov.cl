/* Auxiliary images for compositing and denoisers (`--aov`): at the first surface a camera ray
 * meets, the surface's albedo, its shading normal and its depth. One work-item per pixel; the
 * host launches it for a few sub-pixel positions and averages (depth: the nearest). */
#ifndef SPECTRACE_AOV_CL
#define SPECTRACE_AOV_CL

#include "transport.cl"

/* The spectrum table row of a material's albedo: its diffuse reflectance (Phong's Kd, a
 * checker's cell), a mirror's reflectance (rows of textures too: surface_spectrum reads them); ST_NO_SPECTRUM for dielectrics and polarisers (albedo 1: a denoiser
 * should see through them) and emitters (albedo 0). */
inline uint albedo_row(__global const StMaterial* mat, real3 p, real3 nf, bool* white) {
    *white = mat->kind == ST_MATERIAL_DIELECTRIC || mat->kind == ST_MATERIAL_POLARISER;
    if (mat->kind == ST_MATERIAL_PHONG) return phong_diffuse_row(mat);
#ifdef ST_HAS_CHECKER
    if (mat->kind == ST_MATERIAL_CHECKER && checker_odd(p, nf, (real)checker_inv_size(mat))) return checker_odd_row(mat);
#endif
    if (scatters(mat->kind) || mat->kind == ST_MATERIAL_MIRROR) return reflectance_row(mat);
    return ST_NO_SPECTRUM;
}

/* aov: ST_AOV_FLOATS floats per pixel, summed over the launches: albedo XYZ (under D65, white = the D65
 * white with Y = 1; albedo_rows weights the lanes so), shading normal (world space, facing the
 * camera), and the nearest depth along the camera's axis (ST_AOV_NO_DEPTH where nothing is hit). */
__kernel void render_aov(ST_RENDER_PARAMS, ST_AOV_ARGS(ST_PARAM, ST_COMMA)) {
    const uint pixel = get_global_id(0);
    if (pixel >= frame->width * frame->height) return;
    const uint lanes = frame->lane_groups * ST_LANE_WIDTH;
    const SceneRefs sc = ST_SCENE_REFS(lanes);
    Ray ray = camera_ray(frame, pixel, sample_index, subpixel);
    Hit hit;
    intersect_scene(&sc, &ray, INFINITY, true, &hit);
    __global float* out = aov + (size_t)pixel * ST_AOV_FLOATS;
    if (!hit_something(&hit)) return;
    Surface s;
    surface_at(&sc, &ray, &hit, true, &s);
    bool white = false;
    const uint row = albedo_row(s.mat, s.p, s.nf, &white);
    for (uint c = 0; c < 3; ++c) {
        float sum = 0;
        for (uint g = 0; g < frame->lane_groups; ++g) {
            const lanes_t w = convert_lanes(ST_LOAD_LANES(albedo_rows + (size_t)c * lanes + (size_t)g * ST_LANE_WIDTH));
            sum += row == ST_NO_SPECTRUM ? (white ? sum_lanes(w) : 0.f) : sum_lanes(w * surface_spectrum(&sc, row, g, &s));
        }
        out[c] += sum;
        out[3 + c] += (float)(c == 0 ? s.n.x : c == 1 ? s.n.y : s.n.z);
    }
    const real3 axis = normalize(load_real3c(frame->top_left) + REAL(0.5) * load_real3c(frame->horizontal) +
                                 REAL(0.5) * load_real3c(frame->vertical));
    out[6] = fmin(out[6], (float)(hit.t * dot(ray.direction, axis)));
}

#endif
