#!/usr/bin/env python3
"""The ray tracer against POV-Ray 3.7, side by side in one run, 2 threads each, whole
processes at 1920x1080: the three ray-traced reference scenes (mirror ball, glass ball,
soft-shadowed teapot), render3d --renderer raytrace from the .scad file against povray from
the scene `render3d export` writes (the same triangles, lights, finishes and trace depth;
POV-Ray's time includes parsing the mesh2 text, as a user's run does). Then the BVH build for
1M triangles (bvh_bench). Prints a Markdown table.

    python3 reference/perf/run_raytrace_bench.py build [runs] [--before OTHER_RENDER3D]

--before runs another build's render3d binary (its Embree plugin beside it) in the same run,
taking turns with this one and POV-Ray, and adds its columns.
"""
import os
import platform
import resource
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SCENES = os.path.join(HERE, "..", "scenes")
NAMES = ("mirror_ball", "glass_ball", "soft_shadow_teapot")


def timed(cmd):
    """Wall and CPU (user + sys of the finished child) seconds of one whole process."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, capture_output=True)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def main():
    args = sys.argv[1:]
    before = None
    if "--before" in args:
        i = args.index("--before")
        before = args[i + 1]
        del args[i:i + 2]
    build = args[0] if args else "build"
    runs = int(args[1]) if len(args) > 1 else 3
    r3d = os.path.join(build, "apps", "render3d", "render3d")
    size = ["--imgsize", "1920,1080", "--threads", "2", "--renderer", "raytrace", "-q"]
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for name in NAMES:
            scad = os.path.join(SCENES, name + ".scad")
            pov, png = os.path.join(tmp, name + ".pov"), os.path.join(tmp, name + ".png")
            subprocess.run([r3d, "export", scad, "-o", pov] + size, check=True)
            ours, theirs, old = [], [], []
            # Alternate them so that a change in machine load hits all alike.
            for _ in range(runs):
                ours.append(timed([r3d, scad, "-o", png] + size))
                theirs.append(timed(["povray", f"+I{pov}", f"+O{png}", "+W1920", "+H1080", "-D", "-A", "+FN",
                                     "+WT2", "-GA"]))
                if before:
                    old.append(timed([before, scad, "-o", png] + size))
            med = lambda xs, k: sorted(x[k] for x in xs)[runs // 2] if xs else 0.0
            rows.append((name, med(ours, 0), med(theirs, 0), med(ours, 1), med(theirs, 1), med(old, 0), med(old, 1)))
    bvh = subprocess.run([os.path.join(build, "reference", "perf", "bvh_bench")], check=True, capture_output=True,
                         text=True).stdout.split()
    cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")),
               platform.processor())
    load = open("/proc/loadavg").read().split()[0]
    print(f"1920x1080, one ray per pixel, 2 threads each, whole process, median of {runs}; {cpu}, "
          f"{os.cpu_count()} cores, load average {load} at the end")
    print()
    extra = " before wall s | ratio | before CPU s | ratio |" if before else ""
    print("| scene | POV-Ray 3.7 wall s | render3d wall s | ratio | POV-Ray CPU s | render3d CPU s | ratio |" + extra)
    print("|---|---|---|---|---|---|---|" + ("---|---|---|---|" if before else ""))
    for name, ours, theirs, ours_cpu, theirs_cpu, old, old_cpu in rows:
        line = (f"| {name} | {theirs:.2f} | {ours:.2f} | {theirs / ours:.1f}x | {theirs_cpu:.2f} | {ours_cpu:.2f} | "
                f"{theirs_cpu / ours_cpu:.1f}x |")
        if before:
            line += f" {old:.2f} | {theirs / old:.1f}x | {old_cpu:.2f} | {theirs_cpu / old_cpu:.1f}x |"
        print(line)
    print()
    print(f"BVH build (float copy and Embree build), {int(bvh[2]):,} triangles, 2 threads: {bvh[1]} ms wall, "
          f"{bvh[3]} ms CPU (both threads; median of 7)")


if __name__ == "__main__":
    main()
