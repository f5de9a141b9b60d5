#!/usr/bin/env python3
"""Writes the three interfaces of a tumbler of water, scenes/meshes/glass-of-water-*.obj, for
scenes/glass-of-water.json. Each is a surface between two media, wound so that its geometric
normal points into the medium the scene names `outside` (docs/scene-format.md, *Touching and
nested media*: a shared interface is one surface with both media):

  glass-air    glass inside, air outside: the outer wall, the foot's underside, the rim and the
               inner wall above the water
  glass-water  glass inside, water outside: the inner wall below the water and the inner floor
  water-air    water inside, air outside: the water's surface

The tumbler stands on y = 0 with its axis along y: outer radius 1, wall 0.07, floor 0.15 thick,
height 2.5, water to 1.8 (a unit of 3.2 cm makes a 6.4 cm wide, 8 cm tall glass). Walls carry
smooth normals around the axis (refraction follows the interpolated normal, so the facets do not
show in the caustic); the flat parts are flat.

    python3 tools/make_glass_of_water.py [folder]
"""
import math
import os
import sys

R_OUT, WALL, FLOOR, HEIGHT, WATER = 1.0, 0.07, 0.15, 2.5, 1.8
R_IN = R_OUT - WALL
SEGMENTS = 128


class Mesh:
    def __init__(self):
        self.positions, self.normals, self.faces = [], [], []

    def vertex(self, p, n):
        self.positions.append(p)
        length = math.sqrt(sum(c * c for c in n))
        self.normals.append(tuple(c / length for c in n))
        return len(self.positions)  # OBJ indices start at 1

    def quad(self, a, b, c, d):  # counter-clockwise seen from the normal's side
        self.faces += [(a, b, c), (a, c, d)]

    def write(self, path, comment):
        with open(path, "w") as f:
            f.write(f"# {comment} (tools/make_glass_of_water.py)\n")
            for p in self.positions:
                f.write("v %.6f %.6f %.6f\n" % p)
            for n in self.normals:
                f.write("vn %.6f %.6f %.6f\n" % n)
            for t in self.faces:
                f.write("f " + " ".join(f"{i}//{i}" for i in t) + "\n")


def angle(k):
    a = 2 * math.pi * k / SEGMENTS
    return math.cos(a), math.sin(a)


def ring(mesh, r, y, normal):
    """SEGMENTS vertices around the axis at radius r and height y; normal(c, z) at each."""
    return [mesh.vertex((r * c, y, r * z), normal(c, z)) for c, z in map(angle, range(SEGMENTS))]


def band(mesh, a, b, reverse):
    """Quads between rings a and b: (a_k, b_k, b_k+1, a_k+1), or wound the other way."""
    for k in range(SEGMENTS):
        j = (k + 1) % SEGMENTS
        mesh.quad(*((a[k], a[j], b[j], b[k]) if reverse else (a[k], b[k], b[j], a[j])))


def wall(mesh, r, y0, y1, outward):
    """A cylinder of radius r from y0 to y1, its normal away from the axis (outward) or towards it."""
    s = 1 if outward else -1
    ring0, ring1 = (ring(mesh, r, y, lambda c, z: (s * c, 0, s * z)) for y in (y0, y1))
    # Angles grow from +x towards +z: (k, y0) (k, y1) (k+1, y1) runs counter-clockwise seen from outside.
    band(mesh, ring0, ring1, not outward)


def annulus(mesh, r0, r1, y, up):
    """The ring between radii r0 < r1 (a disc where r0 = 0) at height y, its normal up or down."""
    n = (0, 1 if up else -1, 0)
    if r0 == 0:
        centre = mesh.vertex((0, y, 0), n)
        rim = ring(mesh, r1, y, lambda c, z: n)
        for k in range(SEGMENTS):
            j = (k + 1) % SEGMENTS
            mesh.faces.append((centre, rim[j], rim[k]) if up else (centre, rim[k], rim[j]))
        return
    band(mesh, ring(mesh, r0, y, lambda c, z: n), ring(mesh, r1, y, lambda c, z: n), up)


def main():
    folder = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "scenes", "meshes")
    glass_air, glass_water, water_air = Mesh(), Mesh(), Mesh()
    wall(glass_air, R_OUT, 0, HEIGHT, True)          # outer wall: air outside
    annulus(glass_air, 0, R_OUT, 0, False)           # the foot's underside: air below
    annulus(glass_air, R_IN, R_OUT, HEIGHT, True)    # the rim
    wall(glass_air, R_IN, WATER, HEIGHT, False)      # inner wall above the water: air towards the axis
    wall(glass_water, R_IN, FLOOR, WATER, False)     # inner wall below the water: water towards the axis
    annulus(glass_water, 0, R_IN, FLOOR, True)       # inner floor: water above
    annulus(water_air, 0, R_IN, WATER, True)         # the water's surface: air above
    glass_air.write(os.path.join(folder, "glass-of-water-glass-air.obj"), "glass inside, air outside")
    glass_water.write(os.path.join(folder, "glass-of-water-glass-water.obj"), "glass inside, water outside")
    water_air.write(os.path.join(folder, "glass-of-water-water-air.obj"), "water inside, air outside")


if __name__ == "__main__":
    main()
