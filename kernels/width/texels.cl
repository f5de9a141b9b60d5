/* The spectra of texels looked up by kernels/texels.cl, over a ray width (kernels/ray_width.cl):
 * each ray gathers its own four taps (inside ST_EACH_RAY, put_taps), then every lane of their
 * spectra is summed at once: at one ray every lane of its texels' spectra, at 16 rays ray l's own
 * lane of its own texels'. No include guard: included once per width. */

typedef struct {
    rreal_t c0[4], c1[4], c2[4], weight[4];
} W(TexelSpectra);

inline W(TexelSpectra) W(no_texel_spectra)(void) {
    W(TexelSpectra) s;
    for (int k = 0; k < 4; ++k) s.c0[k] = s.c1[k] = s.c2[k] = s.weight[k] = (rreal_t)(0);
    return s;
}

/* Ray `lane`'s taps of the image whose texels start at `texels` (within ST_EACH_RAY: ST_LANE). */
inline void W(put_taps)(W(TexelSpectra)* s, uint lane, __global const float* texels, const TexelTaps* taps) {
    for (int k = 0; k < 4; ++k) {
        const float4 q = vload4(taps->texel[k], texels);
        ST_PUT_REAL_AT(s->c0[k], lane, (real)q.x);
        ST_PUT_REAL_AT(s->c1[k], lane, (real)q.y);
        ST_PUT_REAL_AT(s->c2[k], lane, (real)q.z);
        ST_PUT_REAL_AT(s->weight[k], lane, taps->weight[k] * (real)q.w);
    }
}

/* The weighted sum of the taps' sigmoids at every lane's wavelength. */
inline lanes_t W(texel_spectra_sum)(const SceneRefs* sc, const W(TexelSpectra)* s, uint group) {
    const lanes_t t = spectrum_lanes(sc->spectra, sc->lanes, sc->frame->sigmoid_t_row, group);
    lanes_t sum = (lanes_t)(0);
    for (int k = 0; k < 4; ++k) sum += s->weight[k] * sigmoid_lanes((s->c0[k] * t + s->c1[k]) * t + s->c2[k]);
    return sum;
}
