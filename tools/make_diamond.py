#!/usr/bin/env python3
"""Writes scenes/meshes/round-brilliant.obj: a round brilliant cut diamond from Tolkowsky's (1919)
proportions, as the intersection of its 57 facet half-spaces plus a 64-sided girdle.

Proportions, as fractions of the girdle diameter (1): table 0.53, crown angle 34.5 degrees,
pavilion angle 40.75 degrees, girdle 0.02 thick; star facets reach half way from the table to the
girdle, lower girdle facets three quarters of the way to the culet. The stone sits with its girdle
centre at the origin, table up (+y), diameter 1. Needs numpy and scipy (Debian: python3-scipy).

    python3 tools/make_diamond.py [out.obj]
"""
import math
import sys

import numpy as np
from scipy.spatial import ConvexHull, HalfspaceIntersection

TABLE, CROWN, PAVILION, GIRDLE = 0.53, math.radians(34.5), math.radians(40.75), 0.02
R = 0.5  # girdle radius
crown_h = (R - TABLE / 2) * math.tan(CROWN)
pavilion_h = R * math.tan(PAVILION)
top, girdle_top, girdle_bottom, culet = GIRDLE / 2 + crown_h, GIRDLE / 2, -GIRDLE / 2, -GIRDLE / 2 - pavilion_h

planes = []  # (normal, offset): points x with normal . x <= offset


def plane_through(p0, p1, p2, inside=(0.0, 0.0, 0.0)):
    """The half-space bounded by the plane through three points that holds `inside`."""
    p0, p1, p2 = map(np.asarray, (p0, p1, p2))
    n = np.cross(p1 - p0, p2 - p0)
    n /= np.linalg.norm(n)
    if n @ (np.asarray(inside) - p0) > 0:
        n = -n
    planes.append((n, n @ p0))


def ring(radius, y, angle):
    return np.array([radius * math.cos(angle), y, radius * math.sin(angle)])


planes.append((np.array([0.0, 1.0, 0.0]), top))  # the table
for k in range(64):  # the girdle
    a = 2 * math.pi * (k + 0.5) / 64
    planes.append((np.array([math.cos(a), 0.0, math.sin(a)]), R))
t = TABLE / 2 / math.cos(math.pi / 8)  # the table octagon's corner radius
star_r = (t + R) / 2
for k in range(8):
    a0 = 2 * math.pi * k / 8  # a main direction (table corner, bezel and pavilion main axis)
    a1 = a0 + math.pi / 8
    # Crown: the bezel (kite) through a table corner and the girdle below it, tilted at the crown angle.
    n = np.array([math.cos(a0) * math.sin(CROWN), math.cos(CROWN), math.sin(a0) * math.sin(CROWN)])
    planes.append((n, n @ ring(R, girdle_top, a0)))
    # Star facets: between two table corners, down to the star point half way to the girdle.
    y_star = top - (star_r * math.cos(math.pi / 8) - TABLE / 2) * math.tan(CROWN) * 0.8
    plane_through(ring(t, top, a0), ring(t, top, a0 + math.pi / 4), ring(star_r, y_star, a1))
    # Upper girdle facets: a star point, the girdle under it and the girdle under a bezel's corner.
    for s in (-1, 1):
        plane_through(ring(star_r, y_star, a1), ring(R, girdle_top, a1), ring(R, girdle_top, a1 + s * math.pi / 8))
    # Pavilion: the main facet through the culet, tilted at the pavilion angle.
    n = np.array([math.cos(a0) * math.sin(PAVILION), -math.cos(PAVILION), math.sin(a0) * math.sin(PAVILION)])
    planes.append((n, n @ np.array([0.0, culet, 0.0])))
    # Lower girdle facets: from the girdle between two mains down 3/4 of the way to the culet.
    y_low = girdle_bottom - 0.75 * pavilion_h
    r_low = R * 0.25
    for s in (-1, 1):
        plane_through(ring(R, girdle_bottom, a1), ring(R, girdle_bottom, a1 + s * math.pi / 8),
                      ring(r_low, y_low, a1 + s * math.pi / 8))

half = np.array([np.append(n, -d) for n, d in planes])  # scipy's form: A x + b <= 0
hs = HalfspaceIntersection(half, np.array([0.0, 0.0, 0.0]))
# Where more than three facets meet (the culet, the table's corners) the intersection repeats a
# corner once per triple of planes: merged, so the hull has no sliver triangles.
vertices = []
for v in hs.intersections:
    if all(np.linalg.norm(v - w) > 1e-7 for w in vertices):
        vertices.append(v)
vertices = np.array(vertices)
hull = ConvexHull(vertices)
out = sys.argv[1] if len(sys.argv) > 1 else "scenes/meshes/round-brilliant.obj"
with open(out, "w") as f:
    f.write("# Round brilliant cut (Tolkowsky 1919 proportions), diameter 1, table up; tools/make_diamond.py\n")
    for v in vertices:
        f.write("v %.7f %.7f %.7f\n" % tuple(v))
    centre = vertices.mean(axis=0)
    for tri in hull.simplices:
        a, b, c = vertices[tri]
        if np.cross(b - a, c - a) @ (a - centre) < 0:  # outward winding
            tri = tri[[0, 2, 1]]
        f.write("f %d %d %d\n" % tuple(i + 1 for i in tri))
print("%s: %d vertices, %d triangles, height %.3f (crown %.3f, pavilion %.3f)" %
      (out, len(vertices), len(hull.simplices), top - culet, crown_h, pavilion_h))
