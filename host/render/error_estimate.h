// The render's estimate of its own error, and the same figure measured against a reference, by
// one definition. Both are in scene-linear CIE XYZ, the render's own quantity: a display image
// depends on the view, its tone curve and clipping, and would hide errors in bright or saturated
// pixels.
//
//   per pixel p:  r_p = mean over X, Y, Z of  Var_c(p) / (f_c(p)^2 + floor_c^2)
//   error         sqrt(mean of r_p over the lit pixels);   p95: sqrt of r_p's 95th percentile
//
// Var_c(p) is the variance of the pixel's mean: estimated from the ST_BATCHES (2) independent
// batches of its samples (each a stratified set of its own: render/progressive_sequence.h), one
// degree of freedom per pixel and channel, which the mean over the lit pixels pools (with a
// wavelength set per pixel their errors are independent); against a reference it is
// (value - reference)^2. The
// denominator f_c(p) is the mean of the pixel's 8 neighbours in the image (in the reference when
// there is one): it does not share the pixel's own noise, so a firefly counts for what it is
// rather than for about 1. floor_c is a tenth of the mean of f_c over the lit pixels. A pixel is lit where
// f_Y exceeds 1 % of the image's mean Y: black pixels do not thin the figure out, faint ones
// that carry light (a dark room around a rainbow) count with their own noise.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

namespace spectrace {

struct ErrorEstimate {
    double relative = -1;      // -1 while fewer than two batches have samples
    double p95 = -1;
    double lit_fraction = 0;   // of the pixels
};

// From the batches' XYZ sums (ST_BATCHES blocks of 3 floats per pixel, pixel-major within a block)
// after `samples` samples from `first_sample` on (sample s in batch s % ST_BATCHES), or after each pixel's own count
// (`counts`, multiples of ST_BATCHES where they differ: adaptive sampling). With `per_pixel`, also
// every pixel's relative error, lit or not (adaptive sampling's test): sqrt of r_p's mean over
// the pixel and its 8 neighbours, nine degrees of freedom.
ErrorEstimate estimate_error(const std::vector<float>& batches, int samples, int width, int height,
                             const std::vector<int>& counts = {}, std::vector<double>* per_pixel = nullptr,
                             std::uint32_t first_sample = 0);

// The same with each pixel's count in each batch given: batch_counts(p, count) fills count[0 ..
// ST_BATCHES - 1] (a shard that starts at any sample, or a merge of shards).
ErrorEstimate estimate_error(const std::vector<float>& batches, int width, int height,
                             const std::function<void(std::size_t, int*)>& batch_counts,
                             std::vector<double>* per_pixel = nullptr);

// The same figure for an image (XYZ means, 3 floats per pixel) against a reference image.
ErrorEstimate error_against(const std::vector<float>& xyz, const std::vector<float>& reference, int width, int height);

}  // namespace spectrace
