#!/usr/bin/env python3
"""Whole-process mesh-file benchmark against POV-Ray 3.7 (docs/performance.md, "Mesh files"):
the 1M-triangle sphere OBJ (make_sphere_obj.py) to a 1920x1080 PNG, by `render3d render` and by
POV-Ray on the same scene (render3d's own .pov export of it: the mesh as a mesh2, the camera
and light render3d uses). Each command runs `runs` times, taking turns; prints the medians of
wall and CPU (user + sys of the finished child) as a Markdown table.

    python3 reference/perf/run_mesh_bench.py build/apps/render3d/render3d [runs] [workdir]

render3d's load is its run at 16 x 16 pixels (reading, normals, set-up; almost no pixels);
POV-Ray's parse and trace times are its own statistics.
"""
import os
import re
import resource
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def timed(cmd):
    """(wall s, cpu s, stderr) of one run of cmd."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    p = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if p.returncode != 0:
        sys.exit(f"{' '.join(cmd)} failed ({p.returncode}):\n{p.stderr}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu, p.stderr


def pov_seconds(stderr, what):
    """POV-Ray's 'Parse Time:  0 hours  0 minutes  5 seconds (5.123 seconds)' figure."""
    m = re.search(what + r" Time:.*\(([\d.]+) seconds\)", stderr)
    return float(m.group(1)) if m else float("nan")


def main():
    render3d = sys.argv[1]
    runs = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    work = sys.argv[3] if len(sys.argv) > 3 else "/tmp/r3d_mesh_bench"
    os.makedirs(work, exist_ok=True)
    obj, pov = os.path.join(work, "sphere1m.obj"), os.path.join(work, "sphere1m.pov")
    if not os.path.exists(obj):
        subprocess.run([sys.executable, os.path.join(HERE, "make_sphere_obj.py"), obj], check=True)
    size = ["--imgsize", "1920,1080"]
    subprocess.run([render3d, "export", obj, "-o", pov] + size, check=True)
    cmds = {
        "render3d": [render3d, "render", obj, "-o", os.path.join(work, "r3d.png")] + size,
        "render3d, 16 x 16 (load)": [render3d, "render", obj, "-o", os.path.join(work, "r3d16.png"),
                                     "--imgsize", "16,16"],
        # As reference/run_pov_diff.py runs it, on 2 threads, its statistics on stderr.
        "POV-Ray 3.7": ["povray", f"+I{pov}", f"+O{os.path.join(work, 'pov.png')}", "+W1920", "+H1080",
                        "-D", "-A", "+FN", "File_Gamma=sRGB", "+WT2"],
    }
    results = {name: [] for name in cmds}
    for _ in range(runs):
        for name, cmd in cmds.items():
            results[name].append(timed(cmd))
    print(f"1M-triangle sphere OBJ to a 1920x1080 PNG, whole process, median of {runs}; "
          f"load average {os.getloadavg()[0]:.1f}")
    print()
    print("| command | wall s | CPU s | POV-Ray parse s | POV-Ray trace s |")
    print("|---|---|---|---|---|")
    for name, rs in results.items():
        wall = statistics.median(r[0] for r in rs)
        cpu = statistics.median(r[1] for r in rs)
        parse = trace = ""
        if name.startswith("POV"):
            parse = f"{statistics.median(pov_seconds(r[2], 'Parse') for r in rs):.2f}"
            trace = f"{statistics.median(pov_seconds(r[2], 'Trace') for r in rs):.2f}"
        print(f"| {name} | {wall:.2f} | {cpu:.2f} | {parse} | {trace} |")
    med = {name: [statistics.median(r[k] for r in rs) for k in (0, 1)] for name, rs in results.items()}
    (r3d_wall, r3d_cpu), (pov_wall, pov_cpu) = med["render3d"], med["POV-Ray 3.7"]
    print()
    print(f"POV-Ray / render3d: wall {pov_wall / r3d_wall:.1f}x, CPU {pov_cpu / r3d_cpu:.1f}x")


if __name__ == "__main__":
    main()
