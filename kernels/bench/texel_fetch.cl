/* What a bilinear texture lookup costs from a buffer (what kernels/texels.cl does) against an
 * OpenCL image read four times with a nearest sampler (the same result), and against one read
 * with the image's own linear filter (which would mix sigmoid coefficients, not reflectances: the
 * upper bound of what images could save). Each work-item makes `lookups` lookups at hashed
 * positions of a w x h texture of float4 texels and writes their sum. */
inline uint hash(uint x) {
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    return x ^ (x >> 16);
}

inline float2 position(uint i, uint k, uint w, uint h) {
    const uint a = hash(i * 977u + k), b = hash(a);
    return (float2)((float)(a >> 8) * (1.0f / 16777216.0f) * (float)w, (float)(b >> 8) * (1.0f / 16777216.0f) * (float)h);
}

/* The four texels around p (wrapping) and the bilinear weights' fractions. */
inline float2 corners(float2 p, uint w, uint h, int* x0, int* y0, int* x1, int* y1) {
    p -= 0.5f;
    const float2 f = floor(p);
    *x0 = ((int)f.x % (int)w + (int)w) % (int)w;
    *y0 = ((int)f.y % (int)h + (int)h) % (int)h;
    *x1 = (*x0 + 1) % (int)w;
    *y1 = (*y0 + 1) % (int)h;
    return p - f;
}

__kernel void texel_fetch_buffer(__global const float* texels, const uint w, const uint h, const uint lookups, __global float* out) {
    const uint i = get_global_id(0);
    float4 sum = (float4)(0);
    for (uint k = 0; k < lookups; ++k) {
        int x0, y0, x1, y1;
        const float2 a = corners(position(i, k, w, h), w, h, &x0, &y0, &x1, &y1);
        sum += (1 - a.x) * (1 - a.y) * vload4(y0 * w + x0, texels) + a.x * (1 - a.y) * vload4(y0 * w + x1, texels) +
               (1 - a.x) * a.y * vload4(y1 * w + x0, texels) + a.x * a.y * vload4(y1 * w + x1, texels);
    }
    out[i] = sum.x + sum.y + sum.z + sum.w;
}

__kernel void texel_fetch_image(__read_only image2d_t texels, const uint w, const uint h, const uint lookups, __global float* out) {
    const sampler_t nearest = CLK_NORMALIZED_COORDS_FALSE | CLK_ADDRESS_CLAMP_TO_EDGE | CLK_FILTER_NEAREST;
    const uint i = get_global_id(0);
    float4 sum = (float4)(0);
    for (uint k = 0; k < lookups; ++k) {
        int x0, y0, x1, y1;
        const float2 a = corners(position(i, k, w, h), w, h, &x0, &y0, &x1, &y1);
        sum += (1 - a.x) * (1 - a.y) * read_imagef(texels, nearest, (int2)(x0, y0)) +
               a.x * (1 - a.y) * read_imagef(texels, nearest, (int2)(x1, y0)) +
               (1 - a.x) * a.y * read_imagef(texels, nearest, (int2)(x0, y1)) + a.x * a.y * read_imagef(texels, nearest, (int2)(x1, y1));
    }
    out[i] = sum.x + sum.y + sum.z + sum.w;
}

__kernel void texel_fetch_image_linear(__read_only image2d_t texels, const uint w, const uint h, const uint lookups,
                                       __global float* out) {
    const sampler_t linear = CLK_NORMALIZED_COORDS_TRUE | CLK_ADDRESS_REPEAT | CLK_FILTER_LINEAR;
    const uint i = get_global_id(0);
    float4 sum = (float4)(0);
    for (uint k = 0; k < lookups; ++k) {
        const float2 p = position(i, k, w, h);
        sum += read_imagef(texels, linear, p / (float2)((float)w, (float)h));
    }
    out[i] = sum.x + sum.y + sum.z + sum.w;
}
