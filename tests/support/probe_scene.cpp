#include "probe_scene.h"

#include "render/progressive_sequence.h"

namespace spectrace::support {

ProbeScene::ProbeScene(const Scene& scene, const std::vector<float>& wavelengths, bool fp64)
    : packed_(pack_scene(scene, 1, ST_LANES_PER_GROUP)) {
    packed_.tabulate_spectra(WavelengthLanes(380, 780, 16), wavelengths.data(), table_);
    program_ = device().build("probes.cl", Features::generic(1, fp64).build_options()).program;
    scene_ = std::make_unique<DeviceScene>(device().context(), packed_, ST_LANES_PER_GROUP, std::vector<float>{1.f});
    scene_->upload_spectra(device().queue(), table_);
    placeholder_ = cl::Buffer(device().context(), CL_MEM_READ_WRITE, sizeof(cl_long) * ST_LANES_PER_GROUP);
}

cl::Kernel ProbeScene::kernel(const char* name) { return cl::Kernel(program_, name); }

int ProbeScene::bind_scene(cl::Kernel& k) {
    scene_->bind(k);
    for (cl_uint arg : {ST_ARG_accum, ST_ARG_splats, ST_ARG_counters, ST_ARG_batches, ST_ARG_xyz_rows, ST_ARG_sampling}) k.setArg(arg, placeholder_);
    k.setArg(ST_ARG_sample_index, static_cast<cl_uint>(0));
    k.setArg(ST_ARG_subpixel, cl_float2{{0.5f, 0.5f}});
    return ST_RENDER_ARG_COUNT;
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
    return sample_wavelengths(WavelengthLanes(min_nm, max_nm, 16), 0, 1, false);
}

Scene empty_scene() {
    return scene_from_json(R"({"camera": {"position": [0, 0, 1], "look_at": [0, 0, 0]}, "materials": {}, "shapes": []})");
}

void push_ray(std::vector<float>& origins, std::vector<float>& directions, Vec3 origin, Vec3 direction) {
    origins.insert(origins.end(), {float(origin.x), float(origin.y), float(origin.z), 0.f});
    directions.insert(directions.end(), {float(direction.x), float(direction.y), float(direction.z), 0.f});
}

}  // namespace spectrace::support
