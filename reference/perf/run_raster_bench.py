#!/usr/bin/env python3
"""Runs the rasterization benchmark side by side: Mesa llvmpipe (llvmpipe_bench) and render3d
(raster_bench), the same four scenes, 2 threads each, in one run; prints a Markdown table of the
medians and the ratios render3d / llvmpipe.

    python3 reference/perf/run_raster_bench.py build/reference/perf
"""
import os
import platform
import subprocess
import sys


def medians(cmd, env=None):
    out = subprocess.run(cmd, capture_output=True, text=True, check=True, env=env).stdout
    return {name: float(ms) for name, ms in (line.split() for line in out.splitlines() if line.strip())}


def main():
    bindir = sys.argv[1] if len(sys.argv) > 1 else "build/reference/perf"
    frames = sys.argv[2] if len(sys.argv) > 2 else "15"
    env = dict(os.environ, LP_NUM_THREADS="2")
    # Alternate the two renderers so that a change in machine load hits both alike.
    gl, r3d = {}, {}
    for scene in ("sphere_1k", "sphere_100k", "sphere_1m", "grid_1m"):
        gl.update(medians([os.path.join(bindir, "llvmpipe_bench"), "--frames", frames, scene], env))
        r3d.update(medians([os.path.join(bindir, "raster_bench"), "--frames", frames, "--threads", "2", scene]))
    cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), platform.processor())
    print(f"1920x1080, per-pixel Blinn-Phong, depth test, back-face culling, 2 threads; {cpu}, {os.cpu_count()} cores")
    print()
    print("| scene | triangles | llvmpipe ms | render3d ms | render3d / llvmpipe |")
    print("|---|---|---|---|---|")
    tris = {"sphere_1k": "960", "sphere_100k": "99,224", "sphere_1m": "999,000", "grid_1m": "1,000,000"}
    for s in gl:
        print(f"| {s} | {tris[s]} | {gl[s]:.1f} | {r3d[s]:.1f} | {r3d[s] / gl[s]:.2f} |")


if __name__ == "__main__":
    main()
