#!/usr/bin/env python3
"""Start-up benchmark, side by side in one run: whole processes, `render3d --version`, a
one-cube scene to a 480x360 PNG and to STL, against `openscad --version` and
`povray --version`. Each command runs RUNS times after a warm-up, all commands taking turns
(A B C A B C ...) so that a drift of the machine's speed touches them alike; CPU time
(user + sys, the kernel's accounting of the finished child) and wall time, medians. Prints a
Markdown table with each figure's ratio to `openscad --version` and `povray --version`.

    python3 reference/perf/run_startup_bench.py build [--runs 21] [--before OTHER_RENDER3D]

--before adds the same render3d rows for another binary (say, a build of an older commit).
"""
import argparse
import os
import statistics
import subprocess
import tempfile
import time


def run_once(cmd):
    """(cpu seconds, wall seconds) of one run of cmd, its output thrown away."""
    t0 = time.perf_counter()
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    _, status, usage = os.wait4(p.pid, 0)
    wall = time.perf_counter() - t0
    p.returncode = os.waitstatus_to_exitcode(status)  # reaped here, not by Popen
    if p.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)}: exit status {p.returncode}")
    return usage.ru_utime + usage.ru_stime, wall


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build", nargs="?", default="build")
    ap.add_argument("--runs", type=int, default=21)
    ap.add_argument("--before", help="another render3d binary to time beside this build's")
    args = ap.parse_args()
    binaries = [("render3d", os.path.join(args.build, "apps", "render3d", "render3d"))]
    if args.before:
        binaries.append(("render3d (before)", args.before))

    with tempfile.TemporaryDirectory() as tmp:
        scad = os.path.join(tmp, "c.scad")
        with open(scad, "w") as f:
            f.write("cube(1);\n")
        commands = []
        for label, r3d in binaries:
            commands += [
                (f"`{label} --version`", [r3d, "--version"]),
                (f"{label}: cube to 480x360 PNG", [r3d, scad, "-o", os.path.join(tmp, "c.png"), "--imgsize", "480,360"]),
                (f"{label}: cube to STL", [r3d, "export", scad, "-o", os.path.join(tmp, "c.stl")]),
            ]
        commands += [("`openscad --version`", ["openscad", "--version"]),
                     ("`povray --version`", ["povray", "--version"])]
        for _, cmd in commands:  # warm-up: the files in the page cache
            run_once(cmd)
        samples = {label: ([], []) for label, _ in commands}
        for _ in range(args.runs):
            for label, cmd in commands:
                cpu, wall = run_once(cmd)
                samples[label][0].append(cpu)
                samples[label][1].append(wall)

    med = {label: (statistics.median(c), statistics.median(w)) for label, (c, w) in samples.items()}
    os_cpu, os_wall = med["`openscad --version`"]
    pv_cpu, pv_wall = med["`povray --version`"]
    print(f"{args.runs} runs each, medians\n")
    print("| command | CPU ms | wall ms | CPU / openscad --version | CPU / povray --version | wall / openscad --version |")
    print("|---|---|---|---|---|---|")
    for label, _ in commands:
        cpu, wall = med[label]
        print(f"| {label} | {cpu * 1e3:.1f} | {wall * 1e3:.1f} | {cpu / os_cpu:.2f} | {cpu / pv_cpu:.2f} | {wall / os_wall:.2f} |")


if __name__ == "__main__":
    main()
