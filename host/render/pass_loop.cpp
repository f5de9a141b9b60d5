#include "render/pass_loop.h"


#include "render/error_estimate.h"
#include "render/interrupt.h"
#include "render/progressive_sequence.h"
#include "util/clock.h"

namespace spectrace {

namespace {

bool is_checkpoint(int samples) { return samples >= 2 && (samples & (samples - 1)) == 0; }

}  // namespace

PassOutcome run_passes(PassInputs& in, const StopRules& stop, const ProgressFn& progress) {
    cl::CommandQueue& queue = in.device.queue();
    const int spp = stop.spp;
    std::vector<float> table, batches;
    auto estimate = [&](int samples) {
        in.film.read_batches(batches);
        return estimate_error(batches, samples, static_cast<int>(in.packed.frame.width),
                              static_cast<int>(in.packed.frame.height));
    };

    PassOutcome out;
    out.stop_reason = "samples";
    const auto start = Clock::now();
    auto last_checkpoint = start;
    int samples = 0;
    bool met_before = false;  // the target was met at the previous checkpoint
    while (samples < spp) {
        const auto sample = static_cast<std::uint32_t>(samples);
        in.packed.tabulate_spectra(in.bins, sample_wavelengths(in.bins, sample, in.seed, in.jitter).data(), table);
        in.scene.upload_spectra(queue, table);
        const std::array<float, 2> position = subpixel_position(sample, in.seed);
        const cl_float2 sub{{position[0], position[1]}};
        for (PassKernel& k : in.kernels) {
            in.film.bind(k.kernel, samples);
            k.kernel.setArg(ST_ARG_sample_index, static_cast<cl_uint>(samples));
            k.kernel.setArg(ST_ARG_subpixel, sub);
            queue.enqueueNDRangeKernel(k.kernel, cl::NullRange, cl::NDRange(in.global_size), cl::NDRange(kLocalSize));
            if (k.splats) in.film.move_splats(samples);
        }
        queue.finish();
        ++samples;
        if (in.fold_samples_per_half > 0 && samples % (2 * in.fold_samples_per_half) == 0) in.film.fold();
        const double elapsed = seconds_since(start);
        // The budget is kept to half a pass either way: the render stops when the next pass (as
        // long as the mean so far) would end more than half a pass past it.
        const bool timed_out = stop.time_budget_s > 0 && elapsed + 0.5 * elapsed / samples > stop.time_budget_s;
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
    return out;
}

}  // namespace spectrace
