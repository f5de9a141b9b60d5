#include "render/pass_loop.h"

#include <algorithm>

#include "render/adaptive_mask.h"
#include "render/error_estimate.h"
#include "render/interrupt.h"
#include "render/pass_schedule.h"
#include "render/pass_tables.h"
#include "render/progressive_sequence.h"
#include "util/clock.h"

namespace spectrace {

bool launches_in_slices(const std::vector<PassKernel>& kernels, const StopRules& stop) {
    if (!(stop.time_budget_s > 0)) return false;
    for (const PassKernel& k : kernels)
        if (k.splats) return false;  // a light tracer's pass stays whole: its particles splat anywhere
    return true;
}

namespace {

// Checkpoints: at 2, 4, 8, ... samples, at least every second, at the budget and at the end.
bool is_power_of_two_checkpoint(int samples) { return samples >= 2 && (samples & (samples - 1)) == 0; }

// One render's passes: prepare a sample (wavelengths, spectra, positions), launch it (whole or in
// slices), and at checkpoints estimate the error and ask the stop rules. The schedule decides how
// passes are launched, the mask which pixels take samples, the stop rule when to end.
class PassLoop {
public:
    PassLoop(PassInputs& in, const StopRules& stop, const ProgressFn& progress)
        : in_(in), stop_(stop), progress_(progress), rule_(stop),
          schedule_(in.global_size, kLocalSize * static_cast<std::size_t>(in.bins.lane_groups()),
                    launches_in_slices(in.kernels, stop), stop.time_budget_s),
          mask_(static_cast<int>(in.packed.frame.width), static_cast<int>(in.packed.frame.height)),
          adaptive_(in.adaptive && stop.target_error > 0) {}

    PassOutcome run();

private:
    void prepare(std::uint32_t sample);
    void size_photon_buffer(std::uint32_t sample);
    bool launch(int index);  // true: cut short (budget or signal)
    std::optional<StopReason> checkpoint();
    std::optional<StopReason> after_pass();
    ErrorEstimate estimate();
    void record(const ErrorEstimate& e);

    PassInputs& in_;
    const StopRules stop_;
    const ProgressFn& progress_;
    StopRule rule_;
    PassSchedule schedule_;
    AdaptiveMask mask_;
    const bool adaptive_;
    PassOutcome out_;
    Clock::time_point start_ = Clock::now(), last_checkpoint_ = start_;
    int samples_ = 0;                 // whole passes so far
    std::size_t partial_pixels_ = 0;  // a cut pass's sample reached the pixels below this
    PassTables tables_;
    std::vector<float> batches_;
    std::vector<double> per_pixel_;
};

// The global sample index is what every random stream, position and wavelength hangs on.
void PassLoop::prepare(std::uint32_t sample) {
    cl::CommandQueue& queue = in_.device.queue();
    tabulate_pass(in_.packed, in_.bins, in_.seed, in_.jitter, sample, tables_);
    in_.scene.upload_spectra(queue, tables_.spectra);
    // Bin centres (no jitter) keep the bin-integrated CMFs: a midpoint rule for the spectrum alone.
    if (in_.jitter) in_.film.set_xyz_weights(tables_.xyz);
    const bool photons_moved = in_.photons && in_.photons->begin_pass(sample);
    const std::array<float, 2> position = subpixel_position(sample, in_.seed);
    const cl_float2 sub{{position[0], position[1]}};
    for (PassKernel& k : in_.kernels) {
        if (photons_moved) in_.photons->bind(k.kernel);
        in_.film.bind(k.kernel, static_cast<int>(sample));
        k.kernel.setArg(ST_ARG_sample_index, static_cast<cl_uint>(sample));
        k.kernel.setArg(ST_ARG_subpixel, sub);
    }
}

// Photon merging: the first pass's light kernel once before the pass, so that the buffer holds
// what its particles leave (a pass past the buffer drops photons, a bias). Its splats and
// counters are cleared; its time is the render's.
void PassLoop::size_photon_buffer(std::uint32_t sample) {
    prepare(sample);
    for (PassKernel& k : in_.kernels)
        if (k.splats)
            in_.device.queue().enqueueNDRangeKernel(k.kernel, cl::NullRange, cl::NDRange(schedule_.global_size()),
                                                    cl::NDRange(kLocalSize));
    in_.photons->fit_to_pass();
    in_.film.clear();
}

bool PassLoop::launch(int index) {
    cl::CommandQueue& queue = in_.device.queue();
    const auto pass_start = Clock::now();
    const std::size_t global = schedule_.global_size(), slice = schedule_.slice();
    for (std::size_t first = 0; first < global; first += slice) {
        const std::size_t count = std::min(slice, global - first);
        for (PassKernel& k : in_.kernels) {
            queue.enqueueNDRangeKernel(k.kernel, cl::NDRange(first), cl::NDRange(count), cl::NDRange(kLocalSize));
            if (k.splats) in_.film.move_splats(index);
            if (k.splats && in_.photons) in_.photons->build();
        }
        queue.finish();
        if (schedule_.cut_after(first + count, seconds_since(start_), seconds_since(pass_start))) {
            partial_pixels_ = (first + count) / static_cast<std::size_t>(in_.bins.lane_groups());
            return true;
        }
    }
    if (samples_ == 0) schedule_.first_pass_took(seconds_since(pass_start));
    return false;
}

ErrorEstimate PassLoop::estimate() {
    in_.film.read_batches(batches_);
    const int width = static_cast<int>(in_.packed.frame.width), height = static_cast<int>(in_.packed.frame.height);
    return estimate_error(batches_, samples_, width, height, mask_.counts(samples_, partial_pixels_),
                          adaptive_ ? &per_pixel_ : nullptr, in_.first_sample);
}

void PassLoop::record(const ErrorEstimate& e) {
    out_.error_curve.push_back({seconds_since(start_), samples_, e.relative, e.p95, e.lit_fraction});
    if (progress_) progress_(seconds_since(start_), samples_, e.relative);
}

// The estimate, the target rule, and adaptive sampling's converged pixels (from
// kMinSamplesForAdaptive samples on, at multiples of ST_BATCHES so that a pixel's batches keep
// equal counts).
std::optional<StopReason> PassLoop::checkpoint() {
    last_checkpoint_ = Clock::now();
    const ErrorEstimate e = estimate();
    record(e);
    if (const auto reason = rule_.after_checkpoint(samples_, e.relative)) return reason;
    if (adaptive_ && samples_ >= kMinSamplesForAdaptive && samples_ % ST_BATCHES == 0 && e.relative >= 0) {
        if (mask_.stop_converged(per_pixel_, stop_.target_error, samples_)) in_.film.set_sampling(mask_.sampling());
        if (!mask_.any_sampling() && samples_ < stop_.spp) return StopReason::Error;  // every pixel met the target
    }
    return std::nullopt;
}

// After a whole pass: the fold, a checkpoint where one is due, the interrupt and the budget.
std::optional<StopReason> PassLoop::after_pass() {
    ++samples_;
    if (in_.fold_samples_per_half > 0 && samples_ % (2 * in_.fold_samples_per_half) == 0) in_.film.fold();
    const bool timed_out = schedule_.timed_out(seconds_since(start_), samples_);
    if (is_power_of_two_checkpoint(samples_) || seconds_since(last_checkpoint_) >= 1.0 || timed_out ||
        samples_ == stop_.spp)
        if (const auto reason = checkpoint()) return reason;
    return rule_.after_pass(samples_, timed_out);
}

PassOutcome PassLoop::run() {
    out_.stop_reason = StopReason::Samples;
    if (in_.photons && in_.size_photons && stop_.spp > 0) size_photon_buffer(in_.first_sample);
    while (samples_ < stop_.spp) {
        const auto sample = in_.first_sample + static_cast<std::uint32_t>(samples_);
        prepare(sample);
        if (launch(static_cast<int>(sample))) {
            out_.stop_reason = interrupt_signal() != 0 ? StopReason::Interrupted : StopReason::Time;
            record(estimate());  // with the cut pass's pixels counted
            break;
        }
        if (const auto reason = after_pass()) {
            out_.stop_reason = *reason;
            break;
        }
    }
    out_.seconds = seconds_since(start_);
    out_.samples = samples_;
    out_.counts = mask_.counts(samples_, partial_pixels_);
    const std::size_t pixels = static_cast<std::size_t>(in_.packed.frame.width) * in_.packed.frame.height;
    double total = 0;
    for (std::size_t p = 0; p < pixels; ++p) total += out_.counts.empty() ? samples_ : out_.counts[p];
    out_.mean_samples = pixels ? total / static_cast<double>(pixels) : 0;
    return out_;
}

}  // namespace

PassOutcome run_passes(PassInputs& in, const StopRules& stop, const ProgressFn& progress) {
    return PassLoop(in, stop, progress).run();
}

}  // namespace spectrace
