// How much memory a render needs, worked out before anything is allocated, so that an image too
// large for the device or the machine is refused up front with the numbers instead of failing
// half-way with a bare clCreateBuffer error (or swapping the machine to a halt).
#pragma once

#include <cstdint>
#include <string>

#include "render/kernel_plan.h"
#include "scene/scene.h"

namespace spectrace {

struct MemoryEstimate {
    double device_bytes = 0;   // every device buffer: half-images, batches, splats, counters, scene, spectra
    double largest_buffer = 0; // the largest single one (OpenCL limits each allocation)
    double host_bytes = 0;     // the host's own: the estimator, the resolved images, the file's pixels
    double photon_bytes = 0;   // of the device's, photon merging's photons and grid (included above)
};

MemoryEstimate estimate_memory(const Scene& scene, const KernelPlan& plan, int spp);

// The image textures' device buffer (kernels/shared/layout.h): a record per use, 16 bytes a
// texel of each image once.
double texture_buffer_bytes(const Scene& scene);

// The machine's physical memory in bytes (0 if unknown).
double physical_memory_bytes();

// What a device offers: CL_DEVICE_GLOBAL_MEM_SIZE, CL_DEVICE_MAX_MEM_ALLOC_SIZE, and whether its
// memory is the host's (a CPU device: then device and host needs add up).
struct DeviceMemory {
    double global_bytes = 0, max_alloc_bytes = 0;
    bool shares_host_memory = false;
};

// Throws InputError (naming the scene's /film) when the estimate exceeds what there is.
void check_memory(const Scene& scene, const MemoryEstimate& need, const DeviceMemory& device);

std::string format_bytes(double bytes);

}  // namespace spectrace
