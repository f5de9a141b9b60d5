#include "render/pass_loop.h"

#include <algorithm>
#include <cmath>


#include "render/error_estimate.h"
#include "render/interrupt.h"
#include "render/progressive_sequence.h"
#include "util/clock.h"

namespace spectrace {

namespace {

bool is_checkpoint(int samples) { return samples >= 2 && (samples & (samples - 1)) == 0; }

}  // namespace

bool launches_in_slices(const std::vector<PassKernel>& kernels, const StopRules& stop) {
    if (!(stop.time_budget_s > 0)) return false;
    for (const PassKernel& k : kernels)
        if (k.splats) return false;  // a light tracer's pass stays whole: its particles splat anywhere
    return true;
}

PassOutcome run_passes(PassInputs& in, const StopRules& stop, const ProgressFn& progress) {
    cl::CommandQueue& queue = in.device.queue();
    const int spp = stop.spp;
    const int width = static_cast<int>(in.packed.frame.width), height = static_cast<int>(in.packed.frame.height);
    const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    std::vector<float> table, batches;
    std::vector<double> per_pixel;
    std::vector<std::uint8_t> sampling;  // empty until adaptive sampling stops a pixel
    std::vector<int> frozen;             // the counts of the pixels it stopped
    std::vector<int> counts;
    // A pass that a time budget cut short: its sample reached the pixels below `partial_pixels`.
    std::size_t partial_pixels = 0;
    auto current_counts = [&](int samples) {
        if (sampling.empty() && partial_pixels == 0) return;
        counts.resize(pixels);
        for (std::size_t p = 0; p < pixels; ++p) {
            const bool samples_here = sampling.empty() || sampling[p];
            counts[p] = samples_here ? samples + (p < partial_pixels ? 1 : 0) : frozen[p];
        }
    };
    // Launches of bounded length (camera kernels under a time budget): passes that take more
    // than 2 % of the budget go in slices of about 1 % of it, whole pixels each, and the budget
    // is checked after every slice. A slice cut short leaves some
    // pixels with one sample more: each pixel is divided by its own count.
    const bool sliced_passes = launches_in_slices(in.kernels, stop);
    const std::size_t groups = static_cast<std::size_t>(in.bins.lane_groups());
    const std::size_t slice_unit = kLocalSize * groups;  // whole pixels, whole work-groups
    // The first pass goes in 16 slices (its length is not known yet), later ones whole or in
    // slices of about 1 % of the budget, as the first one's length says.
    // About global / n work-items, rounded up to whole units.
    auto slice_of = [&](double n) {
        const auto items = static_cast<std::size_t>(static_cast<double>(in.global_size) / n);
        return std::max(slice_unit, (items + slice_unit - 1) / slice_unit * slice_unit);
    };
    std::size_t slice = sliced_passes ? slice_of(16) : in.global_size;
    const bool adaptive = in.adaptive && stop.target_error > 0;
    auto estimate = [&](int samples) {
        in.film.read_batches(batches);
        current_counts(samples);
        return estimate_error(batches, samples, width, height, counts, adaptive ? &per_pixel : nullptr, in.first_sample);
    };
    // Stops every sampling pixel whose own error and its 8 neighbours' are at most the target;
    // true when no pixel samples any more.
    auto stop_converged_pixels = [&](int samples) {
        if (sampling.empty()) {
            sampling.assign(pixels, 1);
            frozen.assign(pixels, 0);
        }
        bool changed = false, any_left = false;
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x) {
                const std::size_t p = static_cast<std::size_t>(y) * width + x;
                if (!sampling[p]) continue;
                double worst = 0;
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        const int u = x + dx, v = y + dy;
                        if (u >= 0 && v >= 0 && u < width && v < height)
                            worst = std::max(worst, per_pixel[static_cast<std::size_t>(v) * width + u]);
                    }
                if (worst <= stop.target_error) {
                    sampling[p] = 0;
                    frozen[p] = samples;
                    changed = true;
                } else {
                    any_left = true;
                }
            }
        if (changed) in.film.set_sampling(sampling);
        return !any_left;
    };

    PassOutcome out;
    out.stop_reason = "samples";
    const auto start = Clock::now();
    auto last_checkpoint = start;
    int samples = 0;
    bool met_before = false;  // the target was met at the previous checkpoint
    while (samples < spp) {
        // The global sample index: what every random stream, position and wavelength hangs on.
        const auto sample = in.first_sample + static_cast<std::uint32_t>(samples);
        const int index = static_cast<int>(sample);
        const std::vector<float> wavelengths = sample_wavelengths(in.bins, sample, in.seed, in.jitter);
        in.packed.tabulate_spectra(in.bins, wavelengths.data(), table);
        in.scene.upload_spectra(queue, table);
        // Bin centres (no jitter) keep the bin-integrated CMFs: a midpoint rule for the spectrum alone.
        if (in.jitter) in.film.set_xyz_weights(in.bins.sampled_xyz_weights(wavelengths));
        const std::array<float, 2> position = subpixel_position(sample, in.seed);
        const cl_float2 sub{{position[0], position[1]}};
        for (PassKernel& k : in.kernels) {
            in.film.bind(k.kernel, index);
            k.kernel.setArg(ST_ARG_sample_index, static_cast<cl_uint>(sample));
            k.kernel.setArg(ST_ARG_subpixel, sub);
        }
        const auto pass_start = Clock::now();
        bool cut = false;
        for (std::size_t first = 0; first < in.global_size && !cut; first += slice) {
            const std::size_t count = std::min(slice, in.global_size - first);
            for (PassKernel& k : in.kernels) {
                queue.enqueueNDRangeKernel(k.kernel, cl::NDRange(first), cl::NDRange(count), cl::NDRange(kLocalSize));
                if (k.splats) in.film.move_splats(index);
            }
            queue.finish();
            const bool last = first + count >= in.global_size;
            if (!last && slice < in.global_size) {
                const double elapsed = seconds_since(start), per_slice = seconds_since(pass_start) * slice / (first + count);
                if ((stop.time_budget_s > 0 && elapsed + 0.5 * per_slice > stop.time_budget_s) || interrupt_signal() != 0) {
                    partial_pixels = (first + count) / groups;
                    cut = true;
                }
            }
        }
        if (cut) {
            out.stop_reason = interrupt_signal() != 0 ? "interrupted" : "time";
            const ErrorEstimate e = estimate(samples);  // with the cut pass's pixels counted
            out.error_curve.push_back({seconds_since(start), samples, e.relative, e.p95, e.lit_fraction});
            if (progress) progress(seconds_since(start), samples, e.relative);
            break;
        }
        if (sliced_passes && samples == 0) {
            const double pass = seconds_since(pass_start);
            if (pass > 0.02 * stop.time_budget_s) {
                slice = slice_of(std::ceil(pass / (0.01 * stop.time_budget_s)));
            } else {
                slice = in.global_size;
            }
        }
        ++samples;
        if (in.fold_samples_per_half > 0 && samples % (2 * in.fold_samples_per_half) == 0) in.film.fold();
        const double elapsed = seconds_since(start);
        // Whole passes keep the budget to half a pass either way: the render stops when the next
        // (as long as the mean so far) would end more than half a pass past it. Sliced passes
        // are cut inside (above).
        const bool sliced = slice < in.global_size;
        const bool timed_out = stop.time_budget_s > 0 &&
                               (sliced ? elapsed >= stop.time_budget_s : elapsed + 0.5 * elapsed / samples > stop.time_budget_s);
        if (is_checkpoint(samples) || seconds_since(last_checkpoint) >= 1.0 || timed_out || samples == spp) {
            last_checkpoint = Clock::now();
            const ErrorEstimate e = estimate(samples);
            const double err = e.relative;
            out.error_curve.push_back({seconds_since(start), samples, err, e.p95, e.lit_fraction});
            if (progress) progress(seconds_since(start), samples, err);
            const bool met = stop.target_error > 0 && err >= 0 && err <= stop.target_error &&
                             samples >= StopRules::kMinSamplesForTarget;
            if (met && met_before && samples < spp) {
                out.stop_reason = "error";
                break;
            }
            met_before = met;
            if (adaptive && samples >= kMinSamplesForAdaptive && samples % ST_BATCHES == 0 && err >= 0 &&
                stop_converged_pixels(samples) && samples < spp) {
                out.stop_reason = "error";  // every pixel met the target
                break;
            }
        }
        if (interrupt_signal() != 0 && samples < spp) {
            out.stop_reason = "interrupted";
            break;
        }
        if (timed_out && samples < spp) {
            out.stop_reason = "time";
            break;
        }
    }
    out.seconds = seconds_since(start);
    out.samples = samples;
    current_counts(samples);
    out.counts = counts;
    double total = 0;
    for (std::size_t p = 0; p < pixels; ++p) total += counts.empty() ? samples : counts[p];
    out.mean_samples = pixels ? total / static_cast<double>(pixels) : 0;
    return out;
}

}  // namespace spectrace
