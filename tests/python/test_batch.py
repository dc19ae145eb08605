"""render3d.batch.render_many on a dask.distributed.LocalCluster of 2 worker processes and on
local processes: the OpenSCAD examples and 30 animation frames give the single-process CLI's
bytes, a worker killed mid-batch loses no job, a broken scene is reported and not fatal, and a
rerun skips what is up to date. Small images: the time goes to the scenes' CSG."""
import hashlib
import json
import os
import signal
import subprocess
import threading
import time

import pytest

import render3d
import render3d.batch

from conftest import DATA

EXAMPLES = DATA / "openscad-examples"
SIZE = [48, 36]
FRAMES = 30


def cli_batch(cli, jobs, out, *extra):
    """The CLI's images: each job a `render3d render` process (render3d batch runs them)."""
    r = subprocess.run([str(cli), "batch", str(jobs), "-o", str(out), "-q", "--jobs", "2", *extra],
                       capture_output=True, text=True)
    assert r.returncode in (0, 1), r.stderr
    with open(out / "results.jsonl") as f:
        return {rec["output"]: rec for rec in map(json.loads, f)}


def example_jobs():
    scenes = sorted(EXAMPLES.glob("*/*.scad"))
    return [{"scene": str(p.relative_to(EXAMPLES)), "output": str(p.relative_to(EXAMPLES).with_suffix(".png")),
             "imgsize": SIZE} for p in scenes]


@pytest.fixture(scope="module")
def cluster():
    distributed = pytest.importorskip("distributed")
    # Worker processes (not threads), one thread each; they import render3d from PYTHONPATH.
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
                                  silence_logs=40) as c, distributed.Client(c) as client:
        yield c, client


@pytest.fixture(scope="module")
def examples():
    if not EXAMPLES.is_dir():
        pytest.skip(f"OpenSCAD examples not found at {EXAMPLES} (set R3D_TEST_DATA_DIR)")
    return example_jobs()


def test_examples_on_dask_equal_the_cli(cluster, examples, cli, tmp_path):
    _, client = cluster
    broken = tmp_path / "broken.scad"
    broken.write_text("cube(1);\nsphere(2;\n")
    jobs = examples + [{"scene": str(broken), "output": "broken.png", "imgsize": SIZE}]
    assert len(examples) == 50
    listing = tmp_path / "jobs.jsonl"
    listing.write_text("".join(json.dumps(dict(j, scene=str(EXAMPLES / j["scene"]) if j["scene"] != str(broken)
                                                else j["scene"])) + "\n" for j in jobs))
    expected = cli_batch(cli, listing, tmp_path / "cli")

    out = tmp_path / "dask"
    records = render3d.batch.render_many(jobs, client, out_dir=out, base_dir=EXAMPLES)
    assert [r["output"] for r in records] == [j["output"] for j in jobs]
    for rec in records:
        want = expected[rec["output"]]
        assert rec["ok"] == want["ok"], (rec["output"], rec["diagnostics"], want["diagnostics"])
        if rec["ok"]:
            data = (out / rec["output"]).read_bytes()
            assert data == (tmp_path / "cli" / rec["output"]).read_bytes(), rec["output"]
            assert rec["sha256"] == hashlib.sha256(data).hexdigest() == want["sha256"]
            assert rec["files"] == want["files"]
    assert sum(r["ok"] for r in records) >= 45  # roof() and the like may be missing, not more
    bad = records[-1]
    assert not bad["ok"] and not (out / "broken.png").exists()
    d = bad["diagnostics"][0]
    assert (d["file"], d["line"], d["severity"]) == (str(broken), 2, "error")
    with open(out / "results.jsonl") as f:
        assert [json.loads(line)["output"] for line in f] == [j["output"] for j in jobs]


def kill_one_worker_when_started(pid, out, done, killed):
    """SIGKILL the worker process `pid` once the first frame is back (the batch under way)."""
    while not done.is_set():
        if (out / "results.jsonl").exists() and (out / "results.jsonl").stat().st_size > 0:
            os.kill(pid, signal.SIGKILL)
            killed.append(pid)
            return
        time.sleep(0.02)


def test_animation_frames_on_dask_survive_a_killed_worker(cluster, cli, tmp_path):
    _, client = cluster
    scene = EXAMPLES / "Advanced" / "animation.scad"
    if not scene.exists():
        pytest.skip(f"{scene} not found")
    r = subprocess.run([str(cli), "batch", "--animate", str(FRAMES), str(scene), "-o", str(tmp_path / "cli"),
                        "-q", "--jobs", "2", "--imgsize", ",".join(map(str, SIZE))], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr

    jobs = [{"scene": str(scene), "output": f"frame{i:05d}.png", "imgsize": SIZE, "t": i / FRAMES}
            for i in range(FRAMES)]
    out = tmp_path / "dask"
    out.mkdir()
    pids = sorted(client.run(os.getpid).values())
    done, killed = threading.Event(), []
    killer = threading.Thread(target=kill_one_worker_when_started, args=(pids[0], out, done, killed))
    killer.start()
    try:
        records = render3d.batch.render_many(jobs, client, out_dir=out)
    finally:
        done.set()
        killer.join()
    assert killed, "the batch ended before a worker could be killed"
    assert all(rec["ok"] for rec in records), [r["diagnostics"] for r in records if not r["ok"]]
    frames = [(out / j["output"]).read_bytes() for j in jobs]
    assert frames == [(tmp_path / "cli" / j["output"]).read_bytes() for j in jobs]
    assert len(set(frames)) > FRAMES // 2  # $t moves the arm
    client.wait_for_workers(2, timeout=60)  # the nanny restarted the killed one
    assert pids[0] not in client.run(os.getpid).values()


def test_local_processes_and_rerun(cli, tmp_path):
    (tmp_path / "parts.scad").write_text("r = 6;\n")
    (tmp_path / "gear.scad").write_text("include <parts.scad>\nfor (i = [0:teeth - 1]) rotate(i * 360 / teeth)"
                                        " translate([r, 0, 0]) cube(2, center = true);\ncylinder(r = r, h = 2);\n")
    (tmp_path / "broken.scad").write_text("cube(1);\nsphere(2;\n")
    lines = [{"scene": "gear.scad", "output": "g8.png", "imgsize": SIZE, "D": {"teeth": 8}},
             {"scene": "gear.scad", "output": "g12.png", "imgsize": "48,36", "D": ["teeth=12"], "shading": "flat",
              "camera": "20,-20,20,0,0,0", "aa": 2, "no-shadows": True},
             {"scene": "broken.scad", "output": "broken.png"},
             {"scene": "gear.scad", "output": "bad.png", "color": "1,0,0", "D": {"teeth": 3}}]
    listing = tmp_path / "jobs.jsonl"
    listing.write_text("".join(json.dumps(j) + "\n" for j in lines))
    expected = cli_batch(cli, listing, tmp_path / "cli")

    out = tmp_path / "local"
    records = render3d.batch.render_many(listing, out_dir=out, workers=2)
    assert [r["ok"] for r in records] == [True, True, False, False]
    for rec in records[:2]:
        assert (out / rec["output"]).read_bytes() == (tmp_path / "cli" / rec["output"]).read_bytes()
        assert rec["inputs"] == expected[rec["output"]]["inputs"]  # the CLI's hash of the same inputs
        assert rec["files"] == [str(tmp_path / "gear.scad"), str(tmp_path / "parts.scad")]
    assert records[2]["diagnostics"][0]["line"] == 2
    assert "not available in render3d.batch" in records[3]["diagnostics"][0]["message"]

    again = render3d.batch.render_many(listing, out_dir=out, workers=2)
    assert [r.get("skipped", False) for r in again] == [True, True, False, False]
    (tmp_path / "parts.scad").write_text("r = 7;\n")
    third = render3d.batch.render_many(listing, out_dir=out, workers=2)
    assert [r.get("skipped", False) for r in third] == [False, False, False, False]
    assert third[0]["sha256"] != records[0]["sha256"]
    # The CLI resumes what Python did (and the other way round): the same records and hashes.
    r = subprocess.run([str(cli), "batch", str(listing), "-o", str(out)], capture_output=True, text=True)
    assert "2 up to date" in r.stderr, r.stderr
    # An output outside out_dir is refused.
    outside = render3d.batch.render_many([{"scene": "gear.scad", "output": "../escape.png"}],
                                         out_dir=tmp_path / "outside", base_dir=tmp_path)
    assert "outside the output folder" in outside[0]["diagnostics"][0]["message"]
    assert not (tmp_path / "escape.png").exists()


def test_files_keyword_lists_what_the_scene_read(scad, tmp_path):
    (tmp_path / "lib.scad").write_text("module m() cube(1);\n")
    path = scad("use <lib.scad>\nm();\n")
    files = []
    render3d.load_scene(path, files=files)
    assert files == [str(path), str(tmp_path / "lib.scad")]
    with pytest.raises(render3d.UsageError):
        render3d.load_scene(path, files=())
