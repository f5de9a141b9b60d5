/* The float16 multiply-add peak of a device, for the benchmark's reference column: eight
 * independent chains per work-item so the FMA latency is hidden. 2 * 16 * 8 FLOP per iteration. */
__kernel void fma_peak(__global float* out, const int iterations) {
    const float seed = (float)get_global_id(0) * 1e-7f;
    const float16 b = (float16)(0.9999f), c = (float16)(1e-4f);
    float16 x0 = (float16)(seed), x1 = x0 + 1.0f, x2 = x0 + 2.0f, x3 = x0 + 3.0f;
    float16 x4 = x0 + 4.0f, x5 = x0 + 5.0f, x6 = x0 + 6.0f, x7 = x0 + 7.0f;
    for (int i = 0; i < iterations; ++i) {
        x0 = fma(x0, b, c); x1 = fma(x1, b, c); x2 = fma(x2, b, c); x3 = fma(x3, b, c);
        x4 = fma(x4, b, c); x5 = fma(x5, b, c); x6 = fma(x6, b, c); x7 = fma(x7, b, c);
    }
    const float16 s = ((x0 + x1) + (x2 + x3)) + ((x4 + x5) + (x6 + x7));
    out[get_global_id(0)] = s.s0 + s.s1 + s.s2 + s.s3 + s.s4 + s.s5 + s.s6 + s.s7 + s.s8 + s.s9 + s.sa +
                            s.sb + s.sc + s.sd + s.se + s.sf;
}
