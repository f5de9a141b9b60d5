// How the passes are launched so that a time budget is kept: whole, or in slices of whole pixels.
// Camera kernels under a time budget go in slices: the first pass in 16 (its length is not known
// yet), later ones whole when the first took at most 2 % of the budget, else in slices of about
// 1 % of it. The budget is checked after every slice; a slice cut short leaves some pixels with
// one sample more, and each pixel is divided by its own count. Whole passes keep the budget to half
// a pass: the render stops when the next pass (as long as the mean so far) would end more than
// half a pass past it.
#pragma once

#include <cstddef>

namespace spectrace {

class PassSchedule {
public:
    // `global_size`: work-items of a pass; `slice_unit`: work-items of a whole work-group of
    // whole pixels; `sliced`: passes go in slices (launches_in_slices, render/pass_loop.h);
    // `time_budget_s`: 0 for none.
    PassSchedule(std::size_t global_size, std::size_t slice_unit, bool sliced, double time_budget_s);

    std::size_t slice() const { return slice_; }
    std::size_t global_size() const { return global_; }
    // Whether a pass is now launched in more than one slice.
    bool in_slices() const { return slice_ < global_; }

    // After the first pass, which took `seconds`: the slice length for every later pass.
    void first_pass_took(double seconds);
    // Inside a pass, after the slices up to work-item `done`: whether to stop there, `elapsed`
    // seconds into the render and `pass_seconds` into the pass (the budget or a signal).
    bool cut_after(std::size_t done, double elapsed, double pass_seconds) const;
    // After `samples` whole passes and `elapsed` seconds: whether the budget is spent.
    bool timed_out(double elapsed, int samples) const;

private:
    std::size_t slice_of(double n) const;  // about global / n work-items, whole units

    std::size_t global_, unit_, slice_;
    bool sliced_;
    double budget_;
};

}  // namespace spectrace
