#include "probe_scene.h"

namespace spectrace::support {

ProbeScene::ProbeScene(const Scene& scene, const std::vector<float>& wavelengths, bool fp64)
    : packed_(pack_scene(scene, 1, 1)) {
    packed_.tabulate_spectra(SpectralBins(380, 780, 16), wavelengths.data(), table_);
    program_ = device().build("probes.cl", Features::generic(1, fp64).build_options()).program;
    std::vector<StFrame> frame{packed_.frame};
    scene_ = {input(frame), input(packed_.shapes), input(packed_.materials), input(packed_.point_lights),
              input(table_), input(packed_.planes), input(packed_.triangles), input(packed_.normals),
              input(packed_.bvh_nodes)};
}

cl::Kernel ProbeScene::kernel(const char* name) { return cl::Kernel(program_, name); }

int ProbeScene::bind_scene(cl::Kernel& k) {
    for (std::size_t i = 0; i < scene_.size(); ++i) k.setArg(static_cast<cl_uint>(i), scene_[i]);
    return static_cast<int>(scene_.size());
}

cl::Buffer ProbeScene::output(std::size_t floats) {
    keep_.emplace_back(device().context(), CL_MEM_WRITE_ONLY, floats * sizeof(float));
    return keep_.back();
}

std::vector<float> ProbeScene::run(cl::Kernel& k, std::size_t global, const cl::Buffer& out, std::size_t floats) {
    device().queue().enqueueNDRangeKernel(k, cl::NullRange, cl::NDRange(global));
    std::vector<float> got(floats);
    device().queue().enqueueReadBuffer(out, CL_TRUE, 0, floats * sizeof(float), got.data());
    return got;
}

std::vector<float> centre_wavelengths(double min_nm, double max_nm) {
    return SpectralBins(min_nm, max_nm, 16).wavelength_schedule(1, 1, false);
}

}  // namespace spectrace::support
