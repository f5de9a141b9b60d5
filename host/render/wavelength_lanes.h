// The wavelength lanes of a render: the spectral domain [min_nm, max_nm] cut into equal bins, the
// bins that are traced, the emission lines that get lanes of their own, and how the lanes fill
// the kernels' lane groups. Each bin is a stratum: a sample takes one wavelength per bin
// (jittered inside it, or its centre; progressive_sequence.h), so every bin's estimate is the mean
// spectral radiance over the bin (W m^-2 sr^-1 nm^-1).
//
// Only active bins are traced: a bin where no emitter has power, or where the colour-matching
// functions vanish, is left out (its radiance is zero). Active bins travel in lane groups of 16
// (one float16 each); the last group is padded with lanes of zero weight.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace spectrace {

struct Scene;

class WavelengthLanes {
public:
    // All bins active.
    WavelengthLanes(double min_nm, double max_nm, int count);
    // Only the listed bins (increasing, each in [0, count)) active; an empty list keeps bin 0 so
    // that a render always has one lane group. `lane_width`: lanes per group, 16 (float16) or 1
    // (the scalar kernel the benchmarks compare against).
    WavelengthLanes(double min_nm, double max_nm, int count, std::vector<int> active, int lane_width = 16,
                 std::vector<double> lines = {});

    double min_nm() const { return min_nm_; }
    double max_nm() const { return max_nm_; }
    int count() const { return count_; }
    double width() const { return (max_nm_ - min_nm_) / count_; }
    double lower(int bin) const { return min_nm_ + bin * width(); }
    double centre(int bin) const { return min_nm_ + (bin + 0.5) * width(); }

    const std::vector<int>& active() const { return active_; }
    // Emission lines inside the range, each with a lane of its own after the bins' lanes.
    const std::vector<double>& lines() const { return lines_; }
    int used_lanes() const { return static_cast<int>(active_.size() + lines_.size()); }
    int lane_width() const { return lane_width_; }
    int lane_groups() const { return std::max(1, (used_lanes() + lane_width_ - 1) / lane_width_); }
    int lanes() const { return lane_groups() * lane_width_; }
    // True for a lane that carries a line (at exactly its wavelength, every sample).
    bool is_line_lane(int lane) const { return lane >= static_cast<int>(active_.size()) && lane < used_lanes(); }
    // The exact wavelength of a line lane's line.
    double lane_line_nm(int lane) const { return lines_[static_cast<std::size_t>(lane) - active_.size()]; }
    // The bin a lane's light lands in (a line's: the bin containing it), or -1 for padding.
    int lane_bin(int lane) const;

    // Integral of the CIE 1931 CMFs over each bin (all `count()` bins), divided by the integral of
    // y-bar over 360-830 nm: XYZ = sum over bins of (bin radiance) * weight.
    const std::vector<std::array<float, 3>>& xyz_weights() const { return xyz_weights_; }
    // The same per lane (`lanes()` entries), zero for padding lanes; a line lane's value is the
    // line's integrated radiance, so its weight is the CMFs at the line over the y-bar integral.
    std::vector<std::array<float, 3>> lane_xyz_weights() const;
    // The colour weights of one sample whose lanes sit at wavelengths `nm` (lanes() values, as
    // sample_wavelengths gives them): a bin lane's CMFs at its own wavelength times the bin width,
    // over the y-bar integral. A lane's value already carries 1 / (width p), so the sample's XYZ
    // estimates the integral of radiance times CMFs without bias at any bin count; the bin-mean
    // weights above miss where spectrum and CMFs both vary inside a bin (blue 1.3 % low under
    // D65 at 16 bins). Line lanes and padding as lane_xyz_weights().
    std::vector<std::array<float, 3>> sampled_xyz_weights(const std::vector<float>& nm) const;

    // Importance sampling inside the bins: wavelengths are drawn with density p proportional to
    // 1/2 uniform + 1/2 density(nm) over each bin (piecewise constant on kSubBins pieces; the
    // uniform half keeps p > 0 wherever light may be), and a lane's value is weighted by
    // 1 / (width p), so every bin's estimate stays the unbiased mean over the bin and no weight
    // exceeds 2. A density that is zero over a bin leaves it uniform.
    void set_sampling_density(const std::function<double(double)>& density);
    bool importance_sampled() const { return !cdf_.empty(); }
    // The position u in [0, 1) inside active lane `lane`'s bin, mapped through the inverse of the
    // sampling density's distribution over the bin (u itself without a density), kept a hair
    // inside its piece so that the float wavelength finds the same piece (and weight) again.
    double warp(std::size_t lane, double u) const;
    // The weight 1 / (width p(nm)) of lane `lane` at wavelength nm: 1 without a density, for line
    // lanes and for padding.
    double lane_weight(int lane, double nm) const;
    static constexpr int kSubBins = 32;

private:
    // The density's distribution over sub-bin k of active lane l: cdf_[l][k] .. cdf_[l][k + 1].
    double sub_bin_probability(std::size_t lane, int k) const { return cdf_[lane][k + 1] - cdf_[lane][k]; }

    double min_nm_, max_nm_;
    int count_;
    std::vector<int> active_;
    int lane_width_;
    std::vector<double> lines_;
    std::vector<std::array<float, 3>> xyz_weights_;
    std::vector<std::vector<double>> cdf_;  // per active lane, kSubBins + 1 values from 0 to 1; empty: uniform
};

// The scene's lanes with only the active bins traced: a bin is left out when every emitter (point
// lights, ambient, background, emissive surfaces) is zero over it, or when the CIE 1931 CMFs vanish
// over it. Every emission line in range gets a lane. `generic`: every bin active.
WavelengthLanes active_bins(const Scene& scene, bool generic = false, int lane_width = 16);

// Whether any light source (point, beam, area light, background, ambient) emits something in the
// scene's spectral range; without, every image is black.
bool emits_in_range(const Scene& scene);

}  // namespace spectrace
