#!/usr/bin/env python3
"""Geometry cross-check against OpenSCAD 2021.01: `openscad -o a.stl` and
`render3d export -o b.stl` of the same model agree in volume (1e-4 relative), surface area
(1e-4 relative) and bounding box (1e-4 of the box size). Prints one JSON line per model.
A model of render3d's own builtins says what OpenSCAD should render instead in a
`// openscad: <one line of OpenSCAD>` comment.

A model whose first line is `// compare: exact` (2D shapes, extrusions, projections: no 3D
boolean, so the vertices should be OpenSCAD's own) is held to 1e-6 instead: ours is exported
as OFF (17 digits) and rounded to the 6 significant digits of OpenSCAD's ASCII STL, so equal
vertices compare equal instead of differing by float32 rounding."""
import argparse
import json
import os
import resource
import struct
import subprocess
import sys
import tempfile


def read_stl(path):
    data = open(path, "rb").read()
    tris = []
    if data[:5] == b"solid" and b"facet" in data[:300]:
        verts = [tuple(map(float, l.split()[1:4])) for l in data.decode().splitlines() if l.strip().startswith("vertex")]
        tris = [verts[i:i + 3] for i in range(0, len(verts), 3)]
    else:
        n = struct.unpack("<I", data[80:84])[0]
        for i in range(n):
            f = struct.unpack("<12f", data[84 + 50 * i:84 + 50 * i + 48])
            tris.append((f[3:6], f[6:9], f[9:12]))
    return tris


def read_off(path):
    toks = open(path).read().split()
    nv, nf = int(toks[1]), int(toks[2])
    i = 4
    verts = []
    for _ in range(nv):
        verts.append(tuple(float(t) for t in toks[i:i + 3]))
        i += 3
    tris = []
    for _ in range(nf):
        k = int(toks[i])
        idx = [int(t) for t in toks[i + 1:i + 1 + k]]
        i += 1 + k
        tris += [(verts[idx[0]], verts[idx[j]], verts[idx[j + 1]]) for j in range(1, k - 1)]
    return tris


def round_as_openscad(tris):
    return [tuple(tuple(float("%.6g" % c) for c in p) for p in t) for t in tris]


def openscad_equivalent(path):
    """The OpenSCAD text of a `// openscad: ...` line (for render3d's own builtins, such as
    torus() or sweep(): OpenSCAD renders the equivalent model written there), else None."""
    for line in open(path):
        if line.startswith("// openscad:"):
            return line[len("// openscad:"):].strip()
    return None


def exact_model(path):
    with open(path) as f:
        return f.readline().startswith("// compare: exact")


def measure(tris):
    vol = area = 0.0
    lo, hi = [float("inf")] * 3, [float("-inf")] * 3
    for a, b, c in tris:
        cx = (b[1] * c[2] - b[2] * c[1], b[2] * c[0] - b[0] * c[2], b[0] * c[1] - b[1] * c[0])
        vol += (a[0] * cx[0] + a[1] * cx[1] + a[2] * cx[2]) / 6
        u = [b[k] - a[k] for k in range(3)]
        v = [c[k] - a[k] for k in range(3)]
        n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
        area += (n[0] ** 2 + n[1] ** 2 + n[2] ** 2) ** 0.5 / 2
        for p in (a, b, c):
            for k in range(3):
                lo[k], hi[k] = min(lo[k], p[k]), max(hi[k], p[k])
    return vol, area, lo, hi


def timed(cmd):
    """Runs cmd; returns the completed process and the CPU seconds it took (user + system)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    p = subprocess.run(cmd, capture_output=True, text=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return p, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--render3d", required=True)
    ap.add_argument("--openscad", default="openscad")
    ap.add_argument("--tolerance", type=float, default=1e-4)
    ap.add_argument("models", nargs="+")
    a = ap.parse_args()
    failures = 0
    with tempfile.TemporaryDirectory() as tmp:
        for model in a.models:
            name = os.path.splitext(os.path.basename(model))[0]
            exact = exact_model(model)
            tolerance = 1e-6 if exact else a.tolerance
            ours = os.path.join(tmp, name + (".r3d.off" if exact else ".r3d.stl"))
            theirs = os.path.join(tmp, name + ".scad.stl")
            given = model
            if openscad_equivalent(model):
                given = os.path.join(tmp, name + ".equivalent.scad")
                with open(given, "w") as f:
                    f.write(openscad_equivalent(model) + "\n")
            p, openscad_cpu = timed([a.openscad, "-o", theirs, given])
            if p.returncode != 0 or not os.path.exists(theirs):
                sys.exit(f"{name}: openscad failed: {p.stderr}")
            p, cpu = timed([a.render3d, "export", model, "-o", ours, "--quiet"])
            warnings = [l for l in p.stderr.splitlines() if ": warning: " in l]
            if p.returncode != 0:
                print(json.dumps({"model": name, "pass": False, "error": p.stderr.strip()}))
                failures += 1
                continue
            v1, a1, lo1, hi1 = measure(round_as_openscad(read_off(ours)) if exact else read_stl(ours))
            v2, a2, lo2, hi2 = measure(read_stl(theirs))
            size = max(max(hi2[k] - lo2[k] for k in range(3)), 1e-9)
            dv = abs(v1 - v2) / max(abs(v2), 1e-12)
            da = abs(a1 - a2) / max(a2, 1e-12)
            db = max(max(abs(lo1[k] - lo2[k]), abs(hi1[k] - hi2[k])) for k in range(3)) / size
            ok = dv <= tolerance and da <= tolerance and db <= tolerance and v2 > 0
            failures += not ok
            print(json.dumps({"model": name, "pass": ok, "volume": v1, "openscad_volume": v2, "volume_rel": dv,
                              "area_rel": da, "bbox_rel": db, "tolerance": tolerance, "warnings": warnings,
                              "cpu": round(cpu, 3), "openscad_cpu": round(openscad_cpu, 3)}))
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
