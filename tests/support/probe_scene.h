// A packed scene on the device for the probe kernels (kernels/probes.cl): the render kernels'
// arguments bound by the renderer's own code (render/device_scene.h), and helpers for probe
// inputs and outputs.
#pragma once

#include <vector>

#include <memory>

#include "render/device_scene.h"
#include "render/features.h"
#include "render/packed_scene.h"
#include "render/wavelength_lanes.h"
#include "test_support.h"
#include "util/vec3.h"

namespace spectrace::support {

class ProbeScene {
public:
    // Packs `scene` with one lane group and tabulates its spectra at the given 16 wavelengths.
    ProbeScene(const Scene& scene, const std::vector<float>& wavelengths, bool fp64 = false);

    const PackedScene& packed() const { return packed_; }
    const std::vector<float>& table() const { return table_; }
    cl::Kernel kernel(const char* name);
    // Binds the render kernels' arguments (ST_RENDER_PARAMS); returns the index of the next argument.
    int bind_scene(cl::Kernel& k);
    template <typename T>
    cl::Buffer input(const std::vector<T>& v) {
        keep_.push_back(input_buffer(device().context(), v));  // kept: clSetKernelArg does not retain
        return keep_.back();
    }
    cl::Buffer output(std::size_t floats);
    std::vector<float> run(cl::Kernel& k, std::size_t global, const cl::Buffer& out, std::size_t floats);

private:
    PackedScene packed_;
    std::vector<float> table_;
    cl::Program program_;
    std::vector<cl::Buffer> keep_;  // clSetKernelArg does not retain buffers: keep them alive
    std::unique_ptr<DeviceScene> scene_;
    cl::Buffer placeholder_;  // the film arguments, which no probe uses
};

// A scene with nothing in it, for probes of device functions that need no geometry.
Scene empty_scene();

// Appends one probe ray to the origin and direction inputs (float4 each, as the probes read them).
void push_ray(std::vector<float>& origins, std::vector<float>& directions, Vec3 origin, Vec3 direction);

// The 16 lane wavelengths of the bin centres of `bins` bins over [min_nm, max_nm] (16 bins).
std::vector<float> centre_wavelengths(double min_nm, double max_nm);

}  // namespace spectrace::support
