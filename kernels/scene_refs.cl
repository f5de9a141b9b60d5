/* Everything a kernel reads about the scene, gathered so functions take one argument. */
#ifndef SPECTRACE_SCENE_REFS_CL
#define SPECTRACE_SCENE_REFS_CL

#include "common.cl"

typedef struct {
    __constant const StFrame* frame;
    __global const StShape* shapes;
    __global const StPlane* planes;
    __global const StTriangle* triangles;
    __global const float* attributes; /* triangles' vertex normals and texture coordinates (StTriangle) */
    __global const StWideNode* nodes;
    __global const StTriangleBlock* blocks;
    __global const StShapeBlock* shape_blocks;
    __global const StMaterial* materials;
    __global const StPointLight* lights;
    __global const float* spectra;
    __global const float* environment; /* 4 floats per texel (kernels/environment.cl) */
    __global const float* textures;    /* StTexture records, then texels (kernels/texture.cl) */
    uint lanes;
#ifdef ST_PHOTON_MERGING
    __global StPhoton* photons; /* the pass's photons and their grid (kernels/photon_grid.cl) */
    __global StPhotonGrid* photon_grid;
    __global uint* photon_cells;
#endif
} SceneRefs;

#ifdef ST_PHOTON_MERGING
#define ST_PHOTON_REFS , photons, photon_grid, photon_cells
#else
#define ST_PHOTON_REFS
#endif

/* The SceneRefs of a kernel whose parameters are ST_RENDER_PARAMS (kernels/shared/layout.h). */
#define ST_SCENE_REFS_WITH(lane_count, spectrum_table) \
    {frame, shapes, planes, triangles, attributes, nodes, blocks, shape_blocks, materials, lights, spectrum_table, environment, textures, lane_count ST_PHOTON_REFS}
#define ST_SCENE_REFS(lane_count) ST_SCENE_REFS_WITH(lane_count, spectra) /* wavelength set 0 */

#endif
