#include "render/device_film.h"

#include "render/device_scene.h"
#include "shared/layout.h"

namespace spectrace {

DeviceFilm::DeviceFilm(DeviceSession& device, const WavelengthLanes& bins, std::size_t pixels, std::size_t work_items,
           const cl::Program& program, const cl::Program* light_program, std::uint32_t light_paths)
    : queue_(device.queue()), bins_(bins), pixels_(pixels),
      accum_floats_(pixels * static_cast<std::size_t>(bins.lanes())), work_items_(work_items),
      splats_on_(light_program != nullptr) {
    const cl::Context& ctx = device.context();
    half_a_ = cl::Buffer(ctx, CL_MEM_READ_WRITE, accum_floats_ * sizeof(float));
    half_b_ = cl::Buffer(ctx, CL_MEM_READ_WRITE, accum_floats_ * sizeof(float));
    counters_ = cl::Buffer(ctx, CL_MEM_READ_WRITE, work_items_ * sizeof(StCounters));
    // Only light tracing splats; the other kernels get a one-element placeholder.
    splats_ = cl::Buffer(ctx, CL_MEM_READ_WRITE, splats_on_ ? accum_floats_ * sizeof(cl_long) : sizeof(cl_long));
    const auto lane_weights = bins.lane_xyz_weights();
    std::vector<float> weights;
    for (const auto& w : lane_weights) weights.insert(weights.end(), w.begin(), w.end());
    xyz_weights_ = input_buffer(ctx, weights);
    xyz_halves_ = cl::Buffer(ctx, CL_MEM_WRITE_ONLY, pixels * 6 * sizeof(float));

    reduce_ = cl::Kernel(program, "halves_to_xyz");
    reduce_.setArg(0, half_a_);
    reduce_.setArg(1, half_b_);
    reduce_.setArg(2, xyz_weights_);
    reduce_.setArg(4, static_cast<cl_uint>(bins.lanes()));
    reduce_.setArg(5, xyz_halves_);
    if (splats_on_) {
        move_splats_ = cl::Kernel(*light_program, "splats_to_accumulator");
        move_splats_.setArg(0, splats_);
        move_splats_.setArg(2, static_cast<cl_uint>(accum_floats_));
        move_splats_.setArg(3, static_cast<float>(1.0 / (ST_SPLAT_SCALE * static_cast<double>(light_paths))));
    }
}

void DeviceFilm::bind(cl::Kernel& kernel, int sample) const {
    kernel.setArg(ST_ARG_accum, sample % 2 == 0 ? half_a_ : half_b_);
    kernel.setArg(ST_ARG_splats, splats_);
    kernel.setArg(ST_ARG_counters, counters_);
}

void DeviceFilm::move_splats(int sample) {
    move_splats_.setArg(1, sample % 2 == 0 ? half_a_ : half_b_);
    queue_.enqueueNDRangeKernel(move_splats_, cl::NullRange, cl::NDRange(padded_global_size(accum_floats_)),
                                cl::NDRange(kLocalSize));
}

void DeviceFilm::clear() {
    if (splats_on_) queue_.enqueueFillBuffer(splats_, static_cast<cl_long>(0), 0, accum_floats_ * sizeof(cl_long));
    queue_.enqueueFillBuffer(half_a_, 0.f, 0, accum_floats_ * sizeof(float));
    queue_.enqueueFillBuffer(half_b_, 0.f, 0, accum_floats_ * sizeof(float));
    queue_.enqueueFillBuffer(counters_, static_cast<st_u32>(0), 0, work_items_ * sizeof(StCounters));
}

void DeviceFilm::run_reduce(std::size_t pixels) {
    reduce_.setArg(3, static_cast<cl_uint>(pixels));
    queue_.enqueueNDRangeKernel(reduce_, cl::NullRange, cl::NDRange(padded_global_size(pixels_)), cl::NDRange(kLocalSize));
}

void DeviceFilm::warm_up() { run_reduce(0); }

void DeviceFilm::xyz_halves(std::vector<float>& a, std::vector<float>& b) {
    run_reduce(pixels_);
    halves_.resize(pixels_ * 6);
    queue_.enqueueReadBuffer(xyz_halves_, CL_TRUE, 0, halves_.size() * sizeof(float), halves_.data());
    a.resize(pixels_ * 3);
    b.resize(pixels_ * 3);
    const bool folded = !folded_xyz_.empty();
    for (std::size_t p = 0; p < pixels_; ++p)
        for (int k = 0; k < 3; ++k) {
            a[p * 3 + k] = folded ? static_cast<float>(halves_[p * 6 + k] + folded_xyz_[p * 6 + k]) : halves_[p * 6 + k];
            b[p * 3 + k] = folded ? static_cast<float>(halves_[p * 6 + 3 + k] + folded_xyz_[p * 6 + 3 + k]) : halves_[p * 6 + 3 + k];
        }
}

void DeviceFilm::fold() {
    const std::size_t lanes = static_cast<std::size_t>(bins_.lanes());
    const std::size_t bytes = accum_floats_ * sizeof(float);
    if (folded_a_.empty()) {
        folded_a_.assign(accum_floats_, 0.0);
        folded_b_.assign(accum_floats_, 0.0);
        folded_xyz_.assign(pixels_ * 6, 0.0);
    }
    const auto* a = static_cast<const float*>(queue_.enqueueMapBuffer(half_a_, CL_TRUE, CL_MAP_READ, 0, bytes));
    const auto* b = static_cast<const float*>(queue_.enqueueMapBuffer(half_b_, CL_TRUE, CL_MAP_READ, 0, bytes));
    const auto lane_xyz = bins_.lane_xyz_weights();
    for (std::size_t p = 0; p < pixels_; ++p)
        for (std::size_t l = 0; l < lanes; ++l) {
            const std::size_t i = p * lanes + l;
            folded_a_[i] += a[i];
            folded_b_[i] += b[i];
            for (int k = 0; k < 3; ++k) {
                folded_xyz_[p * 6 + k] += double(a[i]) * lane_xyz[l][k];
                folded_xyz_[p * 6 + 3 + k] += double(b[i]) * lane_xyz[l][k];
            }
        }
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
    }
    return t;
}

void DeviceFilm::resolve(int samples, std::vector<float>& spectral, std::vector<float>& xyz) {
    // Map rather than copy the halves: on a CPU device that is free, and a 1080p, 64-bin render
    // would otherwise hold two more 0.5 GB copies.
    const std::size_t lanes = static_cast<std::size_t>(bins_.lanes());
    const std::size_t nb = static_cast<std::size_t>(bins_.count());
    const std::size_t bytes = accum_floats_ * sizeof(float);
    const auto* a = static_cast<const float*>(queue_.enqueueMapBuffer(half_a_, CL_TRUE, CL_MAP_READ, 0, bytes));
    const auto* b = static_cast<const float*>(queue_.enqueueMapBuffer(half_b_, CL_TRUE, CL_MAP_READ, 0, bytes));
    spectral.assign(pixels_ * nb, 0.f);  // bins left out stay zero
    xyz.assign(pixels_ * 3, 0.f);
    const float inv = 1.0f / static_cast<float>(samples);
    const auto lane_xyz = bins_.lane_xyz_weights();
    const bool folded = !folded_a_.empty();
    for (std::size_t p = 0; p < pixels_; ++p) {
        double sum[3] = {0, 0, 0};
        for (int l = 0; l < bins_.used_lanes(); ++l) {
            const std::size_t i = p * lanes + static_cast<std::size_t>(l);
            const float v = folded ? static_cast<float>((folded_a_[i] + folded_b_[i] + a[i] + b[i]) / samples) : (a[i] + b[i]) * inv;
            // A line's integrated radiance spread over its bin: the bin's mean radiance.
            const float bin_value = bins_.is_line_lane(l) ? v / static_cast<float>(bins_.width()) : v;
            spectral[p * nb + static_cast<std::size_t>(bins_.lane_bin(l))] += bin_value;
            for (int k = 0; k < 3; ++k) sum[k] += double(v) * lane_xyz[static_cast<std::size_t>(l)][k];
        }
        for (int k = 0; k < 3; ++k) xyz[p * 3 + k] = static_cast<float>(sum[k]);
    }
    queue_.enqueueUnmapMemObject(half_a_, const_cast<float*>(a));
    queue_.enqueueUnmapMemObject(half_b_, const_cast<float*>(b));
    queue_.finish();
}

}  // namespace spectrace
