/* The built-in maths the kernels choose between (kernels/common.cl, sin_turn and pow_positive;
 * kernels/texels.cl, equirectangular_uv and wrap_texel_of): each kernel evaluates one form `calls` times per work-item on arguments a
 * golden-ratio sequence spreads over [0, 1), as a sampled azimuth or a cosine would be. `loop`
 * does the same work without the call, so the difference is the call's cost. */
#define TURN_SEQUENCE(T, u) ((u) = (u) + (T)(0.61803399f), (u) = (u) - floor(u))
#define SEED1 ((float)get_global_id(0) * 1e-5f + 0.1f)
#define SEED16 ((float16)(SEED1) + (float16)(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15) * 0.01f)
#define SUM16(a) ((a).s0 + (a).s3 + (a).s7 + (a).sf)
#define MATHS_KERNEL(name, T, seed, sum, expr)                                 \
    __kernel void name(__global float* out, const int calls) {                \
        T a = (T)(0), u = seed;                                                \
        for (int i = 0; i < calls; ++i) {                                      \
            a += expr;                                                         \
            TURN_SEQUENCE(T, u);                                               \
        }                                                                      \
        out[get_global_id(0)] = sum(a);                                        \
    }
#define SCALAR(a) (a)
inline float sincos_sum1(float u) { float c; const float s = sincos(2.0f * 3.14159265f * u, &c); return s + c; }
inline float16 sincos_sum16(float16 u) { float16 c; const float16 s = sincos(2.0f * 3.14159265f * u, &c); return s + c; }

MATHS_KERNEL(loop1, float, SEED1, SCALAR, u)
MATHS_KERNEL(sincos_2pi_u1, float, SEED1, SCALAR, sincos_sum1(u))
MATHS_KERNEL(sinpi_cospi_2u1, float, SEED1, SCALAR, sinpi(2.0f * u) + cospi(2.0f * u))
MATHS_KERNEL(pow1, float, SEED1, SCALAR, pow(u, 37.0f))
MATHS_KERNEL(powr1, float, SEED1, SCALAR, powr(u, 37.0f))
MATHS_KERNEL(exp2_log2_1, float, SEED1, SCALAR, exp2(37.0f * log2(u)))
MATHS_KERNEL(atan2_1, float, SEED1, SCALAR, atan2(u - 0.5f, 0.3f - u) * 0.15915494f)
MATHS_KERNEL(atan2pi_1, float, SEED1, SCALAR, atan2pi(u - 0.5f, 0.3f - u) * 0.5f)
MATHS_KERNEL(acos1, float, SEED1, SCALAR, acos(2.0f * u - 1.0f) * 0.31830989f)
MATHS_KERNEL(acospi1, float, SEED1, SCALAR, acospi(2.0f * u - 1.0f))
MATHS_KERNEL(fmod1, float, SEED1, SCALAR, (float)(int)fmod(floor(u * 3000.0f - 1500.0f), 1024.0f))
MATHS_KERNEL(int_remainder1, float, SEED1, SCALAR, (float)((int)floor(u * 3000.0f - 1500.0f) % 1024))
MATHS_KERNEL(loop16, float16, SEED16, SUM16, u)
MATHS_KERNEL(sincos_2pi_u16, float16, SEED16, SUM16, sincos_sum16(u))
MATHS_KERNEL(sinpi_cospi_2u16, float16, SEED16, SUM16, sinpi(2.0f * u) + cospi(2.0f * u))
MATHS_KERNEL(pow16, float16, SEED16, SUM16, pow(u, (float16)(37.0f)))
MATHS_KERNEL(exp2_log2_16, float16, SEED16, SUM16, exp2(37.0f * log2(u)))
