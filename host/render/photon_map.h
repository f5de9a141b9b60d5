// Hybrid's photon merging on the device (kernels/photon_grid.cl): the pass's photon buffer, its
// hash grid and the grid's parameters. Before each pass the grid's parameters go up (the pass's
// radius, render/merge_radius.h); after the light part's kernel the grid is built by three
// kernels, with no photon leaving the device; the camera part then gathers from it.
#pragma once

#include <cstdint>

#include "device/device_session.h"
#include "render/packed_scene.h"
#include "shared/layout.h"

namespace spectrace {

// Room for a pass's photons: each light work-item (a particle's lane group) has its own slots, one
// (a particle leaves a photon at its first scattering vertex only), and with dispersion packets 34
// (each split's 16 rays and the shared branch reflected there, twice: glass-of-water's particles
// split at the glass and again at the water, and at 18 slots dropped 0.05 % of its photons). The
// hash table has a power of two entries, at most about one per slot; each pass uses about one per
// photon stored.
struct PhotonMapSize {
    std::size_t work_items = 0;  // particles x lane groups
    std::size_t slots_per_item = 0;
    std::size_t entries = 0;
    std::size_t capacity() const { return work_items * slots_per_item; }
    double bytes() const;
};
PhotonMapSize photon_map_size(std::uint32_t light_paths, int lane_groups, bool packets);

// What the render's passes did: photons stored, and photons dropped for want of room (a bias,
// reported; not among the stored).
struct PhotonTotals {
    std::uint64_t stored = 0, dropped = 0;
};

class PhotonMap {
public:
    // `light_program`: the light part's, which has the grid kernels; `merge_radius_pixels`: r_1.
    PhotonMap(DeviceSession& device, const cl::Program& light_program, const PackedScene& packed, PhotonMapSize size,
              double merge_radius_pixels, double reference_distance);
    // Sets a render kernel's photon arguments.
    void bind(cl::Kernel& kernel) const;
    // Before the pass of global sample index `sample`: its radius, an empty buffer and grid.
    void begin_pass(std::uint32_t sample);
    // After the light part's kernel: the grid over the pass's photons.
    void build();
    // Launches the grid kernels once over nothing (PoCL compiles work-group functions on first launch).
    void warm_up();
    const PhotonTotals& totals() const { return totals_; }

private:
    cl::CommandQueue& queue_;
    PhotonMapSize size_;
    double radius_pixels_, pixel_size_, reference_distance_;
    cl::Buffer photons_, grid_, cells_, counts_;
    cl::Kernel count_, scan_, fill_;
    StPhotonGrid pass_{};  // the pass's parameters, as written
    PhotonTotals totals_;
};

// The distance at which a pixel's footprint sets the grid's cells: from the camera to the centre
// of the scene's bounded shapes, at least their bounding radius (1 without any).
double photon_reference_distance(const Scene& scene);

}  // namespace spectrace
