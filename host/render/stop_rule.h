// When a render stops: the first of the sample count, the time budget, the target error and an
// interrupt (render/interrupt.h). StopRules are the numbers, decided once per render
// (render/renderer.h, plan_render); StopRule applies them as the passes go (render/pass_loop.cpp).
#pragma once

#include <optional>
#include <string_view>

namespace spectrace {

enum class StopReason { Samples, Time, Error, Interrupted, Merged };

// The name files and statistics carry: "samples", "time", "error", "interrupted", "merged".
std::string_view stop_reason_name(StopReason reason);

// The target counts only from kMinSamplesForTarget samples on and must be met at two consecutive
// checkpoints: a two-halves estimate from a few samples is itself noisy, and stopping at its first
// low reading would pick the optimistic ones.
struct StopRules {
    int spp = 16;
    double time_budget_s = 0;  // 0: none
    double target_error = 0;   // 0: none
    static constexpr int kMinSamplesForTarget = 8;
    // The target counts from this many samples on (at least kMinSamplesForTarget): photon
    // merging's passes until its radius is a pixel's footprint (render/merge_radius.h).
    int min_samples_for_target = kMinSamplesForTarget;
    static constexpr int kNoSampleCap = 1 << 30;
};

// The stop rules as a render goes: asked after every checkpoint and after every pass.
class StopRule {
public:
    explicit StopRule(const StopRules& rules) : rules_(rules) {}

    // After a checkpoint with `samples` per pixel and the estimated error (-1: none yet): Error
    // once the target was met here and at the checkpoint before, with samples still to go.
    std::optional<StopReason> after_checkpoint(int samples, double error);
    // After a whole pass: Interrupted on a signal, Time when the budget is spent (`timed_out`, the
    // pass schedule's call), with samples still to go.
    std::optional<StopReason> after_pass(int samples, bool timed_out) const;

private:
    StopRules rules_;
    bool met_before_ = false;  // the target was met at the previous checkpoint
};

}  // namespace spectrace
