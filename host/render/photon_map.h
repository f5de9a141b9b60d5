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

// Room for a pass's photons, shared by the light work-items (particles x lane groups): a particle
// leaves a photon at each scattering vertex after a specular first bend, most of them none. A run
// of the first pass's particles sizes it (PhotonMap::fit_to_pass), and a pass that still fills it
// makes room for the next (PhotonMap::build). Before the render, the memory estimate guesses
// kPhotonsPerItem (kPhotonsPerPacketItem with dispersion packets: a split's 16 rays each leave
// their own) a work-item (photon_map_size). The hash table has a power of two entries, at most
// about one per slot; each pass uses about one per photon stored.
struct PhotonMapSize {
    static constexpr std::size_t kPhotonsPerItem = 4, kPhotonsPerPacketItem = 34;
    std::size_t capacity = 0;  // photons
    std::size_t entries = 0;
    double bytes() const;
};
PhotonMapSize photon_map_size(std::uint32_t light_paths, int lane_groups, bool packets);
PhotonMapSize photon_map_of_capacity(std::size_t photons);

// What the render's passes did: photons stored, and photons dropped for want of room (a bias,
// reported; not among the stored; the buffer grows for the passes after).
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
    // Before the pass of global sample index `sample`: its radius, an empty buffer and grid. True
    // where the buffers are new (sized again since the last pass): bind the kernels again.
    bool begin_pass(std::uint32_t sample);
    // After the light part's kernel: the grid over the pass's photons.
    void build();
    // After a light kernel run only to see how many photons a pass leaves: room for them and a
    // quarter more from the next pass on (smaller or larger than now).
    void fit_to_pass();
    // Launches the grid kernels once over nothing (PoCL compiles work-group functions on first launch).
    void warm_up();
    const PhotonTotals& totals() const { return totals_; }

private:
    void allocate(PhotonMapSize size);
    void launch_grid_kernels(std::size_t photons);

    const cl::Context& context_;
    cl::CommandQueue& queue_;
    PhotonMapSize size_;
    std::size_t wanted_capacity_ = 0, max_capacity_ = 0;  // for the next pass; what one buffer may hold
    bool moved_ = false;                                  // new buffers since the last begin_pass
    double radius_pixels_, pixel_size_, reference_distance_;
    cl::Buffer photons_, grid_, cells_;
    cl::Kernel count_, scan_, fill_;
    StPhotonGrid pass_{};  // the pass's parameters, as written
    PhotonTotals totals_;
};

// The distance at which a pixel's footprint sets the grid's cells: from the camera to the centre
// of the scene's bounded shapes, at least their bounding radius (1 without any).
double photon_reference_distance(const Scene& scene);

}  // namespace spectrace
