/* Photon merging over a ray width (kernels/ray_width.cl): particles leave photons
 * (ST_PHOTON_DEPOSITS, kernels/light.cl) and camera paths gather them at visible points
 * (ST_VISIBLE_POINTS, kernels/path.cl), through the pass's grid (kernels/photon_grid.cl). No
 * include guard: included once per width. */

#ifdef ST_PHOTON_DEPOSITS
/* A photon for each ray in `in`, where it meets surface s, into the buffer's next free slot: its
 * power per lane (a packet ray's lane alone), its direction and its lane group. Past the buffer's
 * capacity it is counted, not kept (the host makes room for the next pass). */
inline void W(deposit_photons)(const SceneRefs* sc, const W(Branch)* b, const W(Surface)* s, uint group, rmask_t in) {
    __global StPhotonGrid* g = sc->photon_grid;
    ST_EACH_RAY(in) {
        const uint slot = atomic_inc((volatile __global uint*)&g->claimed);
        if (slot < g->capacity) {
            __global StPhoton* ph = sc->photons + slot;
            vstore3(convert_float3(ST_RAY_VEC3(s->p)), 0, ph->position);
            vstore3(convert_float3(ST_RAY_VEC3(b->ray.direction)), 0, ph->direction);
            ph->group = group;
#if ST_RAY_WIDTH == 1
            ph->lane = b->lane < 0 ? ST_PHOTON_EVERY_LANE : (uint)b->lane;
            const lanes_t power = b->weight;
#else
            ph->lane = l_;
            lanes_t power = (lanes_t)(0);
            set_lane(&power, l_, lane_of(b->weight, l_));
#endif
#if ST_LANE_WIDTH == 16
            vstore16(ST_FLOAT_LANES(power), 0, ph->power);
#else
            ph->power[0] = (float)power;
#endif
        }
    }
}
#endif

#ifdef ST_VISIBLE_POINTS
/* A visible point's gather: where it is, the cells its sphere of radius r touches, and which
 * photons count (its lane group; a packet ray's own lane). */
typedef struct {
    real3 p;
    real r2;
    int3 lo, hi;
    uint group;
    uint ray; /* width 16: the ray (and lane) gathering */
#ifdef ST_HAS_MESH
    real3 nf, n;
#endif
} W(Gather);

/* Over the photons near a visible point, f(wi, -photon direction) x power per lane: the largest
 * (first sweep), or the sum in fixed point of `unit` (second sweep: integers add up to the same
 * total in any order, and the cells' photons come in whatever order the grid's atomics left). */
inline void W(sweep_photons)(const SceneRefs* sc, const W(Scatter)* bs, const W(Surface)* s, const W(Branch)* b,
                             const W(Gather)* at, lanes_t per_unit, bool summing, lanes_t* largest, fixed_lanes_t* sum) {
    __global const StPhotonGrid* g = sc->photon_grid;
    __global const uint* cells = sc->photon_cells;
    __global const uint* items = cells + g->table_mask + 2u;
    for (int z = at->lo.z; z <= at->hi.z; ++z)
        for (int y = at->lo.y; y <= at->hi.y; ++y)
            for (int x = at->lo.x; x <= at->hi.x; ++x) {
                const int3 c = (int3)(x, y, z);
                const uint h = photon_cell_hash(g, c);
                for (uint k = cells[h]; k < cells[h + 1]; ++k) {
                    __global const StPhoton* ph = sc->photons + items[k];
                    if (ph->group != at->group) continue;
#if ST_RAY_WIDTH == 16
                    if (ph->lane != at->ray && ph->lane != ST_PHOTON_EVERY_LANE) continue; /* not the ray's lane */
#endif
                    const real3 q = photon_position(ph), d = q - at->p;
                    if (dot(d, d) > at->r2 || any(photon_cell_of(g, q) != c)) continue; /* another cell of the entry */
                    const real3 toward_light = -photon_direction(ph);
                    lanes_t f = W(scatter_f)(bs, b->ray.direction, RVEC3(toward_light), s->n);
#ifdef ST_HAS_MESH
                    /* Photons arrive with the geometric cosine in their density (as in particle_scatter). */
                    const real cos_g = fabs(dot(toward_light, at->nf));
                    f *= cos_g > 0 ? fabs(dot(toward_light, at->n)) / cos_g : REAL(0.0);
#endif
                    const lanes_t term = f * photon_power(ph);
                    if (summing)
                        *sum += convert_fixed_lanes(rint(term * per_unit));
                    else
                        *largest = fmax(*largest, term);
                }
            }
}

/* The photons' light that the rays in `in` see at their visible points on surface s, per lane:
 * sum over the photons within radius r of f(wi, -photon direction) power / (pi r^2 N) for the
 * pass's N particles, r growing with the camera path's length (a pixel's footprint, StPhotonGrid).
 * Summed in fixed point of the largest term / ST_MERGE_UNITS, so that a render is deterministic
 * for its seed. A packet ray gathers for its own lane (f is evaluated for every ray, and its lane
 * kept). */
#define ST_MERGE_UNITS REAL(68719476736.0) /* 2^36: sums of up to 2^27 photons stay below 2^63 */
inline lanes_t W(merge_photons)(const SceneRefs* sc, const W(Scatter)* bs, const W(Surface)* s, const W(Branch)* b,
                                uint group, rmask_t in) {
    __global const StPhotonGrid* g = sc->photon_grid;
    const real per_particle = REAL(1.0) / (real)max(sc->frame->light_paths, 1u);
    lanes_t out = (lanes_t)(0);
    ST_EACH_RAY(in) {
        W(Gather) at;
        at.p = ST_RAY_VEC3(s->p);
        const real r = fmin((real)g->radius_per_distance * ST_RAY_REAL(b->cam.travelled), (real)g->max_radius);
        at.r2 = r * r;
        at.lo = photon_cell_of(g, at.p - (real3)(r));
        at.hi = photon_cell_of(g, at.p + (real3)(r));
        at.group = group;
        at.ray = ST_LANE;
#ifdef ST_HAS_MESH
        at.nf = ST_RAY_VEC3(s->nf);
        at.n = ST_RAY_VEC3(s->n);
#endif
        lanes_t largest = (lanes_t)(0);
        fixed_lanes_t sum = (fixed_lanes_t)(0);
        W(sweep_photons)(sc, bs, s, b, &at, (lanes_t)(0), false, &largest, &sum);
        const lanes_t per_unit = select((lanes_t)(0), ST_MERGE_UNITS / largest, largest > 0);
        if (max_lane(largest) > 0) W(sweep_photons)(sc, bs, s, b, &at, per_unit, true, &largest, &sum);
        const lanes_t light = convert_lanes(sum) * (largest / ST_MERGE_UNITS) * (per_particle / (ST_PI * at.r2));
#if ST_RAY_WIDTH == 1
        out = at.r2 > 0 ? light : (lanes_t)(0);
#else
        if (at.r2 > 0) set_lane(&out, l_, lane_of(light, l_));
#endif
    }
    return out;
}
#endif
