#!/usr/bin/env python3
"""Writes an OBJ of an N x N grid of UV spheres (default 19 x 19 spheres of 800 triangles = 288,800
triangles, the paper's benchmark count) for `easel bench` / `easel convert`.

usage: make_sphere_grid.py OUT.obj [N] [SEGMENTS] [RINGS]
"""
import math
import sys


def main():
    out = sys.argv[1]
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 19
    seg = int(sys.argv[3]) if len(sys.argv) > 3 else 40
    rings = int(sys.argv[4]) if len(sys.argv) > 4 else 11
    lines = []
    tris = 0
    base = 1
    for gy in range(n):
        for gx in range(n):
            cx, cz = (gx - (n - 1) / 2) * 2.2, (gy - (n - 1) / 2) * 2.2
            lines.append(f"o sphere_{gx}_{gy}")
            # poles + (rings - 1) latitude rows of `seg` vertices
            verts = [(0.0, 1.0, 0.0)]
            for r in range(1, rings):
                th = math.pi * r / rings
                for s in range(seg):
                    ph = 2 * math.pi * s / seg
                    verts.append((math.sin(th) * math.cos(ph), math.cos(th), math.sin(th) * math.sin(ph)))
            verts.append((0.0, -1.0, 0.0))
            for x, y, z in verts:
                lines.append(f"v {cx + x:.5f} {y + 1.0:.5f} {cz + z:.5f}")
                lines.append(f"vn {x:.5f} {y:.5f} {z:.5f}")
            def idx(r, s):  # row r in 1..rings-1
                return base + 1 + (r - 1) * seg + (s % seg)
            top, bottom = base, base + len(verts) - 1
            for s in range(seg):
                a, b = idx(1, s), idx(1, s + 1)
                lines.append(f"f {top}//{top} {b}//{b} {a}//{a}")
                tris += 1
            for r in range(1, rings - 1):
                for s in range(seg):
                    a, b = idx(r, s), idx(r, s + 1)
                    c, d = idx(r + 1, s), idx(r + 1, s + 1)
                    lines.append(f"f {a}//{a} {b}//{b} {d}//{d}")
                    lines.append(f"f {a}//{a} {d}//{d} {c}//{c}")
                    tris += 2
            for s in range(seg):
                a, b = idx(rings - 1, s), idx(rings - 1, s + 1)
                lines.append(f"f {bottom}//{bottom} {a}//{a} {b}//{b}")
                tris += 1
            base += len(verts)
    with open(out, "w") as f:
        f.write(f"# {n}x{n} spheres, {tris} triangles\n")
        f.write("\n".join(lines) + "\n")
    print(f"{out}: {n * n} spheres, {tris} triangles")


if __name__ == "__main__":
    main()
