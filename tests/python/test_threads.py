"""The GIL is released while rendering: Python code runs meanwhile, and two renders in two
threads overlap in time."""
import os
import threading
import time

import numpy as np
import pytest

import render3d as r3d

SIZE, AA = (1600, 1200), 4  # about 0.2-0.3 s on one core


@pytest.fixture(scope="module")
def scene(spot):
    return r3d.load_scene(spot)


def timed_render(scene, out=None):
    t0 = time.perf_counter()
    r3d.render(scene, imgsize=SIZE, aa=AA, threads=1)
    t1 = time.perf_counter()
    if out is not None:
        out.append((t0, t1))
    return t1 - t0


def test_python_runs_while_a_render_runs(scene):
    """With the GIL held, the main thread would stall for the whole render."""
    spans = []
    worker = threading.Thread(target=timed_render, args=(scene, spans))
    ticks = []
    worker.start()
    while worker.is_alive():
        ticks.append(time.perf_counter())
    worker.join()
    (t0, t1), = spans
    inside = [t for t in ticks if t0 <= t <= t1]
    gaps = [b - a for a, b in zip(inside, inside[1:])]
    assert len(inside) > 100, "the main thread barely ran during the render"
    assert max(gaps) < 0.5 * (t1 - t0), f"main thread stalled {max(gaps):.3f} s of a {t1 - t0:.3f} s render"


def wall_over_cpu(work):
    """Runs work() in two threads at once: wall time / the CPU time both threads spent, and
    the (start, end) span of each. A held GIL serialises them: >= 1. Two free cores: 0.5."""
    results = []

    def run():
        c0, t0 = time.thread_time(), time.perf_counter()
        work()
        results.append((time.thread_time() - c0, t0, time.perf_counter()))

    threads = [threading.Thread(target=run) for _ in range(2)]
    t0 = time.perf_counter()
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    wall = time.perf_counter() - t0
    return wall / sum(r[0] for r in results), [r[1:] for r in results]


@pytest.mark.skipif((os.cpu_count() or 1) < 2, reason="needs 2 cores")
def test_two_renders_in_two_threads_overlap(scene):
    """Two renders in two threads share the cores. The machine may be busy with other work, so
    a control that surely runs in parallel (numpy sorting, which releases the GIL) says whether
    two cores are there to be had; the best of several tries counts."""
    timed_render(scene)  # warm up
    data = np.random.default_rng(0).random(8_000_000)
    renders, controls = [], []
    for _ in range(5):
        ratio, ((a0, a1), (b0, b1)) = wall_over_cpu(lambda: r3d.render(scene, imgsize=SIZE, aa=AA, threads=1))
        assert a0 < b1 and b0 < a1, "the two renders did not overlap in time"
        renders.append(round(ratio, 2))
        if ratio < 0.8:
            return
        controls.append(round(wall_over_cpu(lambda: np.sort(data))[0], 2))
        time.sleep(0.2)
    if min(controls) >= 0.8:
        pytest.skip(f"no second core free (numpy control {controls}; renders {renders})")
    assert min(renders) < max(0.8, min(controls) + 0.1), \
        f"renders did not run in parallel: wall / CPU time {renders}, numpy control {controls}"
