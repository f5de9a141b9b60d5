#include "render/device_scene.h"

#include <algorithm>

namespace spectrace {

DeviceScene::DeviceScene(const cl::Context& ctx, const PackedScene& packed, int lanes, const std::vector<float>& light_cdf) {
    auto& b = buffers_;
    b[ST_ARG_frame] = cl::Buffer(ctx, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, sizeof(StFrame), const_cast<StFrame*>(&packed.frame));
    b[ST_ARG_shapes] = input_buffer(ctx, packed.shapes);
    b[ST_ARG_materials] = input_buffer(ctx, packed.materials);
    b[ST_ARG_lights] = input_buffer(ctx, packed.point_lights);
    const std::size_t rows = std::max<std::size_t>(1, packed.spectra.size());
    b[ST_ARG_spectra] = cl::Buffer(ctx, CL_MEM_READ_ONLY,
                                   std::max<std::size_t>(1, packed.frame.wavelength_sets) * rows * static_cast<std::size_t>(lanes) * sizeof(float));
    b[ST_ARG_planes] = input_buffer(ctx, packed.planes);
    b[ST_ARG_triangles] = input_buffer(ctx, packed.triangles);
    b[ST_ARG_attributes] = input_buffer(ctx, packed.attributes);
    b[ST_ARG_nodes] = input_buffer(ctx, packed.bvh_nodes);
    b[ST_ARG_blocks] = input_buffer(ctx, packed.triangle_blocks);
    b[ST_ARG_shape_blocks] = input_buffer(ctx, packed.shape_blocks);
    b[ST_ARG_emitters] = input_buffer(ctx, packed.emitters);
    b[ST_ARG_shape_emitter] = input_buffer(ctx, packed.shape_emitter);
    b[ST_ARG_beams] = input_buffer(ctx, packed.beam_lights);
    b[ST_ARG_light_cdf] = input_buffer(ctx, light_cdf);
    b[ST_ARG_environment] = input_buffer(ctx, packed.environment);
    b[ST_ARG_textures] = input_buffer(ctx, packed.textures);
    // Photon merging's buffers are the pass's (render/photon_map.h binds them over these
    // placeholders, which kernels without merging never read).
    b[ST_ARG_photons] = input_buffer(ctx, std::vector<StPhoton>{});
    b[ST_ARG_photon_grid] = input_buffer(ctx, std::vector<StPhotonGrid>{});
    b[ST_ARG_photon_cells] = input_buffer(ctx, std::vector<cl_uint>(2));
}

void DeviceScene::bind(cl::Kernel& kernel) const { bind_frame(kernel, buffers_[ST_ARG_frame]); }

void DeviceScene::bind_frame(cl::Kernel& kernel, const cl::Buffer& frame) const {
    for (cl_uint i = 0; i < ST_RENDER_ARG_COUNT; ++i)
        if (buffers_[i]()) kernel.setArg(i, i == ST_ARG_frame ? frame : buffers_[i]);
}

void DeviceScene::upload_spectra(cl::CommandQueue& queue, const std::vector<float>& table) const {
    queue.enqueueWriteBuffer(buffers_[ST_ARG_spectra], CL_TRUE, 0, table.size() * sizeof(float), table.data());
}

}  // namespace spectrace
