#include "render/subpixel_schedule.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace spectrace {

std::vector<float> subpixel_schedule(std::uint32_t planned, std::uint32_t seed) {
    std::vector<float> out(2 * static_cast<std::size_t>(std::max<std::uint32_t>(planned, 1)), 0.5f);
    for (std::uint32_t half = 0; half < 2; ++half) {
        const std::uint32_t n = (planned + 1 - half) / 2;
        if (n == 0) continue;
        std::mt19937_64 rng((static_cast<std::uint64_t>(seed) << 1 | half) * 0x9e3779b97f4a7c15ull + 17);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        const std::uint32_t m = std::max<std::uint32_t>(1, static_cast<std::uint32_t>(std::sqrt(double(n))));
        const std::uint32_t k = (n + m - 1) / m;
        // Canonical multi-jittered layout of m*k cells (Kensler 2013, section 2): cell (i, j)
        // holds x in the fine stratum j of its column and y in the fine stratum i of its row.
        // Swapping x values within a column, and y values within a row, keeps the coarse cells and
        // both 1-D stratifications while removing the canonical correlation.
        std::vector<double> x(m * k), y(m * k);
        for (std::uint32_t j = 0; j < k; ++j)
            for (std::uint32_t i = 0; i < m; ++i) {
                x[j * m + i] = (i + (j + u(rng)) / k) / m;
                y[j * m + i] = (j + (i + u(rng)) / m) / k;
            }
        for (std::uint32_t i = 0; i < m; ++i)
            for (std::uint32_t j = k - 1; j > 0; --j) {
                const std::uint32_t r = std::uniform_int_distribution<std::uint32_t>(0, j)(rng);
                std::swap(x[j * m + i], x[r * m + i]);
            }
        for (std::uint32_t j = 0; j < k; ++j)
            for (std::uint32_t i = m - 1; i > 0; --i) {
                const std::uint32_t r = std::uniform_int_distribution<std::uint32_t>(0, i)(rng);
                std::swap(y[j * m + i], y[j * m + r]);
            }
        // The half's n samples take n of the m*k cells in random order.
        std::vector<std::uint32_t> order(m * k);
        std::iota(order.begin(), order.end(), 0u);
        std::shuffle(order.begin(), order.end(), rng);
        for (std::uint32_t s = 0; s < n; ++s) {
            const std::size_t dst = 2 * (2 * static_cast<std::size_t>(s) + half);
            out[dst] = static_cast<float>(std::min(x[order[s]], 1.0 - 1e-7));
            out[dst + 1] = static_cast<float>(std::min(y[order[s]], 1.0 - 1e-7));
        }
    }
    return out;
}

}  // namespace spectrace
