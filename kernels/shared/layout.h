/* Buffer layouts and constants shared by the host (C++) and the kernels (OpenCL C 1.2).
 * This is the only definition of every struct that crosses the host/device boundary: both sides
 * include this file. Every struct is a multiple of 16 bytes and uses only 32-bit scalars, so the
 * C++ and OpenCL C layouts agree without packing pragmas. */
#ifndef SPECTRACE_LAYOUT_H
#define SPECTRACE_LAYOUT_H

#ifdef __OPENCL_VERSION__
typedef uint st_u32;
typedef int st_i32;
#define ST_STATIC_ASSERT(cond, msg)
#else
#include <cstdint>
typedef std::uint32_t st_u32;
typedef std::int32_t st_i32;
#define ST_STATIC_ASSERT(cond, msg) static_assert(cond, msg)
#endif

/* Wavelength lanes travel in groups of 16 (one float16 per group). */
#define ST_LANES_PER_GROUP 16

/* Samples are dealt round-robin to this many independent batches (sample s to batch s % 2), each
 * with XYZ sums per pixel, for the error estimate (host/render/error_estimate.h); batch 0 makes
 * half A of the spectral accumulators, batch 1 half B. Each batch is one stratified sequence:
 * more batches cost stratification (B independent batches are B stratified sets of n / B
 * samples), and the estimate takes its degrees of freedom from the pixels it pools instead. */
#define ST_BATCHES 2

/* Each pass tabulates its spectra and colour weights at this many sets of wavelengths (each
 * stratified per bin, with a scramble of its own), and every camera pixel takes one of them
 * (kernels/camera.cl, work_item): neighbouring pixels draw apart, so the colour error of a
 * frame is not one draw shared by all its pixels. */
#define ST_WAVELENGTH_SETS 256

/* Shape kinds. Triangles are not shapes: they live in their own buffer under a BVH. */
#define ST_SHAPE_SPHERE 0u
#define ST_SHAPE_PLANE 1u
#define ST_SHAPE_RECTANGLE 2u
#define ST_SHAPE_CONVEX 3u /* prism, box: the intersection of half-spaces */

/* Material kinds. */
#define ST_MATERIAL_PHONG 0u
#define ST_MATERIAL_LAMBERT 1u
#define ST_MATERIAL_MIRROR 2u
#define ST_MATERIAL_DIELECTRIC 3u
#define ST_MATERIAL_EMISSIVE 4u
#define ST_MATERIAL_CHECKER 5u
#define ST_MATERIAL_GLOSSY 6u
#define ST_MATERIAL_THIN_SHEET 7u      /* diffuse and mixed transmission */
#define ST_MATERIAL_RETROREFLECTIVE 8u
#define ST_MATERIAL_POLARISER 9u        /* a linear polariser sheet, passed straight through */

/* A spectrum is referred to by its row in the per-pass spectrum table; this row means "none". */
#define ST_NO_SPECTRUM 0xffffffffu

/* The auxiliary images (kernels/aov.cl): per pixel albedo XYZ, shading normal XYZ, depth; the
 * depth where no surface is hit (finite: no Inf reaches a file; Blender's convention). */
#define ST_AOV_FLOATS 7
#define ST_AOV_NO_DEPTH 1e10f

/* One shape. Unused fields are zero.
 *   sphere:    a = (centre, radius)
 *   plane:     a = (point on the plane, 0), n = (unit normal, 0)
 *   rectangle: a = (corner, 0), u = (edge u, 1/|u|^2), v = (edge v, 1/|v|^2), n = (unit normal, 0)
 *   convex:    planes [plane_first, plane_first + plane_count) of the plane buffer; a = bounding
 *              sphere (centre, radius) for an early out
 * in_block: one ray meets the shape in a StShapeBlock, not alone (a packet always alone). */
typedef struct StShape {
    st_u32 kind;
    st_u32 material;
    st_u32 plane_first;
    st_u32 plane_count;
    st_u32 in_block;
    st_u32 pad0;
    st_u32 pad1;
    st_u32 pad2;
    float a[4];
    float u[4];
    float v[4];
    float n[4];
} StShape;
ST_STATIC_ASSERT(sizeof(StShape) == 96, "StShape layout");

/* One material. Spectra are rows of the per-pass spectrum table (ST_NO_SPECTRUM: none). Kernels
 * read the fields through the per-kind accessors of kernels/materials.cl.
 *   phong:      spectrum_a = Ka, spectrum_b = Kd, ks, exponent (the lecture's eq. 11)
 *   lambert:    spectrum_a = reflectance, spectrum_b = emitted radiance or ST_NO_SPECTRUM
 *   mirror:     spectrum_a = reflectance; a conductor (flags ST_MATERIAL_CONDUCTOR) reflects exact
 *               Fresnel of the complex index instead: spectrum_b = eta, spectrum_c = k (relative to
 *               air), spectrum_d = index outside, and spectrum_a is its reflectance at normal incidence
 *   dielectric: spectrum_a = index inside, spectrum_b = index outside (both relative to air),
 *               spectrum_c = attenuation inside, spectrum_d = attenuation outside (per scene unit)
 *   emissive:   spectrum_a = emitted radiance; ks = cos of the emission cone's outer half-angle
 *               about the normal (-2: no cone), exponent = its inner cosine
 *   checker:    spectrum_a, spectrum_b = Lambert reflectances of the even and odd cells, ks = 1/cell size
 *   glossy:     spectrum_a = kd, ks, exponent (normalised modified Phong, kernels/bsdf.cl)
 *   thin sheet: spectrum_a = diffuse reflectance, spectrum_b = diffuse transmittance, spectrum_c =
 *               specular transmittance straight through, or ST_NO_SPECTRUM (kernels/bsdf.cl)
 *   retroreflective: as glossy, with the lobe about the direction back to the source
 *   polariser:  spectrum_a = intensity transmittance k1 along the transmission axis, spectrum_b =
 *               k2 across it; (ks, exponent, param_c) = the axis, a unit world vector (its part
 *               across the ray is the axis the ray sees, kernels/polarisation.cl)
 * A dielectric or a conductor may carry a thin film (a coating, kernels/optics.cl film_reflectance):
 *   spectrum_e = the film's index, spectrum_f = 2 pi / wavelength (per nm); its thickness in nm is
 *   linear in world height y from (ks, exponent) to (param_c, param_d) as (y, nm), held beyond;
 *   spectrum_e = ST_NO_SPECTRUM: no film. */
typedef struct StMaterial {
    st_u32 kind;
    st_u32 spectrum_a;
    st_u32 spectrum_b;
    st_u32 spectrum_c;
    st_u32 spectrum_d;
    st_u32 flags; /* ST_MATERIAL_DISPERSIVE, ST_MATERIAL_CONDUCTOR */
    st_u32 spectrum_e;
    st_u32 spectrum_f;
    float ks;
    float exponent;
    float param_c;
    float param_d;
} StMaterial;
ST_STATIC_ASSERT(sizeof(StMaterial) == 48, "StMaterial layout");

/* StMaterial.flags: the dielectric's relative index varies with wavelength; the mirror is a
 * conductor; a spectrum row names a texture (ST_TEXTURE_ROW), so a hit needs its texture
 * coordinates. */
#define ST_MATERIAL_DISPERSIVE 1u
#define ST_MATERIAL_CONDUCTOR 2u
#define ST_MATERIAL_TEXTURED 4u

/* Spheres, planes and rectangles grouped by kind in blocks of eight, for one ray against all of a
 * block at once (kernels/width/shape_blocks.cl), where a scene has enough of a kind to fill them
 * (host/render/packed_scene.cpp); convex shapes are tested one by one. Lane k is
 * StShape shape[k] (count lanes are used), its parameters as rows of eight:
 *   sphere:    centre x, y, z, radius
 *   plane:     point x, y, z, normal x, y, z
 *   rectangle: as a plane (the corner), then edge u x, y, z, 1/|u|^2, edge v x, y, z, 1/|v|^2 */
#define ST_SHAPE_BLOCK_ROWS 14
typedef struct StShapeBlock {
    st_u32 kind;
    st_u32 count;
    st_u32 pad[6];
    st_u32 shape[8];
    float row[ST_SHAPE_BLOCK_ROWS][8];
} StShapeBlock;
ST_STATIC_ASSERT(sizeof(StShapeBlock) == 512, "StShapeBlock layout");

/* A face plane of a convex shape: points x with dot(n, x) = d; n is the unit outward normal. */
typedef struct StPlane {
    float n[3];
    float d;
} StPlane;
ST_STATIC_ASSERT(sizeof(StPlane) == 16, "StPlane layout");

/* A triangle of a mesh, with its material and, when the mesh has them, where its vertex normals
 * and texture coordinates lie in the vertex attribute buffer (ST_ARG_attributes), in float4s:
 * normals: three float4 (x, y, z, 0) from float4 `normals` on (ST_NO_NORMALS: none);
 * uvs: two float4 (u0, v0, u1, v1), (u2, v2, 0, 0) from float4 `uvs` on (ST_NO_UVS: none). */
typedef struct StTriangle {
    float v0[3];
    st_u32 material;
    float v1[3];
    st_u32 normals;
    float v2[3];
    st_u32 uvs;
} StTriangle;
ST_STATIC_ASSERT(sizeof(StTriangle) == 48, "StTriangle layout");
#define ST_NO_NORMALS 0xffffffffu
#define ST_NO_UVS 0xffffffffu

/* The meshes' BVH is 8-wide (kernels/width/mesh.cl): one ray is tested against a node's eight
 * child boxes, and against a leaf's eight triangles, in one vector operation. */
#define ST_BVH_WIDTH 8
/* The traversal stack's size: the host collapses the tree so that no path needs more entries
 * (host/geometry/wide_bvh.cpp). */
#define ST_BVH_STACK 128
/* StWideNode.child: a leaf (the rest is its first triangle block), or an unused slot. */
#define ST_BVH_LEAF 0x80000000u
#define ST_BVH_EMPTY 0xffffffffu

/* A node of the wide BVH: its children's boxes as rows of eight (lo[axis][child]), rounded
 * outwards to float. child[i] is an interior node's index or ST_BVH_LEAF | a leaf's first
 * triangle block, for i < count; the unused slots after them hold ST_BVH_EMPTY and the box
 * lo = hi = +infinity (a ray whose t_max is infinite can still enter it: the kernels mask by
 * count). */
typedef struct StWideNode {
    float lo[3][ST_BVH_WIDTH];
    float hi[3][ST_BVH_WIDTH];
    st_u32 child[ST_BVH_WIDTH];
    st_u32 count;
    st_u32 pad[ST_BVH_WIDTH - 1];
} StWideNode;
ST_STATIC_ASSERT(sizeof(StWideNode) == 256, "StWideNode layout");

/* Up to eight triangles of a leaf, vertex coordinates as rows of eight (v[3 * vertex + axis][k]),
 * for one ray against all of them at once. Triangle k is StTriangle first + k of the triangle
 * buffer (count of them are used); `more`: the next block belongs to the same leaf (a leaf the
 * depth limit left larger than eight). */
typedef struct StTriangleBlock {
    float v[9][ST_BVH_WIDTH];
    st_u32 first;
    st_u32 count;
    st_u32 more;
    st_u32 pad[5];
} StTriangleBlock;
ST_STATIC_ASSERT(sizeof(StTriangleBlock) == 320, "StTriangleBlock layout");

/* A point light: radiant intensity I(lambda) = spectrum row (scale folded in), W sr^-1 nm^-1, times
 * a spot light's cone factor (smoothstep from cos_outer to cos_inner about the axis). */
typedef struct StPointLight {
    float position[4];
    float direction[4]; /* spot lights: the unit axis, w = cos of the outer half-angle (-2: no cone) */
    st_u32 spectrum;
    float cos_inner;    /* spot lights: full intensity inside this cosine, smooth to cos_outer */
    st_u32 pad0;
    st_u32 pad1;
} StPointLight;
ST_STATIC_ASSERT(sizeof(StPointLight) == 48, "StPointLight layout");

/* A collimated beam, emitting along the unit direction with irradiance E(lambda) = spectrum row
 * (W m^-2 nm^-1, scale folded in) over its cross-section: center = (centre of its cross-section, disk radius, or 0 for a slit);
 * direction = (unit direction, 0); slit = (unit axis of the slit's length, half-length), and
 * slit_half_width across it (a rectangular cross-section; unused for a disk). */
typedef struct StBeamLight {
    float center[4];
    float direction[4];
    float slit[4];
    float slit_half_width;
    st_u32 spectrum;
    st_u32 pad0;
    st_u32 pad1;
    float stokes[4];    /* its polarisation: (S1, S2, S3) / S0 and 0, in the frame of axis `frame` */
    float frame[4];     /* (unit axis across the direction, 0): where S1 = S0 is linear light */
} StBeamLight;
ST_STATIC_ASSERT(sizeof(StBeamLight) == 96, "StBeamLight layout");

/* A surface emitter that the path tracer samples for next-event estimation: a rectangle or a
 * sphere whose material emits (emissive, or lambert with emission). Sampled uniformly by area. */
typedef struct StEmitter {
    st_u32 shape;     /* index into the shape buffer */
    st_u32 radiance;  /* spectrum row of the emitted radiance */
    float area;
    float pad0;
} StEmitter;
ST_STATIC_ASSERT(sizeof(StEmitter) == 16, "StEmitter layout");

/* Light tracing splats into 64-bit fixed point, so the sum does not depend on the order of the
 * atomic additions and a render is deterministic for its seed: value = round(x * 2^24). */
#define ST_SPLAT_SCALE 16777216.0f

/* Everything constant over one render. A pinhole camera: the ray through image position (s, t) in
 * [0,1]^2 (s right, t down) has direction top_left + s*horizontal + t*vertical from origin. */
typedef struct StFrame {
    float origin[4];
    float top_left[4];   /* direction to the image's top-left corner (unnormalised) */
    float horizontal[4]; /* full image width, left to right */
    float vertical[4];   /* full image height, top to bottom */
    st_u32 width;
    st_u32 height;
    st_u32 shape_count;
    st_u32 shape_block_count; /* StShapeBlock: the spheres, planes and rectangles */
    st_u32 point_light_count;
    st_u32 max_depth;       /* interactions of any kind along a path (scene.h, RenderSettings) */
    st_u32 ambient_spectrum;    /* Ia(lambda): uniform ambient radiance, or ST_NO_SPECTRUM */
    st_u32 background_spectrum; /* radiance of rays that escape, or ST_NO_SPECTRUM */
    st_u32 lane_groups;
    st_u32 seed;
    st_u32 bvh_node_count;  /* wide nodes; 0: no triangles */
    st_u32 scene_medium_attenuation; /* attenuation of the medium around everything, or ST_NO_SPECTRUM */
    float prune_throughput;          /* whitted: branches below this throughput are not traced */
    st_u32 beam_light_count;
    st_u32 light_paths;              /* light tracing: particles per pass */
    st_u32 emitter_count;            /* surface emitters for next-event estimation */
    st_u32 max_diffuse_depth;        /* of them, scattering at non-specular surfaces */
    st_u32 used_lanes;               /* lanes that carry a wavelength; the rest of the last group pads */
    st_u32 spectrum_rows;            /* rows of one set's spectrum table */
    st_u32 wavelength_sets;          /* sets in the spectrum and colour-weight tables (ST_WAVELENGTH_SETS, or 1) */
    st_u32 environment_width;        /* the environment map's texels (kernels/environment.cl), or 0 */
    st_u32 environment_height;
    st_u32 sigmoid_t_row;            /* spectrum row of (wavelength - 360) / 470 nm, the argument of
                                      * upsampled texels' sigmoids (maps and textures) */
    st_u32 environment_white_row;    /* spectrum row of D65 of unit luminance (an emission row) */
    float environment_rotation[2];   /* cos and sin of the map's turn about +y */
    st_u32 texture_count;            /* StTexture records at the start of ST_ARG_textures */
    st_u32 pad_textures;
    float environment_target[4];     /* light tracing: the sphere (centre, radius) particles from the
                                      * map cross, or radius 0: none (host/scene/shape_bounds.h) */
    float environment_start;         /* their start, this far out from its centre: past every shape */
    float pad_environment[3];
} StFrame;
ST_STATIC_ASSERT(sizeof(StFrame) == 208, "StFrame layout");

/* The environment buffer (ST_ARG_environment) of a w x h map: 4 floats per texel (the RGB
 * emitter's sigmoid coefficients and scale, kernels/environment.cl), then the importance sampling
 * of directions by a 2-D piecewise-constant density over the texels (luminance x sin theta): the
 * rows' CDF (h + 1 floats), then each row's CDF over its texels (h rows of w + 1). A texel's
 * density is read from the CDFs' steps, so that it is exactly the density the sampling draws. */
#define ST_ENVIRONMENT_ROW_CDF(w, h) (4u * (w) * (h))
#define ST_ENVIRONMENT_TEXEL_CDF(w, h) (ST_ENVIRONMENT_ROW_CDF(w, h) + (h) + 1u)
#define ST_ENVIRONMENT_FLOATS(w, h) (ST_ENVIRONMENT_TEXEL_CDF(w, h) + (h) * ((w) + 1u))

/* An image texture (kernels/texture.cl): StFrame.texture_count of these open the texture buffer
 * (ST_ARG_textures), the texels of every image follow, 4 floats each: the sigmoid coefficients c0,
 * c1, c2 of the texel's reflectance (host/spectral/reflectance_table.h) and 1. A material's
 * spectrum row with ST_TEXTURE_ROW set names texture (row & ~ST_TEXTURE_ROW) instead of a row of
 * the spectrum table. */
typedef struct StTexture {
    st_u32 first; /* its first texel, in floats from the start of the buffer */
    st_u32 width;
    st_u32 height;
    st_u32 pad0;
    float scale[2]; /* texture coordinates are multiplied by these: repeats across the surface */
    float pad1[2];
} StTexture;
ST_STATIC_ASSERT(sizeof(StTexture) == 32, "StTexture layout");
#define ST_TEXTURE_ROW 0x80000000u
#define ST_TEXTURE_RECORD_FLOATS 8u /* sizeof(StTexture) / 4 */

/* Photon merging (hybrid's merging part, kernels/photon_grid.cl): where a particle whose first bend
 * was specular first meets a scattering surface, it leaves a photon; camera paths that reach their
 * first scattering surface through a specular bend gather the photons near it. A photon takes the
 * buffer's next free slot (an atomic count), and each pass's photons go into a hash grid (a
 * counting sort): which slot and which order a cell's photons land in depend on how work-items ran,
 * but the gathers add them up in fixed point, so the image does not. */
typedef struct StPhoton {
    float position[3];
    st_u32 group;       /* its lane group */
    float direction[3]; /* of travel, unit */
    st_u32 lane;        /* a packet ray's lane, the only one it carries; ST_PHOTON_EVERY_LANE for a shared ray */
    float power[16];    /* per lane of its group (the lane width's first) */
} StPhoton;
ST_STATIC_ASSERT(sizeof(StPhoton) == 96, "StPhoton layout");
#define ST_PHOTON_EVERY_LANE 0xffffffffu

/* One pass's photon grid. The host writes it before the pass (claimed zeroed) and sets table_mask
 * after the light part's kernel, for the photons stored: min(claimed, capacity). A visible point at path
 * length d from the camera gathers within min(radius_per_distance d, max_radius). */
typedef struct StPhotonGrid {
    float cell_size;
    float inv_cell_size;
    float radius_per_distance; /* the pass's radius in pixels x a pixel's size at distance 1 */
    float max_radius;          /* 4 cells: bounds a gather's cells */
    st_u32 table_mask;         /* the pass's hash table entries - 1 (a power of two) */
    st_u32 capacity;           /* photon slots in the buffer */
    st_u32 claimed;            /* photons the pass's particles left, kept or not (past capacity: dropped, a bias, reported) */
    st_u32 pad;
} StPhotonGrid;
ST_STATIC_ASSERT(sizeof(StPhotonGrid) == 32, "StPhotonGrid layout");

/* Per-work-item counters, summed by the host after a render. */
typedef struct StCounters {
    st_u32 rays;        /* camera, shadow, reflection and refraction rays traced (per lane after a split) */
    st_u32 nonfinite;   /* lane values that were NaN or Inf (zeroed before accumulation; a bug) */
    st_u32 dropped;     /* branches not traced because the branch stack was full (biased; reported) */
    st_u32 splits;      /* dispersive interfaces where the lanes went their own ways */
    st_u32 split_rays;  /* the rays those lanes went on as: one per lane that carries light and refracts */
    st_u32 visible_points; /* photon merging: camera rays that gathered photons */
    st_u32 pad1;
    st_u32 pad2;
} StCounters;
ST_STATIC_ASSERT(sizeof(StCounters) == 32, "StCounters layout");

/* The arguments of every render kernel (render_whitted, render_path, render_light) and of the
 * probe kernels that look at a scene, in order, as X(OpenCL type, name). This one list makes the
 * kernel signatures (ST_RENDER_PARAMS below; SceneRefs gathers them, kernels/geometry.cl) and the host's argument indices
 * (StRenderArg, bound by host/render/device_scene.cpp). A kernel ignores what its integrator does
 * not use; the host binds every argument of every kernel. */
#define ST_RENDER_ARGS(X, SEP)                                                           \
    X(__constant const StFrame*, frame) SEP                                              \
    X(__global const StShape*, shapes) SEP                                               \
    X(__global const StMaterial*, materials) SEP                                         \
    X(__global const StPointLight*, lights) SEP                                          \
    X(__global const float*, spectra) SEP        /* the pass's spectrum tables, one per wavelength set */ \
    X(__global float*, accum) SEP                /* the pass's half-image (camera paths) */ \
    X(__global long*, splats) SEP                /* light tracing's fixed-point splats */ \
    X(__global StCounters*, counters) SEP                                                \
    X(const uint, sample_index) SEP                                                      \
    X(const float2, subpixel) SEP                                                        \
    X(__global const StPlane*, planes) SEP                                               \
    X(__global const StTriangle*, triangles) SEP                                         \
    X(__global const float*, attributes) SEP                                                \
    X(__global const StWideNode*, nodes) SEP                                             \
    X(__global const StTriangleBlock*, blocks) SEP                                       \
    X(__global const StShapeBlock*, shape_blocks) SEP                                    \
    X(__global const StEmitter*, emitters) SEP                                           \
    X(__global const uint*, shape_emitter) SEP   /* per shape: emitter index + 1, or 0 */ \
    X(__global const StBeamLight*, beams) SEP                                            \
    X(__global const float*, light_cdf) SEP      /* light tracing: lights chosen by power */ \
    X(__global float*, batches) SEP              /* XYZ sums per batch and pixel (ST_BATCHES) */ \
    X(__global const float*, xyz_rows) SEP       /* per wavelength set, the lanes' XYZ weights: rows X, Y, Z of lanes floats */ \
    X(__global const uchar*, sampling) SEP       /* per pixel: 1 while it takes samples (adaptive sampling) */ \
    X(__global const float*, environment) SEP    /* the environment map's texels, 4 floats each (kernels/environment.cl) */ \
    X(__global const float*, textures) SEP       /* image textures: StTexture records, then texels (kernels/texture.cl) */ \
    X(__global StPhoton*, photons) SEP           /* photon merging: the pass's photons */ \
    X(__global StPhotonGrid*, photon_grid) SEP   /* ... their grid's parameters */ \
    X(__global uint*, photon_cells)              /* ... table_mask + 2 cell bounds, then photon indices by cell */

/* The AOV kernel's own arguments (render_aov, kernels/aov.cl), after ST_RENDER_ARGS. */
#define ST_AOV_ARGS(X, SEP)                                                              \
    X(__global const float*, albedo_rows) SEP    /* rows X, Y, Z of the lanes' albedo weights */ \
    X(__global float*, aov)                      /* ST_AOV_FLOATS per pixel, summed over launches */

/* The light tracer's splat moves (kernels/light.cl): a pass's splats into its batch, then into a
 * half-image accumulator. */
#define ST_SPLATS_TO_BATCH_ARGS(X, SEP)                                                  \
    X(__global const long*, splats) SEP                                                  \
    X(__global float*, batches) SEP                                                      \
    X(__global const float*, xyz_rows) SEP                                               \
    X(const uint, pixels) SEP                                                            \
    X(const uint, lanes) SEP                                                             \
    X(const float, scale) SEP                                                            \
    X(const uint, batch_index)
/* Photon merging's grid builds (kernels/photon_grid.cl): each runs over the photons or the cells. */
#define ST_PHOTON_GRID_ARGS(X, SEP)                                                      \
    X(__global const StPhoton*, photons) SEP                                             \
    X(__global const StPhotonGrid*, photon_grid) SEP                                     \
    X(__global uint*, photon_cells)
#define ST_SPLATS_TO_ACCUMULATOR_ARGS(X, SEP)                                            \
    X(__global long*, splats) SEP                                                        \
    X(__global float*, accum) SEP                                                        \
    X(const uint, count) SEP                                                             \
    X(const float, scale)

#define ST_COMMA ,
#ifdef __OPENCL_VERSION__
#define ST_PARAM(type, name) type name
#define ST_RENDER_PARAMS ST_RENDER_ARGS(ST_PARAM, ST_COMMA)
#else
/* The host's argument indices, one enum per list. */
#define ST_ARG_INDEX(type, name) ST_ARG_##name
#define ST_AOV_ARG_INDEX(type, name) ST_AOV_ARG_##name
#define ST_TO_BATCH_ARG_INDEX(type, name) ST_TO_BATCH_ARG_##name
#define ST_TO_ACCUMULATOR_ARG_INDEX(type, name) ST_TO_ACCUMULATOR_ARG_##name
enum StRenderArg { ST_RENDER_ARGS(ST_ARG_INDEX, ST_COMMA), ST_RENDER_ARG_COUNT };
enum StAovArg { ST_AOV_ARG_FIRST_ = ST_RENDER_ARG_COUNT - 1, ST_AOV_ARGS(ST_AOV_ARG_INDEX, ST_COMMA) };
enum StSplatsToBatchArg { ST_SPLATS_TO_BATCH_ARGS(ST_TO_BATCH_ARG_INDEX, ST_COMMA) };
#define ST_PHOTON_GRID_ARG_INDEX(type, name) ST_PHOTON_GRID_ARG_##name
enum StPhotonGridArg { ST_PHOTON_GRID_ARGS(ST_PHOTON_GRID_ARG_INDEX, ST_COMMA) };
enum StSplatsToAccumulatorArg { ST_SPLATS_TO_ACCUMULATOR_ARGS(ST_TO_ACCUMULATOR_ARG_INDEX, ST_COMMA) };
#endif

#endif
