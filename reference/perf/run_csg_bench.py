#!/usr/bin/env python3
"""CSG benchmark, side by side in one run: two $fn=100 spheres (about 10k triangles each),
union / intersection / difference. Whole process: OpenSCAD 2021.01 `openscad -o x.stl` against
`render3d export -o x.stl`; the boolean alone: render3d's corefinement path against its own
Nef_polyhedron_3-only path (csg_bench). Prints a Markdown table.

    python3 reference/perf/run_csg_bench.py build
"""
import os
import subprocess
import sys
import tempfile
import time

MODEL = """$fn = 100;
{op}() {{ sphere(1); translate([0.5, 0.3, 0.2]) sphere(1); }}
"""


def timed(cmd):
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, capture_output=True)
    return time.perf_counter() - t0


def main():
    build = sys.argv[1] if len(sys.argv) > 1 else "build"
    r3d = os.path.join(build, "apps", "render3d", "render3d")
    bench = os.path.join(build, "reference", "perf", "csg_bench")
    lib = {}
    for line in subprocess.run([bench], check=True, capture_output=True, text=True).stdout.splitlines():
        op, core, nef, tris = line.split()
        lib[op] = (float(core), float(nef), int(tris))
    print("| operation | OpenSCAD s | render3d s | OpenSCAD / render3d | corefinement ms | Nef-only ms | Nef / corefinement |")
    print("|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for op in ("union", "intersection", "difference"):
            scad = os.path.join(tmp, op + ".scad")
            open(scad, "w").write(MODEL.format(op=op))
            t_os = timed(["openscad", "-o", os.path.join(tmp, op + ".os.stl"), scad])
            t_r3d = min(timed([r3d, "export", scad, "-o", os.path.join(tmp, op + ".r3d.stl"), "--quiet"]) for _ in range(3))
            core, nef, _ = lib[op]
            print(f"| {op} | {t_os:.2f} | {t_r3d:.2f} | {t_os / t_r3d:.1f} | {core:.0f} | {nef:.0f} | {nef / core:.1f} |")


if __name__ == "__main__":
    main()
