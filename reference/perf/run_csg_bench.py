#!/usr/bin/env python3
"""CSG benchmark, side by side in one run: issue 19's cases, render3d (whole process,
`render3d export x.scad -o x.stl`) against Manifold (manifold3d from PyPI, the boolean alone on
the very meshes render3d made, exported as OFF) and OpenSCAD 2021.01 (whole process,
`openscad -o x.stl`, Nef polyhedra). Prints a Markdown table of seconds and ratios.

    python3 reference/perf/run_csg_bench.py build [--before OTHER_RENDER3D] [--openscad-timeout 300]

Manifold runs in the benchmark's own venv (never a project dependency), made once with
    python3 -m venv build/manifold-venv && build/manifold-venv/bin/pip install manifold3d numpy
--before adds a column for another render3d binary (a build of an older commit).
"""
import argparse
import os
import subprocess
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def spheres(fn):
    a = f"sphere(1, $fn = {fn});"
    return [a, f"translate([0.5, 0.3, 0.2]) {a}"]


def plate():
    holes = "for (i = [0:19], j = [0:19]) translate([2.5 + 5 * i, 2.5 + 5 * j, -1]) cylinder(r = 1.5, h = 7, $fn = 32);"
    return ["cube([100, 100, 5]);", holes]


def threaded_rod():
    """A polyhedron() of 49,800 faces: a rod of radius 8 and height 40 whose radius follows a
    triangular thread of pitch 2 and depth 1 (star-shaped in every ring, so it cannot cross
    itself), faces clockwise from outside as OpenSCAD wants them."""
    import math
    n, m, h, pitch = 100, 248, 40.0, 2.0
    points = []
    for j in range(m + 1):
        z = h * j / m
        for k in range(n):
            u = (z / pitch - k / n) % 1.0
            r = 8 + 1 - abs(2 * u - 1)
            points.append((r * math.cos(2 * math.pi * k / n), r * math.sin(2 * math.pi * k / n), z))
    bottom, top = len(points), len(points) + 1
    points += [(0, 0, 0), (0, 0, h)]
    at = lambda j, k: j * n + k % n
    faces = []
    for j in range(m):
        for k in range(n):
            faces.append((at(j, k), at(j + 1, k + 1), at(j, k + 1)))
            faces.append((at(j, k), at(j + 1, k), at(j + 1, k + 1)))
    for k in range(n):
        faces.append((bottom, at(0, k), at(0, k + 1)))
        faces.append((top, at(m, k + 1), at(m, k)))
    pts = ",".join(f"[{x:.9g},{y:.9g},{z:.9g}]" for x, y, z in points)
    fcs = ",".join(f"[{a},{b},{c}]" for a, b, c in faces)
    rod = f"polyhedron(points = [{pts}], faces = [{fcs}]);"
    return [rod, "translate([0, 0, 20]) rotate([90, 0, 0]) cylinder(r = 3, h = 30, center = true, $fn = 32);"]


# (name, operation, operands as OpenSCAD code; or one operand and the offsets of its copies)
CASES = [(f"spheres {k}k {op}", op, spheres(fn), None) for k, fn in ((10, 100), (100, 316))
         for op in ("union", "intersection", "difference")]
CASES += [
    ("plate - 400 cylinders", "difference", plate(), None),
    ("1000 touching cubes", "union", ["cube(1);"], [(i, j, k) for i in range(10) for j in range(10) for k in range(10)]),
    ("threaded rod - cylinder", "difference", threaded_rod(), None),
]


def scene(op, operands, copies):
    if copies:
        body = " ".join(f"translate([{x}, {y}, {z}]) {operands[0]}" for x, y, z in copies)
    else:
        body = " ".join(operands)
    return f"{op}() {{ {body} }}\n"


def timed(cmd, timeout=None):
    """Wall seconds of a whole process, or None when it ran out of time."""
    t0 = time.perf_counter()
    try:
        subprocess.run(cmd, check=True, capture_output=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None
    return time.perf_counter() - t0


def cell(seconds, timeout):
    return f"{seconds:.3f}" if seconds is not None else f"> {timeout:.0f}"


def ratio(a, b, at_least=False):
    return ("> " if at_least else "") + f"{a / b:.2f}"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build", nargs="?", default="build")
    ap.add_argument("--before", help="another render3d binary to time beside this build's")
    ap.add_argument("--openscad-timeout", type=float, default=300)
    ap.add_argument("--timeout", type=float, default=900, help="for each render3d run")
    ap.add_argument("--no-openscad", action="store_true")
    ap.add_argument("--manifold-python", default=None, help="default: BUILD/manifold-venv/bin/python")
    ap.add_argument("--only", help="run the cases whose name contains this")
    args = ap.parse_args()
    r3d = os.path.join(args.build, "apps", "render3d", "render3d")
    py = args.manifold_python or os.path.join(args.build, "manifold-venv", "bin", "python")
    before = " | before s | before / after" if args.before else ""
    print(f"| case | triangles in | render3d s{before} | Manifold s | render3d / Manifold | OpenSCAD 2021 s | OpenSCAD / render3d |")
    print("|---|---|---|" + ("---|---|" if args.before else "") + "---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for name, op, operands, copies in CASES:
            if args.only and args.only not in name:
                continue
            stem = os.path.join(tmp, name.replace(" ", "_"))
            offs = []
            for i, src in enumerate(operands):
                open(f"{stem}.in{i}.scad", "w").write(src + "\n")
                subprocess.run([r3d, "export", f"{stem}.in{i}.scad", "-o", f"{stem}.in{i}.off", "--quiet"], check=True)
                offs.append(f"{stem}.in{i}.off")
            extra = []
            if copies:
                with open(stem + ".copies", "w") as f:
                    f.writelines(f"{x} {y} {z}\n" for x, y, z in copies)
                extra = ["--copies", stem + ".copies"]
            tris_in = sum(int(open(p).read().split(maxsplit=3)[2]) for p in offs) * (len(copies) if copies else 1)
            scad = stem + ".scad"
            open(scad, "w").write(scene(op, operands, copies))
            t_r3d = timed([r3d, "export", scad, "-o", stem + ".r3d.stl", "--quiet"], timeout=args.timeout)
            row = f"| {name} | {tris_in} | {cell(t_r3d, args.timeout)}"
            if args.before:
                t_before = timed([args.before, "export", scad, "-o", stem + ".before.stl", "--quiet"], timeout=args.timeout)
                row += f" | {cell(t_before, args.timeout)} | {ratio(t_before or args.timeout, t_r3d)}"
            out = subprocess.run([py, os.path.join(HERE, "manifold_case.py"), op, *offs, *extra],
                                 check=True, capture_output=True, text=True).stdout.split()
            t_mf = float(out[0])
            t_r3d = t_r3d or args.timeout
            if args.no_openscad:
                os_cells = "- | -"
            else:
                t_os = timed(["openscad", "-o", stem + ".os.stl", scad], timeout=args.openscad_timeout)
                os_cells = f"{cell(t_os, args.openscad_timeout)} | {ratio(t_os or args.openscad_timeout, t_r3d, t_os is None)}"
            print(f"{row} | {t_mf:.3f} | {ratio(t_r3d, t_mf)} | {os_cells} |", flush=True)


if __name__ == "__main__":
    main()
