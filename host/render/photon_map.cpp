#include "render/photon_map.h"

#include <algorithm>
#include <cmath>

#include "render/device_scene.h"
#include "render/merge_radius.h"
#include "scene/shape_bounds.h"

namespace spectrace {

double PhotonMapSize::bytes() const {
    return static_cast<double>(capacity()) * sizeof(StPhoton) +
           static_cast<double>(entries + 1 + capacity() + work_items) * sizeof(cl_uint) + sizeof(StPhotonGrid);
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

PhotonMapSize photon_map_size(std::uint32_t light_paths, int lane_groups, bool packets) {
    PhotonMapSize s;
    s.work_items = static_cast<std::size_t>(light_paths) * static_cast<std::size_t>(lane_groups);
    s.slots_per_item = packets ? 34 : 1;
    s.entries = entries_for(s.capacity());
    return s;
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

cl::Kernel grid_kernel(const cl::Program& program, const char* name, const cl::Buffer& photons, const cl::Buffer& grid,
                       const cl::Buffer& cells, const cl::Buffer& counts, std::size_t work_items) {
    cl::Kernel k(program, name);
    k.setArg(ST_PHOTON_GRID_ARG_photons, photons);
    k.setArg(ST_PHOTON_GRID_ARG_photon_grid, grid);
    k.setArg(ST_PHOTON_GRID_ARG_photon_cells, cells);
    k.setArg(ST_PHOTON_GRID_ARG_photon_counts, counts);
    k.setArg(ST_PHOTON_GRID_ARG_work_items, static_cast<cl_uint>(work_items));
    return k;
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
    : queue_(device.queue()), size_(size), radius_pixels_(merge_radius_pixels), pixel_size_(pixel_size(packed.frame)),
      reference_distance_(reference_distance) {
    const cl::Context& ctx = device.context();
    photons_ = cl::Buffer(ctx, CL_MEM_READ_WRITE, std::max<std::size_t>(1, size_.capacity()) * sizeof(StPhoton));
    grid_ = cl::Buffer(ctx, CL_MEM_READ_WRITE, sizeof(StPhotonGrid));
    cells_ = cl::Buffer(ctx, CL_MEM_READ_WRITE, (size_.entries + 1 + size_.capacity()) * sizeof(cl_uint));
    counts_ = cl::Buffer(ctx, CL_MEM_READ_WRITE, std::max<std::size_t>(1, size_.work_items) * sizeof(cl_uint));
    const std::size_t w = size_.work_items;
    count_ = grid_kernel(light_program, "photon_grid_count", photons_, grid_, cells_, counts_, w);
    scan_ = grid_kernel(light_program, "photon_grid_scan", photons_, grid_, cells_, counts_, w);
    fill_ = grid_kernel(light_program, "photon_grid_fill", photons_, grid_, cells_, counts_, w);
}

void PhotonMap::bind(cl::Kernel& kernel) const {
    kernel.setArg(ST_ARG_photons, photons_);
    kernel.setArg(ST_ARG_photon_grid, grid_);
    kernel.setArg(ST_ARG_photon_cells, cells_);
    kernel.setArg(ST_ARG_photon_counts, counts_);
}

void PhotonMap::begin_pass(std::uint32_t sample) {
    const double per_distance = merge_radius(radius_pixels_, sample) * pixel_size_;
    StPhotonGrid& g = pass_ = StPhotonGrid{};  // a member: the write below does not block
    g.cell_size = static_cast<float>(per_distance * reference_distance_);
    g.inv_cell_size = 1.0f / g.cell_size;
    g.radius_per_distance = static_cast<float>(per_distance);
    g.max_radius = 4 * g.cell_size;
    g.table_mask = static_cast<cl_uint>(kMinEntries - 1);  // until build() knows the photons
    g.slots_per_item = static_cast<cl_uint>(size_.slots_per_item);
    queue_.enqueueWriteBuffer(grid_, CL_FALSE, 0, sizeof(g), &pass_);
    queue_.enqueueFillBuffer(counts_, cl_uint{0}, 0, std::max<std::size_t>(1, size_.work_items) * sizeof(cl_uint));
}

void PhotonMap::build() {
    queue_.enqueueReadBuffer(grid_, CL_TRUE, 0, sizeof(pass_), &pass_);  // the pass's counts
    totals_.stored += pass_.stored;
    totals_.dropped += pass_.dropped;
    const std::size_t entries = entries_for(pass_.stored);
    pass_.table_mask = static_cast<cl_uint>(entries - 1);
    queue_.enqueueWriteBuffer(grid_, CL_FALSE, 0, sizeof(pass_), &pass_);
    queue_.enqueueFillBuffer(cells_, cl_uint{0}, 0, (entries + 1) * sizeof(cl_uint));
    const cl::NDRange items(std::max<std::size_t>(1, size_.work_items));
    if (pass_.stored > 0) {
        queue_.enqueueNDRangeKernel(count_, cl::NullRange, items);
        queue_.enqueueNDRangeKernel(scan_, cl::NullRange, cl::NDRange(1));
        queue_.enqueueNDRangeKernel(fill_, cl::NullRange, items);
    }
}

void PhotonMap::warm_up() {
    begin_pass(0);  // no photons: every work-item returns
    const cl::NDRange items(std::max<std::size_t>(1, size_.work_items));
    queue_.enqueueNDRangeKernel(count_, cl::NullRange, items);
    queue_.enqueueNDRangeKernel(scan_, cl::NullRange, cl::NDRange(1));
    queue_.enqueueNDRangeKernel(fill_, cl::NullRange, items);
    queue_.finish();
}

}  // namespace spectrace
