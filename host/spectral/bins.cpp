#include "spectral/bins.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "spectral/cie.h"

namespace spectrace {

namespace {

// SplitMix64: a tiny, well-mixed hash, used to seed per-bin streams reproducibly.
std::uint64_t splitmix64(std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}

}  // namespace

SpectralBins::SpectralBins(double min_nm, double max_nm, int count)
    : SpectralBins(min_nm, max_nm, count, [count] {
          std::vector<int> all(static_cast<std::size_t>(count));
          for (int b = 0; b < count; ++b) all[static_cast<std::size_t>(b)] = b;
          return all;
      }()) {}

SpectralBins::SpectralBins(double min_nm, double max_nm, int count, std::vector<int> active, int lane_width,
                           std::vector<double> lines)
    : min_nm_(min_nm), max_nm_(max_nm), count_(count), active_(std::move(active)), lane_width_(lane_width),
      lines_(std::move(lines)) {
    if (active_.empty() && lines_.empty()) active_.push_back(0);
    const double norm = 1.0 / cie::y_integral_full();
    xyz_weights_.resize(static_cast<std::size_t>(count_));
    for (int b = 0; b < count_; ++b) {
        const auto w = cie::cmf_integral(lower(b), lower(b) + width());
        xyz_weights_[static_cast<std::size_t>(b)] = {static_cast<float>(w[0] * norm), static_cast<float>(w[1] * norm),
                                                     static_cast<float>(w[2] * norm)};
    }
}

int SpectralBins::lane_bin(int lane) const {
    if (lane < static_cast<int>(active_.size())) return active_[static_cast<std::size_t>(lane)];
    if (!is_line_lane(lane)) return -1;
    const double nm = lines_[static_cast<std::size_t>(lane) - active_.size()];
    return std::clamp(static_cast<int>((nm - min_nm_) / width()), 0, count_ - 1);
}

std::vector<std::array<float, 3>> SpectralBins::lane_xyz_weights() const {
    std::vector<std::array<float, 3>> out(static_cast<std::size_t>(lanes()), {0.f, 0.f, 0.f});
    for (int l = 0; l < lanes(); ++l) {
        if (is_line_lane(l)) {
            const auto c = cie::cmf_at(lines_[static_cast<std::size_t>(l) - active_.size()]);
            const double k = 1.0 / cie::y_integral_full();
            out[static_cast<std::size_t>(l)] = {static_cast<float>(c[0] * k), static_cast<float>(c[1] * k),
                                                static_cast<float>(c[2] * k)};
        } else if (const int b = lane_bin(l); b >= 0) {
            out[static_cast<std::size_t>(l)] = xyz_weights_[static_cast<std::size_t>(b)];
        }
    }
    return out;
}

std::vector<float> SpectralBins::wavelength_schedule(std::uint32_t planned, std::uint32_t seed,
                                                    bool jitter) const {
    if (planned == 0) planned = 1;
    const std::size_t n = static_cast<std::size_t>(lanes());
    std::vector<float> out(planned * n, static_cast<float>(active_.empty() ? lines_.back() : centre(active_.back())));
    for (std::uint32_t s = 0; s < planned; ++s)  // line lanes sit on their lines, every sample
        for (std::size_t k = 0; k < lines_.size(); ++k) out[s * n + active_.size() + k] = static_cast<float>(lines_[k]);
    for (std::uint32_t half = 0; half < 2; ++half) {
        const std::uint32_t count = (planned + 1 - half) / 2;  // samples half, half + 2, ...
        std::vector<std::uint32_t> perm(count);
        for (std::size_t lane = 0; lane < active_.size(); ++lane) {
            const int b = active_[lane];
            std::mt19937_64 rng(splitmix64((static_cast<std::uint64_t>(seed) << 32) ^
                                           (static_cast<std::uint64_t>(b) << 1) ^ half));
            for (std::uint32_t i = 0; i < count; ++i) perm[i] = i;
            std::shuffle(perm.begin(), perm.end(), rng);
            std::uniform_real_distribution<double> uniform(0.0, 1.0);
            for (std::uint32_t i = 0; i < count; ++i) {
                double u = jitter ? (perm[i] + uniform(rng)) / count : 0.5;
                if (!cdf_.empty()) {  // invert the piecewise-constant distribution
                    const auto& c = cdf_[lane];
                    const int k = std::clamp(static_cast<int>(std::upper_bound(c.begin(), c.end(), u) - c.begin()) - 1, 0,
                                             kSubBins - 1);
                    const double p = sub_bin_probability(lane, k);
                    // Kept a hair inside the piece, so the float wavelength finds the same piece
                    // (and weight) again in lane_weight().
                    u = (k + std::clamp(p > 0 ? (u - c[k]) / p : 0.5, 1e-4, 1 - 1e-4)) / kSubBins;
                }
                const std::size_t s = 2 * i + half;
                out[s * n + lane] = static_cast<float>(std::min(min_nm_ + (b + u) * width(), std::nextafter(lower(b) + width(), lower(b))));
            }
        }
    }
    return out;
}

void SpectralBins::set_sampling_density(const std::function<double(double)>& density) {
    cdf_.assign(active_.size(), {});
    const double piece = width() / kSubBins;
    for (std::size_t lane = 0; lane < active_.size(); ++lane) {
        std::array<double, kSubBins> mass{};
        double total = 0;
        for (int k = 0; k < kSubBins; ++k) {
            for (int q = 0; q < 4; ++q) mass[k] += std::max(0.0, density(lower(active_[lane]) + (k + (q + 0.5) / 4) * piece));
            total += mass[k];
        }
        auto& c = cdf_[lane];
        c.assign(kSubBins + 1, 0.0);
        for (int k = 0; k < kSubBins; ++k)
            c[k + 1] = c[k] + (total > 0 ? 0.5 / kSubBins + 0.5 * mass[k] / total : 1.0 / kSubBins);
        c[kSubBins] = 1.0;
    }
}

double SpectralBins::lane_weight(int lane, double nm) const {
    if (cdf_.empty() || lane < 0 || lane >= static_cast<int>(active_.size())) return 1.0;
    const auto l = static_cast<std::size_t>(lane);
    const double u = (nm - lower(active_[l])) / width();
    const int k = std::clamp(static_cast<int>(u * kSubBins), 0, kSubBins - 1);
    return 1.0 / (kSubBins * sub_bin_probability(l, k));
}

}  // namespace spectrace
