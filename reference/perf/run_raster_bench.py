#!/usr/bin/env python3
"""Runs the rasterization benchmark side by side: Mesa llvmpipe (llvmpipe_bench) and render3d
(raster_bench), the same four scenes, 2 threads each, in one run; prints a Markdown table of the
medians and the ratios render3d / llvmpipe, of wall time and of CPU time (all threads) per
frame, then the 1 -> 2 thread scaling of both on sphere_1m. render3d runs twice: into its
linear float RGBA frame, and with --srgb8 into 8-bit sRGB RGBA (the bytes of a PNG), the
analogue of llvmpipe's RGBA8 target.

    python3 reference/perf/run_raster_bench.py build/reference/perf [frames] [rounds] [--before OTHER_RASTER_BENCH]

--before runs another build's raster_bench in the same run (the code before a change), taking
turns with the others.

The CPU column is the steadier one on a shared machine (the load stretches wall times), but
only the wall time shows how well the second thread is used.
"""
import os
import platform
import statistics
import subprocess
import sys

SCENES = ("sphere_1k", "sphere_100k", "sphere_1m", "grid_1m")
TRIANGLES = {"sphere_1k": "960", "sphere_100k": "99,224", "sphere_1m": "999,000", "grid_1m": "1,000,000"}


def medians(cmd, env=None):
    """{scene: (wall_ms, cpu_ms)} from a benchmark's "<scene> <ms> <cpu_ms>" lines."""
    out = subprocess.run(cmd, capture_output=True, text=True, check=True, env=env).stdout
    return {f[0]: (float(f[1]), float(f[2])) for f in (line.split() for line in out.splitlines() if line.strip())}


def main():
    args = sys.argv[1:]
    before_exe = None
    if "--before" in args:
        k = args.index("--before")
        before_exe = args[k + 1]
        del args[k:k + 2]
    bindir = args[0] if args else "build/reference/perf"
    frames = args[1] if len(args) > 1 else "15"
    rounds = int(args[2]) if len(args) > 2 else 1
    gl_exe, r3d_exe = os.path.join(bindir, "llvmpipe_bench"), os.path.join(bindir, "raster_bench")

    def gl(threads, scene):
        return medians([gl_exe, "--frames", frames, scene], dict(os.environ, LP_NUM_THREADS=str(threads)))[scene]

    def r3d(threads, scene, exe=r3d_exe):
        return medians([exe, "--frames", frames, "--threads", str(threads), scene])[scene]

    def r3d8(threads, scene):
        return medians([r3d_exe, "--srgb8", "--frames", frames, "--threads", str(threads), scene])[scene]

    def before(threads, scene):
        return r3d(threads, scene, before_exe)

    sides = [("gl", gl), ("r3d", r3d), ("r3d8", r3d8)] + ([("before", before)] if before_exe else [])

    # Alternate the two renderers so that a change in machine load hits both alike; with
    # several rounds, the median of the rounds' medians.
    runs = {}
    for _ in range(rounds):
        for scene in SCENES:
            for key, run in sides:
                runs.setdefault((key, scene), []).append(run(2, scene))
        for threads in (1, 2):
            for key, run in sides:
                runs.setdefault((key, threads), []).append(run(threads, "sphere_1m"))
    m = {k: (statistics.median(v[0] for v in vs), statistics.median(v[1] for v in vs)) for k, vs in runs.items()}

    cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), platform.processor())
    load = os.getloadavg()[0]
    print(f"1920x1080, per-pixel Blinn-Phong, depth test, back-face culling, 2 threads; {cpu}, "
          f"{os.cpu_count()} cores, load average {load:.1f}; {rounds} round(s) of {frames} frames")
    print()
    print("| scene | triangles | llvmpipe ms | render3d float ms | ratio | 8-bit ms | ratio "
          "| llvmpipe CPU ms | float CPU ms | CPU ratio | 8-bit CPU ms | CPU ratio |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for s in SCENES:
        (gw, gc), (rw, rc), (ew, ec) = m[("gl", s)], m[("r3d", s)], m[("r3d8", s)]
        print(f"| {s} | {TRIANGLES[s]} | {gw:.1f} | {rw:.1f} | {rw / gw:.2f} | {ew:.1f} | {ew / gw:.2f} "
              f"| {gc:.1f} | {rc:.1f} | {rc / gc:.2f} | {ec:.1f} | {ec / gc:.2f} |")
    if before_exe:
        print()
        print("| scene | before ms | before / llvmpipe | before CPU ms | CPU ratio | after / before, wall | CPU |")
        print("|---|---|---|---|---|---|---|")
        for s in SCENES:
            (gw, gc), (rw, rc), (bw, bc) = m[("gl", s)], m[("r3d", s)], m[("before", s)]
            print(f"| {s} | {bw:.1f} | {bw / gw:.2f} | {bc:.1f} | {bc / gc:.2f} | {rw / bw:.2f} | {rc / bc:.2f} |")
    print()
    print("| sphere_1m | 1 thread ms | 2 threads ms | 1 -> 2 scaling |")
    print("|---|---|---|---|")
    for name, key in (("llvmpipe", "gl"), ("render3d float", "r3d"), ("render3d 8-bit", "r3d8")) + (
            (("render3d before", "before"),) if before_exe else ()):
        one, two = m[(key, 1)][0], m[(key, 2)][0]
        print(f"| {name} | {one:.1f} | {two:.1f} | {one / two:.2f}x |")


if __name__ == "__main__":
    main()
