#!/usr/bin/env python3
"""Batch benchmark (issue 16): thumbnails per second for the 50 OpenSCAD examples with 1 and 2
workers, `render3d batch --jobs N` and render3d.batch.render_many on a dask LocalCluster of N
worker processes, against a bare loop of `render3d render` processes (one after the other).
Every render has one thread, so that the workers are the only parallelism. Wall time is the
best of --runs (the best run is the one least disturbed); CPU time (user + sys of this
process, its children and the Dask workers, from /proc) is the least-disturbed measure of the
per-job overhead, (batch - bare loop) / jobs at one worker. On a shared machine only the CPU
figures mean much; the load average is printed. Run by hand, never by the tests:

    PYTHONPATH=build/python .venv/bin/python reference/perf/run_batch_bench.py build [--runs 3]
"""
import argparse
import json
import os
import pathlib
import resource
import shutil
import subprocess
import sys
import tempfile
import time

SIZE = [160, 120]


def examples(data):
    root = data / "openscad-examples"
    return [{"scene": str(p), "output": str(p.relative_to(root).with_suffix(".png")), "imgsize": SIZE,
             "threads": 1} for p in sorted(root.glob("*/*.scad"))]


def bare_loop(cli, jobs, out):
    for j in jobs:
        path = out / j["output"]
        path.parent.mkdir(parents=True, exist_ok=True)
        # Failures (a scene render3d refuses) count as in the batch: the process ran.
        subprocess.run([cli, "render", j["scene"], "-o", str(path), "--imgsize", "160,120", "--threads", "1", "-q"],
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


def cli_batch(cli, listing, out, workers):
    r = subprocess.run([cli, "batch", str(listing), "-o", str(out), "-q", "--jobs", str(workers)],
                       capture_output=True, text=True)
    if r.returncode not in (0, 1):
        raise SystemExit(r.stderr)


def process_cpu(pids):
    """user + sys seconds of running processes (not children), from /proc/PID/stat."""
    ticks = os.sysconf("SC_CLK_TCK")
    total = 0.0
    for pid in pids:
        with open(f"/proc/{pid}/stat") as f:
            fields = f.read().rsplit(")", 1)[1].split()
        total += (int(fields[11]) + int(fields[12])) / ticks  # utime, stime
    return total


def cpu_now(worker_pids):
    me = resource.getrusage(resource.RUSAGE_SELF)
    kids = resource.getrusage(resource.RUSAGE_CHILDREN)  # reaped: render3d processes
    return me.ru_utime + me.ru_stime + kids.ru_utime + kids.ru_stime + process_cpu(worker_pids)


def best(runs, make_out, action, worker_pids=()):
    """(least wall seconds, least CPU seconds) over the runs."""
    walls, cpus = [], []
    for _ in range(runs):
        out = make_out()
        c0, t0 = cpu_now(worker_pids), time.perf_counter()
        action(out)
        walls.append(time.perf_counter() - t0)
        cpus.append(cpu_now(worker_pids) - c0)
        shutil.rmtree(out)
    return min(walls), min(cpus)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build", nargs="?", default="build")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--data", default=os.environ.get("R3D_TEST_DATA_DIR",
                                                     pathlib.Path(__file__).resolve().parents[3] / "shared" / "data"))
    args = ap.parse_args()
    cli = os.path.abspath(os.path.join(args.build, "apps", "render3d", "render3d"))
    jobs = examples(pathlib.Path(args.data))
    import render3d.batch
    from distributed import Client, LocalCluster

    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        listing = tmp / "jobs.jsonl"
        listing.write_text("".join(json.dumps(j) + "\n" for j in jobs))
        counter = iter(range(10 ** 6))
        fresh = lambda: tmp / f"out{next(counter)}"  # noqa: E731
        rows = [("bare `render3d render` loop", 1, *best(args.runs, fresh, lambda o: bare_loop(cli, jobs, o)))]
        for n in (1, 2):
            rows.append((f"`render3d batch --jobs {n}`", n,
                         *best(args.runs, fresh, lambda o: cli_batch(cli, listing, o, n))))
        for n in (1, 2):
            t0 = time.perf_counter()
            with LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None,
                              silence_logs=40) as cluster, Client(cluster) as client:
                client.run(lambda: __import__("render3d"))  # the workers' import, not counted per job
                print(f"(LocalCluster of {n}: {time.perf_counter() - t0:.1f} s to start)", file=sys.stderr)
                pids = list(client.run(os.getpid).values())
                rows.append((f"render_many, LocalCluster of {n}", n, *best(
                    args.runs, fresh, lambda o: render3d.batch.render_many(jobs, client, out_dir=o, progress=False),
                    pids)))

    bare_wall, bare_cpu = rows[0][2:]
    print(f"{len(jobs)} thumbnails of {SIZE[0]}x{SIZE[1]}, one thread a render, {os.cpu_count()} cores, "
          f"best of {args.runs}, load average {os.getloadavg()[0]:.1f}\n")
    print("| run | workers | wall s | thumbnails / s | 2 workers / 1 (wall) | CPU s | CPU overhead a job vs the bare loop |")
    print("|---|---|---|---|---|---|---|")
    for i, (label, n, wall, cpu) in enumerate(rows):
        speedup = f"{rows[i - 1][2] / wall:.2f}x" if n == 2 else ""
        overhead = f"{(cpu - bare_cpu) / len(jobs) * 1e3:+.0f} ms" if n == 1 and i > 0 else ""
        print(f"| {label} | {n} | {wall:.1f} | {len(jobs) / wall:.2f} | {speedup} | {cpu:.1f} | {overhead} |")


if __name__ == "__main__":
    main()
