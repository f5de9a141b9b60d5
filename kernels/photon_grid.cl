/* Photon merging's hash grid (StPhotonGrid, kernels/shared/layout.h), built on the device each
 * pass by a counting sort over the pass's photons: photon_grid_count counts the
 * photons of each hash-table entry, photon_grid_scan turns the counts into each entry's end, and
 * photon_grid_fill moves every photon's index in below its entry's end, so that the ends become
 * starts and entry h holds [cells[h], cells[h + 1]). The atomics leave an entry's photons in
 * whatever order the work-items ran: the gathers add them up in fixed point, in which order does
 * not matter (kernels/width/photons.cl). Cells are cubes of side cell_size; cells whose
 * coordinates hash alike share an entry, so a gather keeps only the photons of the cell it visits. */
#ifndef SPECTRACE_PHOTON_GRID_CL
#define SPECTRACE_PHOTON_GRID_CL

#include "common.cl"

#ifdef ST_PHOTON_MERGING
/* Lanes of 64-bit fixed point (a gather's sum, kernels/width/photons.cl). */
#if ST_LANE_WIDTH == 16
typedef long16 fixed_lanes_t;
#define convert_fixed_lanes(x) convert_long16(x)
#else
typedef long fixed_lanes_t;
#define convert_fixed_lanes(x) convert_long(x)
#endif

#define ST_CELL_LIMIT REAL(1.0e9) /* cell coordinates stay within int */

inline int3 photon_cell_of(__global const StPhotonGrid* g, real3 p) {
    const real3 c = clamp(floor(p * (real)g->inv_cell_size), (real3)(-ST_CELL_LIMIT), (real3)(ST_CELL_LIMIT));
    return convert_int3(c);
}

inline uint photon_cell_hash(__global const StPhotonGrid* g, int3 c) {
    return (((uint)c.x * 73856093u) ^ ((uint)c.y * 19349663u) ^ ((uint)c.z * 83492791u)) & g->table_mask;
}

inline real3 photon_position(__global const StPhoton* p) { return (real3)(p->position[0], p->position[1], p->position[2]); }
inline real3 photon_direction(__global const StPhoton* p) { return (real3)(p->direction[0], p->direction[1], p->direction[2]); }

/* The photon's power per lane of its group. */
inline lanes_t photon_power(__global const StPhoton* p) {
#if ST_LANE_WIDTH == 16
    return convert_lanes(vload16(0, p->power));
#else
    return (real)p->power[0];
#endif
}

#ifdef ST_PHOTON_GRID_KERNELS
/* Count and fill run over the stored photons, one work-item each, the scan once. */
inline uint photon_entry(__global const StPhotonGrid* g, __global const StPhoton* p) {
    return photon_cell_hash(g, photon_cell_of(g, photon_position(p)));
}

inline bool photon_stored(__global const StPhotonGrid* g, uint i) { return i < min(g->claimed, g->capacity); }

__kernel void photon_grid_count(ST_PHOTON_GRID_ARGS(ST_PARAM, ST_COMMA)) {
    const uint i = get_global_id(0);
    if (photon_stored(photon_grid, i)) atomic_inc(photon_cells + photon_entry(photon_grid, photons + i));
}

/* One work-item: each entry's count becomes its end, and entry table_mask + 1 holds the total. */
__kernel void photon_grid_scan(ST_PHOTON_GRID_ARGS(ST_PARAM, ST_COMMA)) {
    if (get_global_id(0) != 0) return;
    const uint entries = photon_grid->table_mask + 1;
    uint sum = 0;
    for (uint h = 0; h < entries; ++h) {
        sum += photon_cells[h];
        photon_cells[h] = sum;
    }
    photon_cells[entries] = sum;
}

__kernel void photon_grid_fill(ST_PHOTON_GRID_ARGS(ST_PARAM, ST_COMMA)) {
    const uint i = get_global_id(0);
    if (!photon_stored(photon_grid, i)) return;
    __global uint* items = photon_cells + photon_grid->table_mask + 2u;
    items[atomic_dec(photon_cells + photon_entry(photon_grid, photons + i)) - 1u] = i;
}
#endif

#endif /* ST_PHOTON_MERGING */
#endif
