// The spectral domain of a render: [min_nm, max_nm] cut into equal bins. Each bin is a stratum: a
// sample takes one wavelength per bin (jittered inside it, or its centre), so every bin's estimate
// is the mean spectral radiance over the bin (W m^-2 sr^-1 nm^-1). Bins travel in lane groups of 16.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace spectrace {

class SpectralBins {
public:
    SpectralBins(double min_nm, double max_nm, int count);

    double min_nm() const { return min_nm_; }
    double max_nm() const { return max_nm_; }
    int count() const { return count_; }
    double width() const { return (max_nm_ - min_nm_) / count_; }
    double centre(int bin) const { return min_nm_ + (bin + 0.5) * width(); }
    // Bins rounded up to whole groups of 16 lanes; the padding lanes carry zero weight.
    int lane_groups() const { return (count_ + 15) / 16; }
    int lanes() const { return lane_groups() * 16; }

    // Integral of the CIE 1931 CMFs over each bin, divided by the integral of y-bar over
    // 360-830 nm: XYZ = sum over bins of (bin radiance) * weight. Padding lanes get zeros.
    const std::vector<std::array<float, 3>>& xyz_weights() const { return xyz_weights_; }

    // The lane wavelengths of every planned sample, `lanes()` per sample, sample-major. Even and
    // odd samples form two independent halves (the renderer's two half-images); per bin, each
    // half's samples form a Latin hypercube: its i-th sample lies in stratum perm(i) of the half's
    // strata of the bin, jittered inside it (or every sample takes the bin centre). Every pixel of a pass
    // shares these wavelengths, which makes spectra a table lookup in the kernel; each pixel's
    // estimate stays unbiased. Padding lanes take the last bin's centre.
    std::vector<float> wavelength_schedule(std::uint32_t planned, std::uint32_t seed, bool jitter) const;

private:
    double min_nm_, max_nm_;
    int count_;
    std::vector<std::array<float, 3>> xyz_weights_;
};

}  // namespace spectrace
