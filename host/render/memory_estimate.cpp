#include "render/memory_estimate.h"

#include <algorithm>
#include <set>

#include <fmt/format.h>
#include <unistd.h>

#include "render/packed_scene.h"
#include "render/pass_loop.h"
#include "render/photon_map.h"
#include "shared/layout.h"
#include "util/errors.h"

namespace spectrace {

// The wide BVH per triangle: a block per leaf of up to eight (about five on average) and a node per
// seven or so leaves.
constexpr double wide_bvh_bytes_per_triangle = (sizeof(StTriangleBlock) + sizeof(StWideNode) / 6.0) / 5.0;

MemoryEstimate estimate_memory(const Scene& scene, const KernelPlan& plan, int spp) {
    const double pixels = static_cast<double>(scene.film.width) * scene.film.height;
    const double lanes = plan.bins.lanes(), groups = plan.bins.lane_groups(), bins = plan.bins.count();
    MemoryEstimate m;
    const double planes = plan.features.polarised_output ? 4 : 1;  // S0, or S0..S3 (device_film.h)
    const double half = planes * pixels * lanes * sizeof(float);                          // device_film.cpp
    const double splats = plan.light_tracing() ? planes * pixels * lanes * sizeof(std::int64_t) : 0;
    const double counters = pixels * groups * sizeof(StCounters);
    double triangles = 0;
    for (const Shape& s : scene.shapes) triangles += static_cast<double>(s.mesh.triangles.size());
    const double geometry = static_cast<double>(scene.shapes.size()) * (sizeof(StShape) + sizeof(StShapeBlock)) +
                            triangles * (sizeof(StTriangle) + 12 * sizeof(float) + wide_bvh_bytes_per_triangle);
    const double batches = ST_BATCHES * pixels * 3 * sizeof(float);
    // The spectrum table, one per wavelength set (packed_scene.cpp): at most four rows per
    // material, two per medium, one per light and for the background and ambient terms.
    const double rows = 4.0 * static_cast<double>(scene.materials.size()) + 2.0 * static_cast<double>(scene.media.size()) +
                        static_cast<double>(scene.point_lights.size() + scene.beam_lights.size()) + 2;
    const double spectra = wavelength_sets(scene) * rows * lanes * sizeof(float);
    // The environment map: its texels and sampling CDFs on the device (layout.h), and the scene's
    // RGB copy plus the packed buffer on the host.
    double environment = 0, environment_host = 0;
    if (const auto& e = scene.environment) {
        const auto w = static_cast<std::uint32_t>(e->width), h = static_cast<std::uint32_t>(e->height);
        environment = static_cast<double>(ST_ENVIRONMENT_FLOATS(w, h)) * sizeof(float);
        environment_host = environment + static_cast<double>(e->rgb.size()) * sizeof(float);
    }
    // Textures: the device buffer, and on the host their coefficients (12 bytes a texel) and the
    // packed buffer.
    const double textures = texture_buffer_bytes(scene);
    const double textures_host = textures * (1 + 12.0 / 16);
    // Photon merging: the pass's photons and their grid (render/photon_map.h).
    const PhotonMapSize photon_map =
        plan.features.photon_merging ? photon_map_size(light_paths_per_pass(scene), plan.bins.lane_groups(), plan.features.packets())
                                     : PhotonMapSize{};
    const double photons = plan.features.photon_merging ? photon_map.bytes() : 0;
    const double photon_buffer = static_cast<double>(photon_map.capacity) * sizeof(StPhoton);
    m.device_bytes = 2 * half + splats + counters + batches + geometry + spectra + environment + textures + photons;
    m.largest_buffer = std::max({half, splats, counters, batches, geometry, spectra, environment, textures, photon_buffer});
    m.photon_bytes = photons;
    // Host: the batches' read-back and the estimator's per-pixel doubles, the resolved spectral
    // and XYZ images, and the file's pixels with their encoded copy (spectral EXR: 3 + bins
    // channels). Nothing grows with the sample count: positions are made per pass.
    const double estimator = batches + pixels * 3 * 4 * sizeof(double);
    const double resolved = pixels * (planes * bins + 3) * sizeof(float);
    const double file = 2 * pixels * (3 + planes * bins) * sizeof(float);
    m.host_bytes = estimator + resolved + file + spectra + environment_host + textures_host;  // the table is made on the host each pass
    // Past kFoldSamplesPerHalf samples per half the halves are folded into double on the host. A
    // render without a sample cap (a time or error budget) allocates that only if it gets there.
    if (spp > 2 * kFoldSamplesPerHalf && spp != StopRules::kNoSampleCap) m.host_bytes += 2 * half + 2 * batches;
    return m;
}

double physical_memory_bytes() {
    const long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGE_SIZE);
    return pages > 0 && size > 0 ? static_cast<double>(pages) * static_cast<double>(size) : 0;
}

double texture_buffer_bytes(const Scene& scene) {
    std::set<const TextureImage*> images;
    for (const Texture& t : scene.textures) images.insert(t.image.get());
    double texels = 0;
    for (const TextureImage* i : images) texels += static_cast<double>(i->width) * i->height;
    return static_cast<double>(scene.textures.size()) * sizeof(StTexture) + texels * 4 * sizeof(float);
}

std::string format_bytes(double bytes) {
    if (bytes >= 1024.0 * 1024 * 1024) return fmt::format("{:.1f} GiB", bytes / (1024.0 * 1024 * 1024));
    return fmt::format("{:.1f} MiB", bytes / (1024.0 * 1024));
}

void check_memory(const Scene& scene, const MemoryEstimate& need, const DeviceMemory& device) {
    auto refuse = [&](const std::string& what) {
        throw InputError(fmt::format("{}: /film: expected an image that fits in memory ({} x {} pixels, {} bins): {}",
                                     scene.source, scene.film.width, scene.film.height, scene.spectral.bins, what));
    };
    if (device.max_alloc_bytes > 0 && need.largest_buffer > device.max_alloc_bytes)
        refuse(fmt::format("its largest device buffer needs {}, the device allows {} per buffer",
                           format_bytes(need.largest_buffer), format_bytes(device.max_alloc_bytes)));
    if (device.global_bytes > 0 && need.device_bytes > device.global_bytes)
        refuse(fmt::format("it needs {} on the device, which has {}", format_bytes(need.device_bytes),
                           format_bytes(device.global_bytes)));
    const double host = need.host_bytes + (device.shares_host_memory ? need.device_bytes : 0);
    const double ram = physical_memory_bytes();
    if (ram > 0 && host > 0.8 * ram)
        refuse(fmt::format("it needs {} of this machine's memory, which has {} (at most 80 % of it is used)",
                           format_bytes(host), format_bytes(ram)));
}

}  // namespace spectrace
