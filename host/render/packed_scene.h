// The scene in the device's layout (kernels/shared/layout.h), plus the list of spectra that the
// host tabulates at each pass's lane wavelengths.
#pragma once

#include <vector>

#include "scene/scene.h"
#include "shared/layout.h"
#include "render/wavelength_lanes.h"

namespace spectrace {

struct PackedScene {
    StFrame frame{};
    std::vector<StShape> shapes;
    std::vector<StMaterial> materials;
    std::vector<StPointLight> point_lights;
    std::vector<StBeamLight> beam_lights;
    std::vector<StPlane> planes;          // faces of convex shapes
    std::vector<StTriangle> triangles;    // every mesh's triangles, in BVH leaf order
    std::vector<float> attributes;        // triangles' vertex normals and texture coordinates (StTriangle)
    std::vector<StWideNode> bvh_nodes;    // empty without triangles
    std::vector<StTriangleBlock> triangle_blocks; // the BVH's leaves (geometry/wide_bvh.h)
    std::vector<StShapeBlock> shape_blocks;       // the spheres, planes and rectangles, eight a block
    std::vector<StEmitter> emitters;      // emitting rectangles and spheres (next-event estimation)
    std::vector<st_u32> shape_emitter;    // per shape: its emitter index + 1, or 0
    std::vector<float> environment;       // the environment map: 4 floats per texel (kernels/environment.cl)
    std::vector<float> textures;          // StTexture records, then the images' texels (kernels/texture.cl)
    int skipped_triangles = 0;            // zero-area triangles removed on load
    std::vector<Spectrum> spectra;  // row i of the per-pass spectrum table
    std::vector<bool> emission;     // row i is emitted light (a line spectrum lights only its line lanes)
    st_u32 wavenumber_row = ST_NO_SPECTRUM;  // 2 pi / wavelength: one row every film shares, made on first use

    // Fills `table` (spectra.size() rows of bins.lanes() floats) with every spectrum at the given
    // lane wavelengths. On a line lane an emission row takes its lines' integrated value there
    // (continuous emitters give nothing: their light is in the bins' lanes); every other row
    // takes its value at the line. Padding lanes emit nothing and repeat the last lane otherwise.
    void tabulate_spectra(const WavelengthLanes& bins, const float* wavelengths, std::vector<float>& table) const;
};

// `lane_groups` is the groups of wavelength lanes, `used_lanes` the lanes of them that carry a wavelength (the rest pad the last group).
PackedScene pack_scene(const Scene& scene, int lane_groups, int used_lanes);

// The wavelength sets a render of the scene tabulates per pass (StFrame.wavelength_sets):
// ST_WAVELENGTH_SETS with jittered wavelengths, one at bin centres (every set would be the same).
int wavelength_sets(const Scene& scene);

// The light tracer's particles per pass (StFrame.light_paths): light_paths_per_pixel of the
// film's pixels, at least 1 and at most one per pixel (one work-item traces one).
std::uint32_t light_paths_per_pass(const Scene& scene);

// The light tracer's choice of lights, in proportion to their power over the traced bins (point
// lights 4 pi I, spots 2 pi (1 - cos outer) I, beams their area times E, area lights 2 pi A Le),
// as a CDF in the order kernels/light.cl expects: point lights, beams, then the emitting
// rectangles and spheres. In `hybrid` the light part chooses only among the lights whose light it
// owns: no area lights (the path tracer's), and no point light that cannot reach a mirror or
// glass (light_part_owns_light_of): every particle from one would be thrown away.
std::vector<float> light_selection_cdf(const Scene& scene, const PackedScene& packed, const WavelengthLanes& bins,
                                       bool hybrid);

}  // namespace spectrace
