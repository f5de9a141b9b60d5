#include "render/wavelength_lanes.h"

#include <algorithm>
#include <cmath>

#include "scene/scene.h"
#include "spectral/cie.h"

namespace spectrace {


WavelengthLanes::WavelengthLanes(double min_nm, double max_nm, int count)
    : WavelengthLanes(min_nm, max_nm, count, [count] {
          std::vector<int> all(static_cast<std::size_t>(count));
          for (int b = 0; b < count; ++b) all[static_cast<std::size_t>(b)] = b;
          return all;
      }()) {}

WavelengthLanes::WavelengthLanes(double min_nm, double max_nm, int count, std::vector<int> active, int lane_width,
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

int WavelengthLanes::lane_bin(int lane) const {
    if (lane < static_cast<int>(active_.size())) return active_[static_cast<std::size_t>(lane)];
    if (!is_line_lane(lane)) return -1;
    const double nm = lines_[static_cast<std::size_t>(lane) - active_.size()];
    return std::clamp(static_cast<int>((nm - min_nm_) / width()), 0, count_ - 1);
}

std::vector<std::array<float, 3>> WavelengthLanes::lane_xyz_weights() const {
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

std::vector<std::array<float, 3>> WavelengthLanes::sampled_xyz_weights(const std::vector<float>& nm) const {
    std::vector<std::array<float, 3>> out = lane_xyz_weights();
    const double k = width() / cie::y_integral_full();
    for (std::size_t l = 0; l < active_.size() && l < nm.size(); ++l) {
        const auto c = cie::cmf_at(nm[l]);
        out[l] = {static_cast<float>(c[0] * k), static_cast<float>(c[1] * k), static_cast<float>(c[2] * k)};
    }
    return out;
}

double WavelengthLanes::warp(std::size_t lane, double u) const {
    if (cdf_.empty()) return u;
    const auto& c = cdf_[lane];
    const int k = std::clamp(static_cast<int>(std::upper_bound(c.begin(), c.end(), u) - c.begin()) - 1, 0, kSubBins - 1);
    const double p = sub_bin_probability(lane, k);
    return (k + std::clamp(p > 0 ? (u - c[k]) / p : 0.5, 1e-4, 1 - 1e-4)) / kSubBins;
}

void WavelengthLanes::set_sampling_density(const std::function<double(double)>& density) {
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

double WavelengthLanes::lane_weight(int lane, double nm) const {
    if (cdf_.empty() || lane < 0 || lane >= static_cast<int>(active_.size())) return 1.0;
    const auto l = static_cast<std::size_t>(lane);
    const double u = (nm - lower(active_[l])) / width();
    const int k = std::clamp(static_cast<int>(u * kSubBins), 0, kSubBins - 1);
    return 1.0 / (kSubBins * sub_bin_probability(l, k));
}

namespace {

// Every spectrum that emits light into the scene.
std::vector<const Spectrum*> emitted_spectra(const Scene& scene) {
    std::vector<const Spectrum*> emitters;
    for (const auto& l : scene.point_lights) emitters.push_back(&l.intensity);
    for (const auto& l : scene.beam_lights) emitters.push_back(&l.irradiance);
    if (scene.ambient) emitters.push_back(&*scene.ambient);
    if (scene.background) emitters.push_back(&*scene.background);
    for (const auto& m : scene.materials)
        if (const Spectrum* e = m.emission()) emitters.push_back(e);
    return emitters;
}

}  // namespace

bool emits_in_range(const Scene& scene) {
    const SpectralSettings& s = scene.spectral;
    for (const Spectrum* e : emitted_spectra(scene)) {
        if (!e->is_zero_over(s.min_nm, s.max_nm)) return true;
        for (double nm : e->line_wavelengths())
            if (nm >= s.min_nm && nm <= s.max_nm && e->line_value(nm) > 0) return true;
    }
    return false;
}

WavelengthLanes active_bins(const Scene& scene, bool generic, int lane_width) {
    const SpectralSettings& s = scene.spectral;
    std::vector<int> every(static_cast<std::size_t>(s.bins));
    for (int b = 0; b < s.bins; ++b) every[static_cast<std::size_t>(b)] = b;
    const WavelengthLanes all(s.min_nm, s.max_nm, s.bins, every, lane_width);
    const std::vector<const Spectrum*> emitters = emitted_spectra(scene);
    // Every emitter's lines inside the range get a lane each (duplicates merged).
    std::vector<double> lines;
    for (const Spectrum* e : emitters)
        for (double nm : e->line_wavelengths())
            if (nm >= s.min_nm && nm <= s.max_nm &&
                std::none_of(lines.begin(), lines.end(), [&](double x) { return std::abs(x - nm) < 1e-6; }))
                lines.push_back(nm);
    std::sort(lines.begin(), lines.end());
    std::vector<int> active;
    for (int b = 0; b < s.bins; ++b) {
        const double lo = all.lower(b), hi = lo + all.width();
        const auto& w = all.xyz_weights()[static_cast<std::size_t>(b)];
        const bool seen = w[0] + w[1] + w[2] > 0;
        const bool lit = std::any_of(emitters.begin(), emitters.end(), [&](const Spectrum* e) { return !e->is_zero_over(lo, hi); });
        if (generic || (seen && lit)) active.push_back(b);
    }
    WavelengthLanes bins(s.min_nm, s.max_nm, s.bins, active, lane_width, lines);
    if (s.importance && s.jitter) {
        // The emitters' spectra, each scaled to a peak of 1 over the range, summed.
        std::vector<std::pair<const Spectrum*, double>> scaled;
        for (const Spectrum* e : emitters) {
            double peak = 0;
            for (double nm = s.min_nm; nm <= s.max_nm; nm += 0.25) peak = std::max(peak, e->at(nm));
            if (peak > 0) scaled.emplace_back(e, 1 / peak);
        }
        bins.set_sampling_density([scaled](double nm) {
            double sum = 0;
            for (const auto& [e, k] : scaled) sum += e->at(nm) * k;
            return sum;
        });
    }
    return bins;
}

}  // namespace spectrace
