/* The environment map's radiance towards each ray's direction (kernels/environment.cl), for the
 * rays in mask: at one ray every lane of its texels' spectra, at 16 rays ray l's own lane of its
 * own texels'. No include guard: included once per width. */
inline lanes_t W(environment_radiance)(const SceneRefs* sc, rvec3_t d, uint group, rmask_t mask) {
    rreal_t c0[4], c1[4], c2[4], weight[4];
    for (int k = 0; k < 4; ++k) c0[k] = c1[k] = c2[k] = weight[k] = (rreal_t)(0);
    ST_EACH_RAY(mask) {
        const EnvironmentTaps taps = environment_taps(sc->frame, ST_RAY_VEC3(d));
        for (int k = 0; k < 4; ++k) {
            const float4 q = vload4(taps.texel[k], sc->environment);
            ST_PUT_REAL(c0[k], (real)q.x);
            ST_PUT_REAL(c1[k], (real)q.y);
            ST_PUT_REAL(c2[k], (real)q.z);
            ST_PUT_REAL(weight[k], taps.weight[k] * (real)q.w);
        }
    }
    const lanes_t t = spectrum_lanes(sc->spectra, sc->lanes, sc->frame->environment_t_row, group);
    lanes_t sum = (lanes_t)(0);
    for (int k = 0; k < 4; ++k) sum += weight[k] * sigmoid_lanes((c0[k] * t + c1[k]) * t + c2[k]);
    return sum * spectrum_lanes(sc->spectra, sc->lanes, sc->frame->environment_white_row, group);
}
