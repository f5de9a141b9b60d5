/* Image textures on surfaces (StTexture, kernels/shared/layout.h): texture coordinates of a hit
 * per kind of shape, and the lookup of a texture's texels. The coordinates (docs/scene-format.md,
 * "Image textures") are, before the texture's scale:
 *   sphere      u = 1/2 + atan2(x, z) / 2 pi, v = acos(y) / pi of the unit direction from the
 *               centre: the image's centre faces +z, its top row is the sphere's top (+y)
 *   rectangle   (u, v) in [0, 1]^2 along its two edges from the corner
 *   plane, and the faces of boxes and prisms
 *               world coordinates along two axes of the plane: t1, the world axis least
 *               aligned with the normal n made perpendicular to it, and t2 = t1 x n (a floor
 *               y = 0 maps u = x, v = z; a wall facing +z maps u = x, v = -y)
 *   mesh        the OBJ file's vt, interpolated across each triangle
 * v runs down the image (row 0 at v = 0) and both wrap: a scale of 2 repeats the image twice. */
#ifndef SPECTRACE_TEXTURE_CL
#define SPECTRACE_TEXTURE_CL

#include "texels.cl"

/* World coordinates of p along the plane of unit normal n (t1, t2 above). */
inline real2 planar_uv(real3 p, real3 n) {
    const real3 a = fabs(n);
    const real3 axis = a.x <= a.y && a.x <= a.z ? (real3)(1, 0, 0) : (a.y <= a.z ? (real3)(0, 1, 0) : (real3)(0, 0, 1));
    const real3 t1 = normalize(axis - n * dot(n, axis));
    const real3 t2 = cross(t1, n);
    return (real2)(dot(p, t1), dot(p, t2));
}

/* The sphere's coordinates at p: d the unit direction from its centre. */
inline real2 sphere_uv(real3 d) {
    return equirectangular_uv(d.x, d.z, d.y);
}

/* The rectangle's coordinates at p along its edges (StShape: a = corner, u and v = edge, 1/|edge|^2). */
inline real2 rectangle_uv(__global const StShape* s, real3 p) {
    const real3 q = p - load_real3(s->a);
    return (real2)(dot(q, load_real3(s->u)) * (real)s->u[3], dot(q, load_real3(s->v)) * (real)s->v[3]);
}

/* The mesh triangle's coordinates at barycentric (b1, b2) (StTriangle.uvs; 0 where it has none). */
inline real2 triangle_uv(__global const StTriangle* t, __global const float* attributes, real b1, real b2) {
    if (t->uvs == ST_NO_UVS) return (real2)(0, 0);
    __global const float* q = attributes + (size_t)t->uvs * 4;
    const real b0 = REAL(1.0) - b1 - b2;
    return (real2)(b0 * (real)q[0] + b1 * (real)q[2] + b2 * (real)q[4], b0 * (real)q[1] + b1 * (real)q[3] + b2 * (real)q[5]);
}

inline __global const StTexture* texture_of(__global const float* textures, uint row) {
    return (__global const StTexture*)textures + (row & ~ST_TEXTURE_ROW);
}

/* The taps of texture row `row` at coordinates uv (scaled, both axes wrapping). */
inline TexelTaps texture_taps(__global const float* textures, uint row, real2 uv) {
    __global const StTexture* t = texture_of(textures, row);
    return bilinear_taps(uv.x * (real)t->scale[0] * (real)t->width, uv.y * (real)t->scale[1] * (real)t->height, t->width,
                         t->height, true);
}

#endif
