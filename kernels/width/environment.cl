/* The environment map's radiance towards each ray's direction (kernels/environment.cl), for the
 * rays in mask: at one ray every lane of its texels' spectra, at 16 rays ray l's own lane of its
 * own texels' (width/texels.cl). No include guard: included once per width. */
inline lanes_t W(environment_radiance)(const SceneRefs* sc, rvec3_t d, uint group, rmask_t mask) {
    W(TexelSpectra) s = W(no_texel_spectra)();
    ST_EACH_RAY(mask) {
        const TexelTaps taps = environment_taps(sc->frame, ST_RAY_VEC3(d));
        W(put_taps)(&s, ST_LANE, sc->environment, &taps);
    }
    return W(texel_spectra_sum)(sc, &s, group) * spectrum_lanes(sc->spectra, sc->lanes, sc->frame->environment_white_row, group);
}
