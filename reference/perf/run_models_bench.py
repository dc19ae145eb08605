#!/usr/bin/env python3
"""Real OpenSCAD code against OpenSCAD 2021.01, side by side in one run: each model exported
to STL as a whole process (`openscad -o x.stl` and `render3d export x.scad -o x.stl`), the two
taking turns, CPU time (user + sys of the finished child) and wall time, medians of RUNS.
The models: reference/openscad/bosl2_models (BOSL2 in the style of its users) and BOSL2's own
examples, with BOSL2 on OPENSCADPATH as users install it. Prints a Markdown table with
OpenSCAD / render3d per model and the median ratio.

    python3 reference/perf/run_models_bench.py build [--runs 3] [--timeout 300] [--skip NAME ...]

A model that one side cannot finish within the timeout is shown as "> T" for that side.
"""
import argparse
import glob
import os
import statistics
import subprocess
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
DATA = os.path.join(ROOT, "..", "shared", "data")
# Models whose top level is 2D: exported to SVG, as STL needs a solid.
SVG_MODELS = {"lsystems", "jigsaw_puzzle"}


def timed(cmd, env, timeout):
    """(cpu, wall) seconds of one whole process through os.wait4, or None (failed, timed out)."""
    t0 = time.perf_counter()
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env)
    deadline = t0 + timeout
    while True:
        pid, status, usage = os.wait4(p.pid, os.WNOHANG)
        if pid:
            break
        if time.perf_counter() > deadline:
            p.kill()
            os.wait4(p.pid, 0)
            return None
        time.sleep(0.005)
    p.returncode = os.waitstatus_to_exitcode(status)  # reaped here, not by Popen
    if p.returncode != 0:
        return None
    return usage.ru_utime + usage.ru_stime, time.perf_counter() - t0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build", nargs="?", default="build")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--timeout", type=float, default=300)
    ap.add_argument("--openscad", default="openscad")
    ap.add_argument("--skip", nargs="*", default=["worldmap_360x180"],
                    help="models left out (the world map is an image import, minutes in both)")
    args = ap.parse_args()
    r3d = os.path.join(args.build, "apps", "render3d", "render3d")
    env = dict(os.environ, OPENSCADPATH=os.path.abspath(DATA))
    models = sorted(glob.glob(os.path.join(ROOT, "reference", "openscad", "bosl2_models", "*.scad")))
    models += sorted(glob.glob(os.path.join(DATA, "BOSL2", "examples", "*.scad")))
    models = [m for m in models if os.path.basename(m)[:-5] not in args.skip]
    rows, ratios = [], []
    with tempfile.TemporaryDirectory() as tmp:
        for model in models:
            name = os.path.basename(model)[:-5]
            out = os.path.join(tmp, "x.svg" if name in SVG_MODELS else "x.stl")
            commands = {"openscad": [args.openscad, "-o", out, model],
                        "render3d": [r3d, "export", model, "-o", out, "--quiet"]}
            samples = {k: [] for k in commands}
            failed = set()
            for _ in range(args.runs):
                for side, cmd in commands.items():
                    if side in failed:
                        continue
                    t = timed(cmd, env, args.timeout)
                    if t is None:
                        failed.add(side)
                    else:
                        samples[side].append(t)
            cpu = {k: statistics.median(c for c, _ in v) if v else None for k, v in samples.items()}
            text = {k: f"{c:.3f}" if c is not None else f"> {args.timeout:g} or failed" for k, c in cpu.items()}
            ratio = cpu["openscad"] / cpu["render3d"] if cpu["openscad"] and cpu["render3d"] else None
            if ratio is not None:
                ratios.append(ratio)
            rows.append(f"| {name} | {text['openscad']} | {text['render3d']} | "
                        f"{f'{ratio:.2f}' if ratio is not None else '-'} |")
            print(rows[-1], flush=True)
    print()
    print("| model | OpenSCAD 2021 CPU s | render3d CPU s | OpenSCAD / render3d |")
    print("|---|---|---|---|")
    print("\n".join(rows))
    if ratios:
        print(f"\nMedian OpenSCAD / render3d over {len(ratios)} models: {statistics.median(ratios):.2f} "
              f"({min(ratios):.2f} to {max(ratios):.2f}).")


if __name__ == "__main__":
    main()
