#include "render/aov_pass.h"

#include <algorithm>
#include <array>

#include "render/progressive_sequence.h"
#include "shared/layout.h"
#include "spectral/cie.h"

namespace spectrace {

std::vector<float> albedo_rows(const WavelengthLanes& bins, const std::vector<float>& nm, bool jitter) {
    const auto weights = jitter ? bins.sampled_xyz_weights(nm) : bins.lane_xyz_weights();
    const std::size_t lanes = weights.size(), traced = bins.active().size();
    // Each channel over the sampled white's own: a pass's lanes sum the D65 white to
    // (1.028, 0.988, 1.033) of its X, Y and Z, a different tint each pass. Scaled to the white
    // the working spaces' matrices map to (1, 1, 1), a reflectance of 1 reads exactly white.
    const std::array<double, 3> white = cie::linear_rec709_to_xyz({1, 1, 1});
    std::array<double, 3> sampled{0, 0, 0};
    for (std::size_t l = 0; l < traced; ++l)
        for (std::size_t c = 0; c < 3; ++c) sampled[c] += weights[l][c] * cie::d65_at(nm[l]);
    std::vector<float> rows(3 * lanes, 0.f);
    if (!(sampled[0] > 0 && sampled[1] > 0 && sampled[2] > 0)) return rows;
    for (std::size_t l = 0; l < traced; ++l)
        for (std::size_t c = 0; c < 3; ++c)
            rows[c * lanes + l] = static_cast<float>(weights[l][c] * cie::d65_at(nm[l]) * white[c] / sampled[c]);
    return rows;
}

std::vector<float> render_aovs(DeviceSession& device, const cl::Program& program, const DeviceScene& scene,
                               const DeviceFilm& film, const PackedScene& packed, const WavelengthLanes& bins,
                               std::uint32_t seed, bool jitter, std::size_t pixels) {
    cl::CommandQueue& queue = device.queue();
    cl::Kernel kernel(program, "render_aov");
    scene.bind(kernel);
    film.bind(kernel, 0);
    std::vector<float> aov(pixels * ST_AOV_FLOATS, 0.f);
    for (std::size_t p = 0; p < pixels; ++p) aov[p * ST_AOV_FLOATS + 6] = ST_AOV_NO_DEPTH;
    cl::Buffer out(device.context(), CL_MEM_READ_WRITE | CL_MEM_COPY_HOST_PTR, aov.size() * sizeof(float), aov.data());
    std::vector<float> table;
    for (int s = 0; s < kAovPasses; ++s) {
        const auto sample = static_cast<std::uint32_t>(s);
        const std::vector<float> nm = sample_wavelengths(bins, sample, seed, jitter);
        packed.tabulate_spectra(bins, nm.data(), table);
        scene.upload_spectra(queue, table);
        const cl::Buffer rows = input_buffer(device.context(), albedo_rows(bins, nm, jitter));
        const std::array<float, 2> position = subpixel_position(sample, seed);
        kernel.setArg(ST_ARG_sample_index, static_cast<cl_uint>(s));
        kernel.setArg(ST_ARG_subpixel, cl_float2{{position[0], position[1]}});
        kernel.setArg(ST_AOV_ARG_albedo_rows, rows);
        kernel.setArg(ST_AOV_ARG_aov, out);
        queue.enqueueNDRangeKernel(kernel, cl::NullRange, cl::NDRange(padded_global_size(pixels)), cl::NDRange(kLocalSize));
        queue.finish();
    }
    queue.enqueueReadBuffer(out, CL_TRUE, 0, aov.size() * sizeof(float), aov.data());
    for (std::size_t p = 0; p < pixels; ++p)
        for (int k = 0; k < 6; ++k) aov[p * ST_AOV_FLOATS + k] /= kAovPasses;
    // The mean of unit normals is shorter than 1 where a pixel straddles an edge: renormalised.
    for (std::size_t p = 0; p < pixels; ++p) {
        float* n = &aov[p * ST_AOV_FLOATS + 3];
        const float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        if (len > 0) for (int k = 0; k < 3; ++k) n[k] /= len;
    }
    return aov;
}

}  // namespace spectrace
