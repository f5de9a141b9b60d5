#include "render/pass_schedule.h"

#include <algorithm>
#include <cmath>

#include "render/interrupt.h"

namespace spectrace {

PassSchedule::PassSchedule(std::size_t global_size, std::size_t slice_unit, bool sliced, double time_budget_s)
    : global_(global_size), unit_(slice_unit), slice_(global_size), sliced_(sliced), budget_(time_budget_s) {
    if (sliced_) slice_ = slice_of(16);
}

std::size_t PassSchedule::slice_of(double n) const {
    const auto items = static_cast<std::size_t>(static_cast<double>(global_) / n);
    return std::max(unit_, (items + unit_ - 1) / unit_ * unit_);
}

void PassSchedule::first_pass_took(double seconds) {
    if (!sliced_) return;
    slice_ = seconds > 0.02 * budget_ ? slice_of(std::ceil(seconds / (0.01 * budget_))) : global_;
}

bool PassSchedule::cut_after(std::size_t done, double elapsed, double pass_seconds) const {
    if (done >= global_ || !in_slices()) return false;  // the pass's last slice, or no slices
    const double per_slice = pass_seconds * static_cast<double>(slice_) / static_cast<double>(done);
    return (budget_ > 0 && elapsed + 0.5 * per_slice > budget_) || interrupt_signal() != 0;
}

bool PassSchedule::timed_out(double elapsed, int samples) const {
    if (!(budget_ > 0)) return false;
    // Sliced passes are cut inside (cut_after); whole ones stop half a pass early or late.
    return in_slices() ? elapsed >= budget_ : elapsed + 0.5 * elapsed / samples > budget_;
}

}  // namespace spectrace
