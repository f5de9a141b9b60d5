#include "render/stop_rule.h"

#include <algorithm>

#include "render/interrupt.h"

namespace spectrace {

std::string_view stop_reason_name(StopReason reason) {
    switch (reason) {
    case StopReason::Samples: return "samples";
    case StopReason::Time: return "time";
    case StopReason::Error: return "error";
    case StopReason::Interrupted: return "interrupted";
    case StopReason::Merged: return "merged";
    }
    return "samples";
}

std::optional<StopReason> StopRule::after_checkpoint(int samples, double error) {
    const bool met = rules_.target_error > 0 && error >= 0 && error <= rules_.target_error &&
                     samples >= std::max(StopRules::kMinSamplesForTarget, rules_.min_samples_for_target);
    const bool stop = met && met_before_ && samples < rules_.spp;
    met_before_ = met;
    if (stop) return StopReason::Error;
    return std::nullopt;
}

std::optional<StopReason> StopRule::after_pass(int samples, bool timed_out) const {
    if (samples >= rules_.spp) return std::nullopt;  // the sample count stops it anyway
    if (interrupt_signal() != 0) return StopReason::Interrupted;
    if (timed_out) return StopReason::Time;
    return std::nullopt;
}

}  // namespace spectrace
