#!/usr/bin/env python3
"""Writes the mesh-loading benchmark's input (docs/performance.md, "Mesh files"): a UV sphere
of 998,000 triangles with a normal per vertex, as OBJ text (76.5 MB).
Usage: make_sphere_obj.py OUT.obj   (needs numpy)"""
import sys

import numpy as np

rings, segments = 501, 1000
theta = np.linspace(0, np.pi, rings)[1:-1]
phi = np.linspace(0, 2 * np.pi, segments, endpoint=False)
t, p = np.meshgrid(theta, phi, indexing="ij")
v = np.stack([np.sin(t) * np.cos(p), np.sin(t) * np.sin(p), np.cos(t)], -1).reshape(-1, 3)
v = np.vstack([v, [[0, 0, 1], [0, 0, -1]]])
top, bottom, inner = len(v) - 2, len(v) - 1, rings - 2


def at(r, s):
    return r * segments + s % segments


r, s = np.arange(inner - 1)[:, None], np.arange(segments)[None, :]
a, b, c, d = at(r, s), at(r, s + 1), at(r + 1, s), at(r + 1, s + 1)
s1 = np.arange(segments)
faces = np.vstack([np.stack([a, c, d], -1).reshape(-1, 3), np.stack([a, d, b], -1).reshape(-1, 3),
                   np.stack([np.full(segments, top), at(0, s1), at(0, s1 + 1)], -1),
                   np.stack([np.full(segments, bottom), at(inner - 1, s1 + 1), at(inner - 1, s1)], -1)]) + 1
with open(sys.argv[1], "w") as out:
    out.write(f"# UV sphere, {len(faces)} triangles\n")
    np.savetxt(out, v, fmt="v %.6f %.6f %.6f")
    np.savetxt(out, v, fmt="vn %.6f %.6f %.6f")
    np.savetxt(out, np.repeat(faces, 2, axis=1), fmt="f %d//%d %d//%d %d//%d")
