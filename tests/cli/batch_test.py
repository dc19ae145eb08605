#!/usr/bin/env python3
"""End-to-end tests of `render3d batch`: job lines to `render3d render` runs (same bytes),
results.jsonl, failing jobs reported without stopping the others, the up-to-date check
(scene text, included files, options) and resumption, --animate with --assemble (GIF and
APNG), `render -d` and `--t`. Run by ctest; by hand:
    python3 tests/cli/batch_test.py build/apps/render3d/render3d
"""
import hashlib
import json
import os
import struct
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import pngfile  # noqa: E402

R3D = None
SIZE = "48,36"

GEAR = """include <parts.scad>
teeth = 8;
for (i = [0:teeth - 1]) rotate(i * 360 / teeth) translate([r, 0, 0]) cube([4, 2, 2], center = true);
cylinder(r = r, h = 2, center = true, $fn = 24);
"""
PARTS = "r = 6;\n"
SWING = "rotate([0, 0, $t * 360]) translate([5, 0, 0]) cube([6, 2, 2], center = true);\ncube(1);\n"


def run(*args, cwd=None):
    return subprocess.run([R3D, *args], capture_output=True, text=True, cwd=cwd)


def read(path):
    with open(path, "rb") as f:
        return f.read()


def records(out):
    with open(os.path.join(out, "results.jsonl")) as f:
        return [json.loads(line) for line in f]


class Batch(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name
        self.write("gear.scad", GEAR)
        self.write("parts.scad", PARTS)
        self.write("swing.scad", SWING)
        self.write("broken.scad", "cube(1);\nsphere(2;\n")  # a parse error on line 2

    def tearDown(self):
        self.tmp.cleanup()

    def path(self, *names):
        return os.path.join(self.dir, *names)

    def write(self, name, text):
        with open(self.path(name), "w") as f:
            f.write(text)

    def jobs(self, lines, name="jobs.jsonl"):
        self.write(name, "".join((l if isinstance(l, str) else json.dumps(l)) + "\n" for l in lines))
        return self.path(name)

    def single(self, *args):
        """The bytes of one plain `render3d render` run."""
        out = self.path("single.png")
        r = run(*args, "-o", out, "-q")
        self.assertEqual(r.returncode, 0, r.stderr)
        data = read(out)
        os.remove(out)
        return data

    GOOD = [{"scene": "gear.scad", "output": "gear.png", "imgsize": [48, 36]},
            {"scene": "gear.scad", "output": "sub/gear20.png", "imgsize": [48, 36], "D": {"teeth": 20},
             "shading": "flat", "viewall": True},
            {"scene": "swing.scad", "output": "swing.png", "imgsize": "48,36", "t": 0.25, "aa": 2,
             "camera": [20, -20, 20, 0, 0, 0]}]

    def test_jobs_render_as_single_runs_and_failures_are_reported(self):
        jobs = self.jobs(self.GOOD + [{"scene": "broken.scad", "output": "broken.png", "imgsize": [48, 36]},
                                      "{not json", {"output": "x.png"}, {"scene": "gear.scad", "output": "bad.png",
                                                                         "imgsize": "wide"}])
        out = self.path("out")
        r = run("batch", jobs, "-o", out, "--jobs", "2")
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("broken.png' failed", r.stderr)
        self.assertIn("broken.scad:2:", r.stderr)
        res = records(out)
        self.assertEqual([x["line"] for x in res], [1, 2, 3, 4, 5, 6, 7])
        self.assertEqual([x["ok"] for x in res], [True, True, True, False, False, False, False])
        expected = {
            "gear.png": self.single("render", self.path("gear.scad"), "--imgsize", SIZE),
            "sub/gear20.png": self.single("render", self.path("gear.scad"), "--imgsize", SIZE, "-D", "teeth=20",
                                          "--shading", "flat", "--viewall"),
            "swing.png": self.single("render", self.path("swing.scad"), "--imgsize", SIZE, "--t", "0.25",
                                     "--aa", "2", "--camera", "20,-20,20,0,0,0"),
        }
        for rec in res[:3]:
            data = read(os.path.join(out, rec["output"]))
            self.assertEqual(data, expected[rec["output"]], rec["output"])
            self.assertEqual(rec["sha256"], hashlib.sha256(data).hexdigest())
            self.assertGreater(rec["seconds"], 0)
            self.assertEqual(rec["exit_code"], 0)
        self.assertEqual(res[0]["files"], [self.path("gear.scad"), self.path("parts.scad")])
        broken = res[3]["diagnostics"][0]
        self.assertEqual((broken["file"], broken["line"], broken["severity"]), (self.path("broken.scad"), 2, "error"))
        self.assertEqual(res[3]["exit_code"], 1)
        self.assertIsNone(res[3]["sha256"])
        self.assertFalse(os.path.exists(os.path.join(out, "broken.png")))
        self.assertEqual(res[4]["diagnostics"][0]["line"], 5)  # the job file's line
        self.assertIn('no "scene"', res[5]["diagnostics"][0]["message"])
        self.assertIn("--imgsize", res[6]["diagnostics"][0]["message"])
        # No progress bar when stderr is no terminal.
        self.assertNotIn("\r", r.stderr)

    def test_rerun_skips_what_is_up_to_date(self):
        jobs = self.jobs(self.GOOD)
        out = self.path("out")
        self.assertEqual(run("batch", jobs, "-o", out, "-q").returncode, 0)
        first = records(out)
        r = run("batch", jobs, "-o", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("0 rendered, 3 up to date", r.stderr)
        self.assertTrue(all(x.get("skipped") for x in records(out)))
        # An included file changes: both jobs of that scene render again, the third does not.
        self.write("parts.scad", "r = 7;\n")
        self.assertEqual(run("batch", jobs, "-o", out, "-q").returncode, 0)
        third = records(out)
        self.assertEqual([x.get("skipped", False) for x in third], [False, False, True])
        self.assertNotEqual(third[0]["sha256"], first[0]["sha256"])
        # An option changes: that job alone.
        changed = [dict(j) for j in self.GOOD]
        changed[2]["t"] = 0.5
        self.jobs(changed)
        self.assertEqual(run("batch", jobs, "-o", out, "-q").returncode, 0)
        self.assertEqual([x.get("skipped", False) for x in records(out)], [True, True, False])
        # --force renders everything.
        self.assertEqual(run("batch", jobs, "-o", out, "-q", "--force").returncode, 0)
        self.assertEqual([x.get("skipped", False) for x in records(out)], [False, False, False])

    def test_an_interrupted_batch_resumes(self):
        jobs = self.jobs(self.GOOD)
        out = self.path("out")
        self.assertEqual(run("batch", jobs, "-o", out, "-q").returncode, 0)
        # As if stopped after two jobs: the third's output is missing and the log cut mid-line.
        with open(os.path.join(out, "results.jsonl")) as f:
            lines = f.read().splitlines()
        with open(os.path.join(out, "results.jsonl"), "w") as f:
            f.write(lines[0] + "\n" + lines[1] + "\n" + lines[2][:40])
        os.remove(os.path.join(out, "swing.png"))
        self.assertEqual(run("batch", jobs, "-o", out, "-q").returncode, 0)
        res = records(out)
        self.assertEqual([x.get("skipped", False) for x in res], [True, True, False])
        self.assertTrue(os.path.exists(os.path.join(out, "swing.png")))
        # A changed output file is no longer up to date either.
        with open(os.path.join(out, "gear.png"), "ab") as f:
            f.write(b"x")
        self.assertEqual(run("batch", jobs, "-o", out, "-q").returncode, 0)
        self.assertEqual([x.get("skipped", False) for x in records(out)], [False, True, True])

    def test_same_bytes_at_any_number_of_processes(self):
        jobs = self.jobs(self.GOOD)
        self.assertEqual(run("batch", jobs, "-o", self.path("a"), "-q", "--jobs", "1").returncode, 0)
        self.assertEqual(run("batch", jobs, "-o", self.path("b"), "-q", "--jobs", "3").returncode, 0)
        for j in self.GOOD:
            self.assertEqual(read(self.path("a", j["output"])), read(self.path("b", j["output"])))

    def test_animate_frames_and_assembly(self):
        out = self.path("frames")
        r = run("batch", "--animate", "4", self.path("swing.scad"), "-o", out, "--imgsize", SIZE,
                "--assemble", "swing.png", "-q")
        self.assertEqual(r.returncode, 0, r.stderr)
        frames = [read(os.path.join(out, f"frame{i:05d}.png")) for i in range(4)]
        for i, data in enumerate(frames):
            self.assertEqual(data, self.single("render", self.path("swing.scad"), "--imgsize", SIZE,
                                               "--t", str(i / 4)))
        self.assertEqual(len(set(frames)), 4)  # $t moves the scene
        # The APNG: acTL with 4 frames, then fcTL + data for each, sequence numbers in order, and
        # each frame's image data that of its frame file.
        kinds = list(pngfile.chunks(read(os.path.join(out, "swing.png"))))
        actl = [b for k, b in kinds if k == b"acTL"]
        self.assertEqual(struct.unpack(">II", actl[0]), (4, 0))
        sequence = [struct.unpack(">I", b[:4])[0] for k, b in kinds if k in (b"fcTL", b"fdAT")]
        self.assertEqual(sequence, list(range(len(sequence))))
        data_of_frames, current = [], None
        for k, b in kinds:
            if k == b"fcTL":
                current = b""
                data_of_frames.append(current)
            if k in (b"IDAT", b"fdAT"):
                data_of_frames[-1] += b if k == b"IDAT" else b[4:]
        self.assertEqual(data_of_frames, [b"".join(b for k, b in pngfile.chunks(f) if k == b"IDAT") for f in frames])
        # GIF through OpenImageIO: four images.
        r = run("batch", "--animate", "4", self.path("swing.scad"), "-o", out, "--imgsize", SIZE,
                "--assemble", "swing.gif", "--fps", "5", "-q")
        self.assertEqual(r.returncode, 0, r.stderr)
        gif = read(os.path.join(out, "swing.gif"))
        self.assertTrue(gif.startswith(b"GIF89a"))
        self.assertEqual(gif.count(b"\x21\xf9\x04"), 4)  # a graphic control block per frame
        self.assertEqual(len(records(out)), 4)
        self.assertTrue(all(x.get("skipped") for x in records(out)))  # the frames were up to date

    def test_usage_errors(self):
        jobs = self.jobs(self.GOOD + [{"scene": "swing.scad", "output": "gear.png"}])
        r = run("batch", jobs, "-o", self.path("out"))
        self.assertEqual(r.returncode, 2)
        self.assertIn("jobs.jsonl:4:", r.stderr)
        self.assertIn("both write 'gear.png'", r.stderr)
        r = run("batch", jobs, "-o", self.path("out"), "--imgsize", "3,3")
        self.assertEqual(r.returncode, 2)
        self.assertIn("render options go in the job lines", r.stderr)
        r = run("batch", jobs, "-o", self.path("out"), "--assemble", "a.gif")
        self.assertEqual(r.returncode, 2)
        r = run("batch", self.path("nothing.jsonl"), "-o", self.path("out"))
        self.assertEqual(r.returncode, 3)
        aov = self.jobs([{"scene": "gear.scad", "aov": "depth=d.exr"}], "aov.jsonl")
        r = run("batch", aov, "-o", self.path("out"))
        self.assertEqual(r.returncode, 1)
        self.assertIn('"aov" cannot be set in a batch', r.stderr)
        escape = self.jobs([{"scene": "gear.scad", "output": "../escape.png"},
                            {"scene": "gear.scad", "output": self.path("abs.png")}], "escape.jsonl")
        r = run("batch", escape, "-o", self.path("out"))
        self.assertEqual(r.returncode, 1)
        self.assertEqual(r.stderr.count("is outside the output folder"), 2, r.stderr)
        self.assertFalse(os.path.exists(self.path("escape.png")) or os.path.exists(self.path("abs.png")))

    def test_deps_file(self):
        deps = self.path("gear.d")
        r = run("render", self.path("gear.scad"), "-o", self.path("gear out.png"), "--imgsize", SIZE, "-q",
                "-d", deps)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(deps) as f:
            text = f.read()
        target, files = text.split(": ", 1)
        self.assertEqual(target, self.path("gear\\ out.png"))
        self.assertEqual(files.replace("\\\n", " ").split(), [self.path("gear.scad"), self.path("parts.scad")])
        # A failed run writes no dependency file.
        os.remove(deps)
        self.assertEqual(run("render", self.path("broken.scad"), "-o", self.path("b.png"), "-d", deps).returncode, 1)
        self.assertFalse(os.path.exists(deps))


if __name__ == "__main__":
    R3D = sys.argv.pop(1)
    unittest.main()
