#include "render/merge_radius.h"

#include <cmath>

namespace spectrace {

// prod_{k=1}^{i-1} (k + alpha) / (k + 1) = Gamma(i + alpha) / (Gamma(1 + alpha) Gamma(i + 1)),
// by lgamma in double: the difference of two logarithms near ln Gamma(i) loses about 1e-16 of that
// to cancellation, so the radius is exact to 1e-11 relative at ten thousand passes and to 1e-7 at
// a hundred million (the recursion itself would cost a multiplication per pass).
double merge_radius(double initial, std::uint64_t sample) {
    const double i = static_cast<double>(sample) + 1;
    const double log_ratio = std::lgamma(i + kMergeAlpha) - std::lgamma(1 + kMergeAlpha) - std::lgamma(i + 1);
    return initial * std::exp(0.5 * log_ratio);
}

int passes_until_merge_radius(double initial, double target) {
    if (initial <= target) return 1;
    // r_i falls as i^((alpha - 1) / 2): bisect on the pass count.
    std::uint64_t lo = 0, hi = 1;
    while (merge_radius(initial, hi) > target) hi *= 2;
    while (hi - lo > 1) {
        const std::uint64_t mid = lo + (hi - lo) / 2;
        (merge_radius(initial, mid) > target ? lo : hi) = mid;
    }
    return static_cast<int>(hi + 1);
}

}  // namespace spectrace
