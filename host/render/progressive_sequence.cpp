#include "render/progressive_sequence.h"

#include <algorithm>
#include <cmath>

namespace spectrace {

namespace {

std::uint32_t reverse_bits(std::uint32_t x) {
    x = (x << 16) | (x >> 16);
    x = ((x & 0x00ff00ffu) << 8) | ((x & 0xff00ff00u) >> 8);
    x = ((x & 0x0f0f0f0fu) << 4) | ((x & 0xf0f0f0f0u) >> 4);
    x = ((x & 0x33333333u) << 2) | ((x & 0xccccccccu) >> 2);
    x = ((x & 0x55555555u) << 1) | ((x & 0xaaaaaaaau) >> 1);
    return x;
}

// Laine and Karras's permutation: each bit flipped by a hash of the bits below it (Burley 2020).
std::uint32_t laine_karras(std::uint32_t x, std::uint32_t seed) {
    x += seed;
    x ^= x * 0x6c50b47cu;
    x ^= x * 0xb82f1e52u;
    x ^= x * 0xc7afe638u;
    x ^= x * 0x8d22f6e6u;
    return x;
}

// Owen scrambling of a 32-bit fixed-point fraction: each digit permuted by the digits above it.
std::uint32_t owen_scramble(std::uint32_t x, std::uint32_t seed) { return reverse_bits(laine_karras(reverse_bits(x), seed)); }

std::uint32_t hash(std::uint32_t x) {  // lowbias32, as the kernels' hash_u32
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}
std::uint32_t combine(std::uint32_t a, std::uint32_t b) { return hash(a ^ (b + 0x9e3779b9u + (a << 6) + (a >> 2))); }

double to_unit(std::uint32_t x) { return std::min(static_cast<double>(x) * 0x1p-32, 1.0 - 0x1p-32); }

// Sobol's second dimension (the first is the bit reversal).
std::uint32_t sobol_dimension_1(std::uint32_t index) {
    std::uint32_t r = 0;
    for (std::uint32_t v = 0x80000000u; index; index >>= 1, v ^= v >> 1)
        if (index & 1) r ^= v;
    return r;
}

}  // namespace

double scrambled_sobol_1d(std::uint32_t index, std::uint32_t seed) {
    const std::uint32_t i = owen_scramble(index, combine(seed, 0x5851f42du));  // a shuffle that keeps prefixes nets
    return to_unit(owen_scramble(reverse_bits(i), combine(seed, 0x2545f491u)));
}

std::array<double, 2> scrambled_sobol_2d(std::uint32_t index, std::uint32_t seed) {
    const std::uint32_t i = owen_scramble(index, combine(seed, 0x5851f42du));
    return {to_unit(owen_scramble(reverse_bits(i), combine(seed, 0x2545f491u))),
            to_unit(owen_scramble(sobol_dimension_1(i), combine(seed, 0x9e3779b9u)))};
}

std::array<float, 2> subpixel_position(std::uint32_t sample, std::uint32_t seed) {
    const std::uint32_t batch = sample % kBatches, index = sample / kBatches;
    const auto p = scrambled_sobol_2d(index, combine(combine(seed, 0x6a09e667u), batch));
    return {static_cast<float>(std::min(p[0], 1.0 - 1e-7)), static_cast<float>(std::min(p[1], 1.0 - 1e-7))};
}

int samples_in_batch(std::uint32_t first, int n, int b) {
    // Samples s in [first, first + n) with s = b (mod kBatches): the count of such s below an
    // end, minus the count below the start.
    auto below = [b](std::uint64_t end) {
        return end > static_cast<std::uint64_t>(b) ? (end - static_cast<std::uint64_t>(b) + kBatches - 1) / kBatches : 0;
    };
    return static_cast<int>(below(static_cast<std::uint64_t>(first) + static_cast<std::uint64_t>(n)) - below(first));
}

std::uint32_t wavelength_set_seed(std::uint32_t seed, int set) {
    return set == 0 ? seed : combine(combine(seed, 0x510e527fu), static_cast<std::uint32_t>(set));
}

std::vector<float> sample_wavelengths(const WavelengthLanes& lanes, std::uint32_t sample, std::uint32_t seed, bool jitter) {
    const std::vector<int>& active = lanes.active();
    const std::vector<double>& lines = lanes.lines();
    std::vector<float> out(static_cast<std::size_t>(lanes.lanes()),
                           static_cast<float>(active.empty() ? lines.back() : lanes.centre(active.back())));
    for (std::size_t k = 0; k < lines.size(); ++k) out[active.size() + k] = static_cast<float>(lines[k]);
    const std::uint32_t batch = sample % kBatches, index = sample / kBatches;
    for (std::size_t lane = 0; lane < active.size(); ++lane) {
        const int b = active[lane];
        const double stratified =
            jitter ? scrambled_sobol_1d(index, combine(combine(combine(seed, 0xbb67ae85u), static_cast<std::uint32_t>(b)), batch)) : 0.5;
        const double u = lanes.warp(lane, stratified);
        const double lower = lanes.lower(b), upper = lower + lanes.width();
        out[lane] = static_cast<float>(std::min(lanes.min_nm() + (b + u) * lanes.width(), std::nextafter(upper, lower)));
    }
    return out;
}

}  // namespace spectrace
