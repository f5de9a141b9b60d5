#include "render/photon_map.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "render/device_scene.h"
#include "render/merge_radius.h"
#include "scene/shape_bounds.h"

namespace spectrace {

double PhotonMapSize::bytes() const {
    return static_cast<double>(capacity) * sizeof(StPhoton) + static_cast<double>(entries + 1 + capacity) * sizeof(cl_uint) +
           sizeof(StPhotonGrid);
}

namespace {

constexpr std::size_t kMinEntries = 1024, kMaxEntries = std::size_t{1} << 24;

// The hash table's entries for `photons`: a power of two, about one per photon.
std::size_t entries_for(std::size_t photons) {
    std::size_t e = kMinEntries;
    while (e < photons && e < kMaxEntries) e *= 2;
    return e;
}

}  // namespace

PhotonMapSize photon_map_of_capacity(std::size_t photons) {
    PhotonMapSize s;
    s.capacity = std::max<std::size_t>(1, photons);
    s.entries = entries_for(s.capacity);
    return s;
}

PhotonMapSize photon_map_size(std::uint32_t light_paths, int lane_groups, bool packets) {
    const std::size_t items = static_cast<std::size_t>(light_paths) * static_cast<std::size_t>(lane_groups);
    return photon_map_of_capacity(items * (packets ? PhotonMapSize::kPhotonsPerPacketItem : PhotonMapSize::kPhotonsPerItem));
}

double photon_reference_distance(const Scene& scene) {
    std::vector<Vec3> points;
    double radius = 0;
    for (const Shape& shape : scene.shapes)
        if (const auto b = bounding_sphere(shape)) {
            points.push_back(b->centre);
            radius = std::max(radius, b->radius);
        }
    if (points.empty()) return 1;
    const BoundingSphere all = bounding_sphere(points);
    return std::max(length(all.centre - scene.camera.position), std::max(all.radius, radius));
}

namespace {

// Photons one buffer may hold: the device's largest allocation, for the photons and for the
// grid's cells (4 bytes a photon and an entry).
std::size_t max_photons(const DeviceSession& device) {
    const auto alloc = static_cast<std::size_t>(device.entry().device.getInfo<CL_DEVICE_MAX_MEM_ALLOC_SIZE>());
    return std::min<std::size_t>(alloc / sizeof(StPhoton), std::numeric_limits<cl_uint>::max() / 2);
}

// A pixel's size on the image plane at distance 1 (square pixels: the geometric mean of its sides).
double pixel_size(const StFrame& f) {
    const double h = std::hypot(f.horizontal[0], f.horizontal[1], f.horizontal[2]);
    const double v = std::hypot(f.vertical[0], f.vertical[1], f.vertical[2]);
    return std::sqrt(h * v / (static_cast<double>(std::max(1u, f.width)) * std::max(1u, f.height)));
}

}  // namespace

PhotonMap::PhotonMap(DeviceSession& device, const cl::Program& light_program, const PackedScene& packed, PhotonMapSize size,
                     double merge_radius_pixels, double reference_distance)
    : context_(device.context()), queue_(device.queue()), max_capacity_(max_photons(device)),
      radius_pixels_(merge_radius_pixels), pixel_size_(pixel_size(packed.frame)), reference_distance_(reference_distance) {
    grid_ = cl::Buffer(context_, CL_MEM_READ_WRITE, sizeof(StPhotonGrid));
    count_ = cl::Kernel(light_program, "photon_grid_count");
    scan_ = cl::Kernel(light_program, "photon_grid_scan");
    fill_ = cl::Kernel(light_program, "photon_grid_fill");
    allocate(size);
}

void PhotonMap::allocate(PhotonMapSize size) {
    size_ = size;
    wanted_capacity_ = size.capacity;
    moved_ = true;
    photons_ = cl::Buffer(context_, CL_MEM_READ_WRITE, size_.capacity * sizeof(StPhoton));
    cells_ = cl::Buffer(context_, CL_MEM_READ_WRITE, (size_.entries + 1 + size_.capacity) * sizeof(cl_uint));
    for (cl::Kernel* k : {&count_, &scan_, &fill_}) {
        k->setArg(ST_PHOTON_GRID_ARG_photons, photons_);
        k->setArg(ST_PHOTON_GRID_ARG_photon_grid, grid_);
        k->setArg(ST_PHOTON_GRID_ARG_photon_cells, cells_);
    }
}

void PhotonMap::bind(cl::Kernel& kernel) const {
    kernel.setArg(ST_ARG_photons, photons_);
    kernel.setArg(ST_ARG_photon_grid, grid_);
    kernel.setArg(ST_ARG_photon_cells, cells_);
}

bool PhotonMap::begin_pass(std::uint32_t sample) {
    if (wanted_capacity_ > size_.capacity) allocate(photon_map_of_capacity(wanted_capacity_));
    const bool moved = moved_;
    moved_ = false;
    const double per_distance = merge_radius(radius_pixels_, sample) * pixel_size_;
    StPhotonGrid& g = pass_ = StPhotonGrid{};  // a member: the write below does not block
    g.cell_size = static_cast<float>(per_distance * reference_distance_);
    g.inv_cell_size = 1.0f / g.cell_size;
    g.radius_per_distance = static_cast<float>(per_distance);
    g.max_radius = 4 * g.cell_size;
    g.table_mask = static_cast<cl_uint>(kMinEntries - 1);  // until build() knows the photons
    g.capacity = static_cast<cl_uint>(size_.capacity);
    queue_.enqueueWriteBuffer(grid_, CL_FALSE, 0, sizeof(g), &pass_);
    return moved;
}

void PhotonMap::launch_grid_kernels(std::size_t photons) {
    const cl::NDRange items(padded_global_size(std::max<std::size_t>(1, photons))), local(kLocalSize);
    queue_.enqueueNDRangeKernel(count_, cl::NullRange, items, local);
    queue_.enqueueNDRangeKernel(scan_, cl::NullRange, cl::NDRange(1));
    queue_.enqueueNDRangeKernel(fill_, cl::NullRange, items, local);
}

void PhotonMap::build() {
    queue_.enqueueReadBuffer(grid_, CL_TRUE, 0, sizeof(pass_), &pass_);  // the pass's count
    const std::size_t stored = std::min<std::size_t>(pass_.claimed, size_.capacity);
    totals_.stored += stored;
    totals_.dropped += pass_.claimed - stored;
    // Full: room for a quarter more than this pass left, from the next pass on.
    if (pass_.claimed > stored)
        wanted_capacity_ = std::min(max_capacity_, std::max(wanted_capacity_, std::size_t{pass_.claimed} / 4 * 5 + 64));
    const std::size_t entries = entries_for(stored);
    pass_.table_mask = static_cast<cl_uint>(entries - 1);
    queue_.enqueueWriteBuffer(grid_, CL_FALSE, 0, sizeof(pass_), &pass_);
    queue_.enqueueFillBuffer(cells_, cl_uint{0}, 0, (entries + 1) * sizeof(cl_uint));
    if (stored > 0) launch_grid_kernels(stored);
}

void PhotonMap::fit_to_pass() {
    queue_.enqueueReadBuffer(grid_, CL_TRUE, 0, sizeof(pass_), &pass_);
    wanted_capacity_ = std::min(max_capacity_, std::size_t{pass_.claimed} / 4 * 5 + 1024);
    if (wanted_capacity_ != size_.capacity) allocate(photon_map_of_capacity(wanted_capacity_));
}

void PhotonMap::warm_up() {
    begin_pass(0);  // no photons: every work-item returns
    launch_grid_kernels(1);
    queue_.finish();
}

}  // namespace spectrace
