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
/* A gather: the visible points of the rays in `rays`, the radius r of each, the cells their
 * spheres touch (the union of the rays': a packet's rays, spread a little by dispersion, sweep
 * the grid once together), and which photons count (their lane group; a packet ray's own lane). */
typedef struct {
    rvec3_t p;
    rreal_t r, r2;
    rmask_t rays;
    int3 lo, hi;
    uint group;
#ifdef ST_HAS_MESH
    rvec3_t nf, n;
#endif
} W(Gather);

/* Sets the gather's rays to `rays` and its cells to those their spheres touch; returns how many
 * cells that is. */
inline real W(gather_cells)(__global const StPhotonGrid* g, W(Gather)* at, rmask_t rays) {
    int3 lo = (int3)(INT_MAX), hi = (int3)(INT_MIN);
    ST_EACH_RAY(rays) {
        const real3 p = ST_RAY_VEC3(at->p);
        const real r = ST_RAY_REAL(at->r);
        lo = min(lo, photon_cell_of(g, p - (real3)(r)));
        hi = max(hi, photon_cell_of(g, p + (real3)(r)));
    }
    at->rays = rays;
    at->lo = lo;
    at->hi = hi;
    /* in reals: the widest boxes overflow an int */
    return ((real)hi.x - (real)lo.x + 1) * ((real)hi.y - (real)lo.y + 1) * ((real)hi.z - (real)lo.z + 1);
}

/* The rays of the gather that photon ph may count for: at width 16 only the photon's own lane's
 * ray, unless it carries every lane. */
inline uint W(photon_rays)(const W(Gather)* at, __global const StPhoton* ph) {
#if ST_RAY_WIDTH == 1
    (void)ph;
    return at->rays ? 1u : 0u;
#else
    const uint bits = lane_bits(at->rays);
    return ph->lane == ST_PHOTON_EVERY_LANE ? bits : ph->lane < 16u ? bits & (1u << ph->lane) : 0u;
#endif
}

/* Of those rays (bits), the ones whose sphere holds the photon at q. */
inline rmask_t W(photon_within)(const W(Gather)* at, uint bits, real3 q) {
#if ST_RAY_WIDTH == 1
    const real3 d = q - at->p;
    return bits && !(dot(d, d) > at->r2);
#else
    rmask_t within = (rmask_t)(0);
    while (bits) {
        const uint l = next_lane(&bits);
        const real3 d = q - lane3_of(at->p, l);
        if (!(dot(d, d) > lane_of(at->r2, l))) within |= lane_mask(l);
    }
    return within;
#endif
}

#ifdef ST_HAS_MESH
/* Photons arrive with the geometric cosine in their density (as in particle_scatter): the shading
 * normal's cosine over it, per ray of `within`. */
inline rreal_t W(photon_shading)(const W(Gather)* at, real3 toward_light, rmask_t within) {
    rreal_t k = (rreal_t)(0);
    ST_EACH_RAY(within) {
        const real cos_g = fabs(dot(toward_light, ST_RAY_VEC3(at->nf)));
        ST_PUT_REAL(k, cos_g > 0 ? fabs(dot(toward_light, ST_RAY_VEC3(at->n))) / cos_g : REAL(0.0));
    }
    return k;
}
#endif

/* A photon's term at the gather's rays of `within`: f(wi, -photon direction) x power per lane,
 * each ray's in its own lane (width 16) or in all (width 1). */
inline lanes_t W(photon_term)(const W(Scatter)* bs, const W(Surface)* s, const W(Branch)* b, const W(Gather)* at,
                              __global const StPhoton* ph, rmask_t within) {
    const real3 toward_light = -photon_direction(ph);
    lanes_t f = W(scatter_f)(bs, b->ray.direction, RVEC3(toward_light), s->n);
#ifdef ST_HAS_MESH
    f *= W(photon_shading)(at, toward_light, within);
#else
    (void)at;
    (void)within;
#endif
    return f * photon_power(ph);
}

/* The rays of `within` as lane bits, and back (width 1: 1). */
inline uint W(ray_bits)(rmask_t within) {
#if ST_RAY_WIDTH == 1
    return within ? 1u : 0u;
#else
    return lane_bits(within);
#endif
}
inline rmask_t W(rays_of_bits)(uint bits) {
#if ST_RAY_WIDTH == 1
    return bits != 0;
#else
    const lint_t lane = (lint_t)(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
    return ST_LMASK((((lint_t)((int)bits) >> lane) & 1) != 0);
#endif
}

/* What the first sweep of a gather keeps of the photons it counted, so that the sum needs no second
 * sweep of the cells (the same terms in the same units give the same sum): up to ST_GATHER_KEPT
 * photons; past that it counts on, and the cells are swept again. */
#define ST_GATHER_KEPT 64
typedef struct {
    uint count;
    uint photon[ST_GATHER_KEPT];
    uint rays[ST_GATHER_KEPT]; /* the rays it counts for, as lane bits */
} W(KeptPhotons);

/* Adds a term in fixed point of per_unit at the rays of `within`. */
inline void W(add_term)(lanes_t term, lanes_t per_unit, rmask_t within, fixed_lanes_t* sum) {
#if ST_RAY_WIDTH == 1
    (void)within;
    *sum += convert_fixed_lanes(rint(term * per_unit));
#else
    *sum += select((fixed_lanes_t)(0), convert_fixed_lanes(rint(term * per_unit)), convert_long16(within));
#endif
}

/* Over the photons near the gather's visible points, their terms: the largest per lane (first
 * sweep, keeping the photons it counts in *kept), or the sum in fixed point of `unit` (second
 * sweep: integers add up to the same total in any order, and the cells' photons come in whatever
 * order the grid's atomics left). */
inline void W(sweep_photons)(const SceneRefs* sc, const W(Scatter)* bs, const W(Surface)* s, const W(Branch)* b,
                             const W(Gather)* at, lanes_t per_unit, bool summing, lanes_t* largest, fixed_lanes_t* sum,
                             W(KeptPhotons)* kept) {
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
                    const uint rays = W(photon_rays)(at, ph);
                    if (rays == 0) continue;
                    const real3 q = photon_position(ph);
                    const rmask_t within = W(photon_within)(at, rays, q);
                    if (!m_any(within) || any(photon_cell_of(g, q) != c)) continue; /* or another cell of the entry */
                    const lanes_t term = W(photon_term)(bs, s, b, at, ph, within);
                    if (summing) {
                        W(add_term)(term, per_unit, within, sum);
                        continue;
                    }
#if ST_RAY_WIDTH == 1
                    *largest = fmax(*largest, term);
#else
                    *largest = select(*largest, fmax(*largest, term), within);
#endif
                    if (kept->count < ST_GATHER_KEPT) {
                        kept->photon[kept->count] = items[k];
                        kept->rays[kept->count] = W(ray_bits)(within);
                    }
                    ++kept->count;
                }
            }
}

#define ST_MERGE_UNITS REAL(68719476736.0) /* 2^36: sums of up to 2^27 photons stay below 2^63 */

/* Both sweeps of one gather's rays: the largest term, then the sum in units of it (of the kept
 * photons, or of the cells again where there were too many to keep). */
inline void W(gather_sweeps)(const SceneRefs* sc, const W(Scatter)* bs, const W(Surface)* s, const W(Branch)* b,
                             const W(Gather)* at, lanes_t* largest, fixed_lanes_t* sum) {
    W(KeptPhotons) kept;
    kept.count = 0;
    W(sweep_photons)(sc, bs, s, b, at, (lanes_t)(0), false, largest, sum, &kept);
    if (!(max_lane(*largest) > 0)) return;
    const lanes_t per_unit = select((lanes_t)(0), ST_MERGE_UNITS / *largest, *largest > 0);
    if (kept.count > ST_GATHER_KEPT) {
        W(sweep_photons)(sc, bs, s, b, at, per_unit, true, largest, sum, &kept);
        return;
    }
    for (uint i = 0; i < kept.count; ++i) {
        const rmask_t within = W(rays_of_bits)(kept.rays[i]);
        W(add_term)(W(photon_term)(bs, s, b, at, sc->photons + kept.photon[i], within), per_unit, within, sum);
    }
}

/* The photons' light that the rays in `in` see at their visible points on surface s, per lane:
 * sum over the photons within radius r of f(wi, -photon direction) power / (pi r^2 N) for the
 * pass's N particles, r growing with the camera path's length (a pixel's footprint, StPhotonGrid).
 * Summed in fixed point of the largest term / ST_MERGE_UNITS, so that a render is deterministic
 * for its seed. A packet's rays gather together, each for its own lane, unless their spheres lie
 * so far apart that sweeping the cells between them would cost more than one sweep each. */
inline lanes_t W(merge_photons)(const SceneRefs* sc, const W(Scatter)* bs, const W(Surface)* s, const W(Branch)* b,
                                uint group, rmask_t in) {
    if (!m_any(in)) return (lanes_t)(0);
    __global const StPhotonGrid* g = sc->photon_grid;
    const real per_particle = REAL(1.0) / (real)max(sc->frame->light_paths, 1u);
    W(Gather) at;
    at.p = s->p;
    at.r = fmin((real)g->radius_per_distance * b->cam.travelled, (real)g->max_radius);
    at.r2 = at.r * at.r;
    at.group = group;
#ifdef ST_HAS_MESH
    at.nf = s->nf;
    at.n = s->n;
#endif
    lanes_t largest = (lanes_t)(0);
    fixed_lanes_t sum = (fixed_lanes_t)(0);
#if ST_RAY_WIDTH == 16
    real apart = 0;
    ST_EACH_RAY(in) { apart += W(gather_cells)(g, &at, lane_mask(l_)); }
    if (W(gather_cells)(g, &at, in) > apart) {
        ST_EACH_RAY(in) {
            W(gather_cells)(g, &at, lane_mask(l_));
            W(gather_sweeps)(sc, bs, s, b, &at, &largest, &sum);
        }
    } else
#else
    W(gather_cells)(g, &at, in);
#endif
    W(gather_sweeps)(sc, bs, s, b, &at, &largest, &sum);
    const lanes_t light = convert_lanes(sum) * (largest / ST_MERGE_UNITS) * (per_particle / (ST_PI * at.r2));
    return r_select((lanes_t)(0), light, in & (at.r2 > 0));
}
#endif
