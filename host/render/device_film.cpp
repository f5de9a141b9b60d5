#include "render/device_film.h"

#include <algorithm>

#include "render/device_scene.h"
#include "shared/layout.h"

namespace spectrace {

namespace {

// The kernels' layout of lane weights: per wavelength set, rows X, Y, Z of one float per lane.
std::vector<float> xyz_rows(const std::vector<std::vector<std::array<float, 3>>>& per_set) {
    std::vector<float> rows;
    for (const auto& weights : per_set) {
        const std::size_t first = rows.size();
        rows.resize(first + 3 * weights.size());
        for (std::size_t l = 0; l < weights.size(); ++l)
            for (std::size_t c = 0; c < 3; ++c) rows[first + c * weights.size() + l] = weights[l][c];
    }
    return rows;
}

}  // namespace

DeviceFilm::DeviceFilm(DeviceSession& device, const WavelengthLanes& bins, std::size_t pixels, std::size_t work_items,
           const cl::Program* light_program, std::uint32_t light_paths, int wavelength_sets, int stokes_planes)
    : queue_(device.queue()), bins_(bins), pixels_(pixels), plane_floats_(pixels * static_cast<std::size_t>(bins.lanes())),
      accum_floats_(plane_floats_ * static_cast<std::size_t>(stokes_planes)), work_items_(work_items),
      splats_on_(light_program != nullptr) {
    const cl::Context& ctx = device.context();
    half_a_ = cl::Buffer(ctx, CL_MEM_READ_WRITE, accum_floats_ * sizeof(float));
    half_b_ = cl::Buffer(ctx, CL_MEM_READ_WRITE, accum_floats_ * sizeof(float));
    batches_ = cl::Buffer(ctx, CL_MEM_READ_WRITE, ST_BATCHES * pixels * 3 * sizeof(float));
    counters_ = cl::Buffer(ctx, CL_MEM_READ_WRITE, work_items_ * sizeof(StCounters));
    // Only light tracing splats; the other kernels get a one-element placeholder.
    splats_ = cl::Buffer(ctx, CL_MEM_READ_WRITE, splats_on_ ? accum_floats_ * sizeof(cl_long) : sizeof(cl_long));
    xyz_rows_ = input_buffer(ctx, xyz_rows(std::vector<std::vector<std::array<float, 3>>>(
                                      static_cast<std::size_t>(std::max(1, wavelength_sets)), bins.lane_xyz_weights())));
    const std::vector<std::uint8_t> every_pixel(std::max<std::size_t>(1, pixels), 1);
    sampling_ = input_buffer(ctx, every_pixel);
    if (splats_on_) {
        const float scale = static_cast<float>(1.0 / (ST_SPLAT_SCALE * static_cast<double>(light_paths)));
        move_splats_ = cl::Kernel(*light_program, "splats_to_accumulator");
        move_splats_.setArg(ST_TO_ACCUMULATOR_ARG_splats, splats_);
        move_splats_.setArg(ST_TO_ACCUMULATOR_ARG_scale, scale);
        splats_to_batch_ = cl::Kernel(*light_program, "splats_to_batch");
        splats_to_batch_.setArg(ST_TO_BATCH_ARG_splats, splats_);
        splats_to_batch_.setArg(ST_TO_BATCH_ARG_batches, batches_);
        splats_to_batch_.setArg(ST_TO_BATCH_ARG_xyz_rows, xyz_rows_);
        splats_to_batch_.setArg(ST_TO_BATCH_ARG_lanes, static_cast<cl_uint>(bins.lanes()));
        splats_to_batch_.setArg(ST_TO_BATCH_ARG_scale, scale);
    }
}

void DeviceFilm::bind(cl::Kernel& kernel, int sample) const {
    kernel.setArg(ST_ARG_accum, sample % 2 == 0 ? half_a_ : half_b_);
    kernel.setArg(ST_ARG_splats, splats_);
    kernel.setArg(ST_ARG_counters, counters_);
    kernel.setArg(ST_ARG_batches, batches_);
    kernel.setArg(ST_ARG_xyz_rows, xyz_rows_);
    kernel.setArg(ST_ARG_sampling, sampling_);
}

void DeviceFilm::set_xyz_weights(const std::vector<std::vector<std::array<float, 3>>>& per_set) {
    const std::vector<float> rows = xyz_rows(per_set);
    queue_.enqueueWriteBuffer(xyz_rows_, CL_TRUE, 0, rows.size() * sizeof(float), rows.data());
}

void DeviceFilm::set_sampling(const std::vector<std::uint8_t>& sampling) {
    queue_.enqueueWriteBuffer(sampling_, CL_TRUE, 0, sampling.size(), sampling.data());
}

void DeviceFilm::launch_splat_moves(std::size_t pixels, int sample) {
    splats_to_batch_.setArg(ST_TO_BATCH_ARG_pixels, static_cast<cl_uint>(pixels));
    splats_to_batch_.setArg(ST_TO_BATCH_ARG_batch_index, static_cast<cl_uint>(sample % ST_BATCHES));
    queue_.enqueueNDRangeKernel(splats_to_batch_, cl::NullRange, cl::NDRange(padded_global_size(pixels_)),
                                cl::NDRange(kLocalSize));
    move_splats_.setArg(ST_TO_ACCUMULATOR_ARG_accum, sample % 2 == 0 ? half_a_ : half_b_);
    // Every plane (S0, and S1..S3 with polarised output); the batches take S0's alone.
    move_splats_.setArg(ST_TO_ACCUMULATOR_ARG_count,
                        static_cast<cl_uint>(pixels * static_cast<std::size_t>(bins_.lanes() * stokes_planes())));
    queue_.enqueueNDRangeKernel(move_splats_, cl::NullRange, cl::NDRange(padded_global_size(accum_floats_)),
                                cl::NDRange(kLocalSize));
}

void DeviceFilm::move_splats(int sample) { launch_splat_moves(pixels_, sample); }

void DeviceFilm::warm_up() {
    if (splats_on_) launch_splat_moves(0, 0);
}

void DeviceFilm::clear() {
    if (splats_on_) queue_.enqueueFillBuffer(splats_, static_cast<cl_long>(0), 0, accum_floats_ * sizeof(cl_long));
    queue_.enqueueFillBuffer(half_a_, 0.f, 0, accum_floats_ * sizeof(float));
    queue_.enqueueFillBuffer(half_b_, 0.f, 0, accum_floats_ * sizeof(float));
    queue_.enqueueFillBuffer(batches_, 0.f, 0, ST_BATCHES * pixels_ * 3 * sizeof(float));
    queue_.enqueueFillBuffer(counters_, static_cast<st_u32>(0), 0, work_items_ * sizeof(StCounters));
}

FilmSums DeviceFilm::take_sums() {
    fold();
    FilmSums s;
    s.lanes = bins_.lanes();
    s.lane_sums = std::move(folded_);
    s.batch_sums = std::move(folded_batches_);
    folded_.clear();
    folded_batches_.clear();
    return s;
}

void DeviceFilm::read_batches(std::vector<float>& out) {
    out.resize(ST_BATCHES * pixels_ * 3);
    queue_.enqueueReadBuffer(batches_, CL_TRUE, 0, out.size() * sizeof(float), out.data());
    if (!folded_batches_.empty())
        for (std::size_t i = 0; i < out.size(); ++i) out[i] = static_cast<float>(folded_batches_[i] + out[i]);
}

void DeviceFilm::fold() {
    const std::size_t bytes = accum_floats_ * sizeof(float);
    if (folded_.empty()) folded_.assign(accum_floats_, 0.0);
    // The batches too: their float sums would stall the same way.
    std::vector<float> batches(ST_BATCHES * pixels_ * 3);
    queue_.enqueueReadBuffer(batches_, CL_TRUE, 0, batches.size() * sizeof(float), batches.data());
    if (folded_batches_.empty()) folded_batches_.assign(batches.size(), 0.0);
    for (std::size_t i = 0; i < batches.size(); ++i) folded_batches_[i] += batches[i];
    queue_.enqueueFillBuffer(batches_, 0.f, 0, batches.size() * sizeof(float));
    const auto* a = static_cast<const float*>(queue_.enqueueMapBuffer(half_a_, CL_TRUE, CL_MAP_READ, 0, bytes));
    const auto* b = static_cast<const float*>(queue_.enqueueMapBuffer(half_b_, CL_TRUE, CL_MAP_READ, 0, bytes));
    for (std::size_t i = 0; i < accum_floats_; ++i) folded_[i] += double(a[i]) + double(b[i]);
    queue_.enqueueUnmapMemObject(half_a_, const_cast<float*>(a));
    queue_.enqueueUnmapMemObject(half_b_, const_cast<float*>(b));
    queue_.enqueueFillBuffer(half_a_, 0.f, 0, bytes);
    queue_.enqueueFillBuffer(half_b_, 0.f, 0, bytes);
    queue_.finish();
}

CounterTotals DeviceFilm::counters() {
    std::vector<StCounters> counts(work_items_);
    queue_.enqueueReadBuffer(counters_, CL_TRUE, 0, counts.size() * sizeof(StCounters), counts.data());
    CounterTotals t;
    for (const auto& c : counts) {
        t.rays += c.rays;
        t.nonfinite += c.nonfinite;
        t.dropped += c.dropped;
        t.splits += c.splits;
        t.split_rays += c.split_rays;
        t.visible_points += c.visible_points;
    }
    return t;
}

void DeviceFilm::resolve(int samples, const std::vector<int>& counts, std::vector<float>& spectral, std::vector<float>& lines,
                         std::vector<float>& xyz, std::vector<StokesImage>* stokes) {
    // Map rather than copy the halves: on a CPU device that is free, and a 1080p, 64-bin render
    // would otherwise hold two more 0.5 GB copies.
    const std::size_t lanes = static_cast<std::size_t>(bins_.lanes());
    const std::size_t bytes = accum_floats_ * sizeof(float);
    const auto* a = static_cast<const float*>(queue_.enqueueMapBuffer(half_a_, CL_TRUE, CL_MAP_READ, 0, bytes));
    const auto* b = static_cast<const float*>(queue_.enqueueMapBuffer(half_b_, CL_TRUE, CL_MAP_READ, 0, bytes));
    std::vector<float> batches;
    read_batches(batches);
    // Plane k's (S0, or S1..S3 with polarised output) mean of lane l at pixel p.
    auto mean = [&](int k, std::size_t p, std::size_t l) {
        const int n = counts.empty() ? samples : counts[p];
        const std::size_t i = static_cast<std::size_t>(k) * plane_floats_ + p * lanes + l;
        return (a[i] + b[i]) * (1.0f / static_cast<float>(n));
    };
    resolve_images(
        bins_, pixels_, [&](std::size_t p, std::size_t l) { return mean(0, p, l); },
        [&](std::size_t p, int c) {
            const int n = counts.empty() ? samples : counts[p];
            double sum = 0;
            for (int batch = 0; batch < ST_BATCHES; ++batch)
                sum += batches[(static_cast<std::size_t>(batch) * pixels_ + p) * 3 + static_cast<std::size_t>(c)];
            return static_cast<float>(sum / n);
        },
        spectral, lines, xyz);
    resolve_stokes(bins_, pixels_, stokes_planes(), mean, stokes);
    queue_.enqueueUnmapMemObject(half_a_, const_cast<float*>(a));
    queue_.enqueueUnmapMemObject(half_b_, const_cast<float*>(b));
    queue_.finish();
}

}  // namespace spectrace
