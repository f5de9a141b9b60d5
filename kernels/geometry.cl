/* Ray intersection with the scene and the surface record of a hit, written once over the ray
 * width (kernels/ray_width.cl) and compiled for one ray (Ray, Hit, Surface, intersect_scene, ...)
 * and, where packets are built, for 16 (Ray_x16, Hit_x16, intersect_scene_x16, ...):
 *   width/shapes.cl     rays, hits, spheres, planes, rectangles, convex polyhedra
 *   width/shape_blocks.cl  one ray against eight spheres, planes or rectangles at once
 *   width/mesh.cl       triangles under an 8-wide BVH
 *   width/intersect.cl  the nearest hit, occlusion
 *   width/texels.cl     the spectra of images' texels (environment maps, textures)
 *   width/surface.cl    the point put back on its surface, its normals, material and texture
 *                       coordinates, and a material's spectra there */
#ifndef SPECTRACE_GEOMETRY_CL
#define SPECTRACE_GEOMETRY_CL

#include "ray_width.cl"
#include "scene_refs.cl"
#if defined(ST_HAS_TEXTURES) || defined(ST_HAS_ENVIRONMENT)
#define ST_HAS_TEXELS /* images of upsampled texels (kernels/texels.cl) */
#include "texels.cl"
#endif
#ifdef ST_HAS_TEXTURES
#include "texture.cl"
#endif

#define ST_RAY_WIDTH 1
#include "width/define.cl"
#include "width/shapes.cl"
#include "width/shape_blocks.cl"
#include "width/mesh.cl"
#include "width/intersect.cl"
#ifdef ST_HAS_TEXELS
#include "width/texels.cl"
#endif
#include "width/surface.cl"
#include "width/undef.cl"

#ifdef ST_WIDTH_16
#define ST_RAY_WIDTH 16
#include "width/define.cl"
#include "width/shapes.cl"
#include "width/shape_blocks.cl"
#include "width/mesh.cl"
#include "width/intersect.cl"
#ifdef ST_HAS_TEXELS
#include "width/texels.cl"
#endif
#include "width/surface.cl"
#include "width/undef.cl"
#endif

/* A packet's lane l as one ray (the probes compare the widths with it). */
#ifdef ST_WIDTH_16
inline Ray ray_of_lane(const Ray_x16* r, uint l) {
    Ray ray = {lane3_of(r->origin, l), lane3_of(r->direction, l)};
    return ray;
}
#endif

#endif
