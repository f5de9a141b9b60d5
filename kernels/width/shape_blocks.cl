/* One ray against spheres, planes and rectangles eight at a time (StShapeBlock,
 * kernels/shared/layout.h): the tests of width/shapes.cl with the vector lanes across the shapes.
 * Width 1 only: a packet tests each shape with its 16 rays (width/shapes.cl). Convex shapes stay
 * one by one. No include guard: included once per width. */
#ifndef SPECTRACE_SHAPE_BLOCKS_ONCE
#define SPECTRACE_SHAPE_BLOCKS_ONCE
#if defined(ST_HAS_SPHERE) || defined(ST_HAS_PLANE) || defined(ST_HAS_RECTANGLE)
#define ST_HAS_SHAPE_BLOCKS
#endif
/* Eight dot products, rounded as the built-in dot of one real3 is (no fused multiply-add), so
 * that the blocks find the same distances as the one-shape tests. */
inline real8 dot8(real8 ax, real8 ay, real8 az, real8 bx, real8 by, real8 bz) {
#pragma OPENCL FP_CONTRACT OFF
    return ax * bx + ay * by + az * bz;
}
#define ST_DOT8 dot8
#endif

#if ST_RAY_WIDTH == 1 && defined(ST_HAS_SHAPE_BLOCKS)
/* The distance along the ray to each shape of block b closer than t_max: -1 where it misses, and
 * in the unused lanes. */
inline real8 block_distances(__global const StShapeBlock* b, const Ray* ray, real t_max) {
    const real3 o = ray->origin, d = ray->direction;
    const real8 px = load_real8(b->row[0]), py = load_real8(b->row[1]), pz = load_real8(b->row[2]);
    real8 t = (real8)(-1);
#ifdef ST_HAS_SPHERE
    if (b->kind == ST_SHAPE_SPHERE) {
        /* Robust ray/sphere, as intersect_sphere. */
        const real8 r = load_real8(b->row[3]);
        const real8 fx = o.x - px, fy = o.y - py, fz = o.z - pz;
        const real8 bb = -ST_DOT8(fx, fy, fz, d.x, d.y, d.z);
        const real8 kx = fx + d.x * bb, ky = fy + d.y * bb, kz = fz + d.z * bb;
        const real8 disc = r * r - ST_DOT8(kx, ky, kz, kx, ky, kz);
        if (!any_set(disc >= 0)) return t; /* most rays miss every sphere: skip the roots */
        const real8 c = ST_DOT8(fx, fy, fz, fx, fy, fz) - r * r;
        const real8 q = bb + copysign(sqrt(fmax(disc, (real8)(0))), bb);
        const real8 t0 = c / q, t_near = fmin(t0, q), t_far = fmax(t0, q);
        t = select(t, t_far, (t_far > 0) & (t_far < t_max));
        t = select(t, t_near, (t_near > 0) & (t_near < t_max));
        t = select(t, (real8)(-1), disc < 0);
    }
#endif
#if defined(ST_HAS_PLANE) || defined(ST_HAS_RECTANGLE)
    if (b->kind != ST_SHAPE_SPHERE) {
        const real8 nx = load_real8(b->row[3]), ny = load_real8(b->row[4]), nz = load_real8(b->row[5]);
        const real8 denom = ST_DOT8(nx, ny, nz, d.x, d.y, d.z);
        const real8 tp = ST_DOT8(px - o.x, py - o.y, pz - o.z, nx, ny, nz) / denom;
        t = select(t, tp, (denom != 0) & (tp > 0) & (tp < t_max));
#ifdef ST_HAS_RECTANGLE
        if (b->kind == ST_SHAPE_RECTANGLE && any_set(t > 0)) {
            const real8 wx = o.x + d.x * t - px, wy = o.y + d.y * t - py, wz = o.z + d.z * t - pz;
            const real8 a = ST_DOT8(wx, wy, wz, load_real8(b->row[6]), load_real8(b->row[7]), load_real8(b->row[8])) *
                            load_real8(b->row[9]);
            const real8 c = ST_DOT8(wx, wy, wz, load_real8(b->row[10]), load_real8(b->row[11]), load_real8(b->row[12])) *
                            load_real8(b->row[13]);
            t = select((real8)(-1), t, (t > 0) & (a >= 0) & (a <= 1) & (c >= 0) & (c <= 1));
        }
#endif
    }
#endif
    return select((real8)(-1), t, first_lanes8(b->count));
}

#endif
