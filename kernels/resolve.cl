/* Reduces the two half-image accumulators to CIE XYZ per pixel (sums, not means), for the error
 * estimate during a render: 6 floats per pixel (X, Y, Z of half A, then of half B). Reading these
 * back costs 24 bytes a pixel instead of the whole spectral image. */
#include "common.cl"

__kernel void halves_to_xyz(__global const float* half_a, __global const float* half_b,
                            __global const float* xyz_weights, const uint pixels, const uint lanes,
                            __global float* out) {
    const uint pixel = get_global_id(0);
    if (pixel >= pixels) return;
    float3 a = (float3)(0), b = (float3)(0);
    for (uint l = 0; l < lanes; ++l) {
        const float3 w = vload3(l, xyz_weights);
        a += half_a[(size_t)pixel * lanes + l] * w;
        b += half_b[(size_t)pixel * lanes + l] * w;
    }
    vstore3(a, 2 * pixel, out);
    vstore3(b, 2 * pixel + 1, out);
}
