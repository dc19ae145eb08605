#!/usr/bin/env python3
"""Manifold's side of run_csg_bench.py, run by the benchmark's own venv (manifold3d and numpy
from PyPI; never a project dependency). Reads the operands render3d exported as OFF (welded,
double precision), applies OP to them in order (union: all at once, as Manifold batches them;
difference and intersection: the first against the others) and prints "<seconds> <triangles>":
the time from the meshes in memory to the result's mesh out, as a user of the library spends it.

    manifold_case.py OP a.off [b.off ...] [--copies offsets.txt]

--copies: the one operand is used once per line of the file, translated by its "x y z".
"""
import argparse
import time

import manifold3d
import numpy as np


def read_off(path):
    words = open(path).read().split()
    assert words[0] == "OFF", path
    nv, nf = int(words[1]), int(words[2])
    at = 4
    verts = np.array(words[at:at + 3 * nv], dtype=np.float64).reshape(nv, 3)
    at += 3 * nv
    faces = np.array(words[at:at + 4 * nf], dtype=np.uint64).reshape(nf, 4)
    assert (faces[:, 0] == 3).all(), path + ": triangles only"
    return verts, np.ascontiguousarray(faces[:, 1:])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("op", choices=["union", "difference", "intersection"])
    ap.add_argument("meshes", nargs="+")
    ap.add_argument("--copies")
    args = ap.parse_args()
    inputs = [read_off(p) for p in args.meshes]
    if args.copies:
        offsets = np.loadtxt(args.copies, ndmin=2)
        inputs = [(inputs[0][0] + o, inputs[0][1]) for o in offsets]
    t0 = time.perf_counter()
    solids = [manifold3d.Manifold(manifold3d.Mesh64(vert_properties=v, tri_verts=f)) for v, f in inputs]
    for s in solids:
        assert s.status() == manifold3d.Error.NoError, s.status()
    if args.op == "union":
        result = manifold3d.Manifold.batch_boolean(solids, manifold3d.OpType.Add)
    else:
        op = manifold3d.OpType.Subtract if args.op == "difference" else manifold3d.OpType.Intersect
        result = solids[0]
        for s in solids[1:]:
            result = manifold3d.Manifold.batch_boolean([result, s], op)
    mesh = result.to_mesh64()
    seconds = time.perf_counter() - t0
    print(f"{seconds:.6f} {len(mesh.tri_verts)}")


if __name__ == "__main__":
    main()
