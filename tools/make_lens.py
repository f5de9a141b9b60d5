#!/usr/bin/env python3
"""Writes scenes/meshes/biconvex-lens.obj: a symmetric biconvex lens, its two spherical caps with
smooth vertex normals (the renderer refracts about the interpolated normal, so the facets do not
show in its caustic) joined by a cylindrical edge.

The lens lies in the x-z plane with its axis along y, centred on the origin: aperture radius 1,
surfaces of radius of curvature RC = 6.32 (so that an N-SF11 lens, n = 1.791 at 550 nm, has a
focal length of 4 apertures radii by the lensmaker's equation, 1/f = (n - 1)(2/RC) - (n - 1)^2 t
/ (n RC^2)), edge 0.04 thick. Scale it in the scene: a radius of 0.05 m makes a 10 cm magnifier.

    python3 tools/make_lens.py [out.obj]
"""
import math
import sys

RC, EDGE = 6.32, 0.04
RINGS, SEGMENTS = 32, 96
sag = RC - math.sqrt(RC * RC - 1.0)
half = EDGE / 2 + sag  # centre half-thickness

positions, normals, faces = [], [], []


def vertex(p, n):
    positions.append(p)
    length = math.sqrt(sum(c * c for c in n))
    normals.append(tuple(c / length for c in n))
    return len(positions)  # OBJ indices start at 1


def cap(sign):
    """The cap on the +y (sign 1) or -y (sign -1) side: a centre vertex and RINGS rings, the last
    at the rim (radius 1); normals from the sphere's centre at y = sign (half - RC)."""
    centre_y = sign * (half - RC)
    apex = vertex((0.0, sign * half, 0.0), (0.0, sign, 0.0))
    rings = []
    for i in range(1, RINGS + 1):
        r = i / RINGS
        y = centre_y + sign * math.sqrt(RC * RC - r * r)
        ring = []
        for j in range(SEGMENTS):
            a = 2 * math.pi * j / SEGMENTS
            p = (r * math.cos(a), y, r * math.sin(a))
            ring.append(vertex(p, (p[0], p[1] - centre_y, p[2])))
        rings.append(ring)
    # Outward winding: counter-clockwise seen from outside (from +y for the top cap).
    def tri(a, b, c):
        faces.append((a, b, c) if sign < 0 else (a, c, b))
    for j in range(SEGMENTS):
        tri(apex, rings[0][j], rings[0][(j + 1) % SEGMENTS])
    for i in range(RINGS - 1):
        for j in range(SEGMENTS):
            k = (j + 1) % SEGMENTS
            tri(rings[i][j], rings[i + 1][j], rings[i + 1][k])
            tri(rings[i][j], rings[i + 1][k], rings[i][k])


cap(1)
cap(-1)
# The edge: a band between the rims, radial normals (its own vertices: the caps' normals differ).
top, bottom = [], []
for j in range(SEGMENTS):
    a = 2 * math.pi * j / SEGMENTS
    c, s = math.cos(a), math.sin(a)
    top.append(vertex((c, EDGE / 2, s), (c, 0.0, s)))
    bottom.append(vertex((c, -EDGE / 2, s), (c, 0.0, s)))
for j in range(SEGMENTS):
    k = (j + 1) % SEGMENTS
    faces.append((bottom[j], top[j], top[k]))
    faces.append((bottom[j], top[k], bottom[k]))


def signed_volume():
    v = 0.0
    for a, b, c in faces:
        p, q, r = positions[a - 1], positions[b - 1], positions[c - 1]
        v += (p[0] * (q[1] * r[2] - q[2] * r[1]) - p[1] * (q[0] * r[2] - q[2] * r[0]) + p[2] * (q[0] * r[1] - q[1] * r[0])) / 6
    return v


volume = signed_volume()
assert volume > 0, "faces must wind outward"
out = sys.argv[1] if len(sys.argv) > 1 else "scenes/meshes/biconvex-lens.obj"
with open(out, "w") as f:
    f.write(f"# Biconvex lens, aperture radius 1, radius of curvature {RC}, edge {EDGE}, centre thickness {2 * half:.5f};"
            f" tools/make_lens.py\n")
    for p in positions:
        f.write("v %.6f %.6f %.6f\n" % p)
    for n in normals:
        f.write("vn %.6f %.6f %.6f\n" % n)
    for a, b, c in faces:
        f.write(f"f {a}//{a} {b}//{b} {c}//{c}\n")
exact = math.pi * EDGE + 2 * math.pi * sag * sag * (3 * RC - sag) / 3  # the edge cylinder and two spherical caps
print(f"{out}: {len(positions)} vertices, {len(faces)} triangles, volume {volume:.5f} (the smooth lens: {exact:.5f})")
