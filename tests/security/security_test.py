#!/usr/bin/env python3
"""Issue 14's attacks on output files, readers and diagnostics (docs/security.md), each of which
must hold: nothing overwritten through a planted link, files keep what they are, no temporary
left by a signal or --timeout, small inputs that would need gigabytes refused quickly with a
located error, mesh-reader errors with real file/line/column fields.
    python3 tests/security/security_test.py build/apps/render3d/render3d
"""
import json
import os
import resource
import signal
import stat
import struct
import subprocess
import sys
import tempfile
import time
import unittest
import zlib

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "editor"))
from editor_server import EditorServer  # noqa: E402

R3D = None


def stop(server):
    server.stop()
    server.proc.stdout.close()
    server.proc.stderr.close()


def run(*args, cwd=None, timeout=60):
    return subprocess.run([R3D, *args], capture_output=True, text=True, cwd=cwd, timeout=timeout)


def blank_png(path, width, height):
    """An 8-bit grey PNG of zeros: a few kilobytes for millions of pixels."""
    rows = b"".join(b"\0" + bytes(width) for _ in range(height))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0)) +
                chunk(b"IDAT", zlib.compress(rows, 9)) + chunk(b"IEND", b""))


def dxf(entities, blocks=""):
    return f"0\nSECTION\n2\nBLOCKS\n{blocks}0\nENDSEC\n0\nSECTION\n2\nENTITIES\n{entities}0\nENDSEC\n0\nEOF\n"


class Security(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def path(self, name):
        return os.path.join(self.dir, name)

    def write(self, name, text):
        with open(self.path(name), "w") as f:
            f.write(text)
        return self.path(name)

    def leftovers(self):
        return sorted(n for n in os.listdir(self.dir) if ".tmp" in n)

    def refused_quickly(self, scene_text, expected, seconds=10):
        """The run fails with a located error containing `expected`, fast, writing nothing."""
        scene = self.write("scene.scad", scene_text)
        t0 = time.time()
        p = run("export", scene, "-o", self.path("out.stl"), "--diagnostics", "json", timeout=120)
        elapsed = time.time() - t0
        self.assertNotEqual(p.returncode, 0, p.stderr)
        self.assertIn(expected, p.stderr)
        d = json.loads(p.stderr.strip().splitlines()[-1])
        self.assertIsNotNone(d["file"], d)
        self.assertGreater(d["line"], 0, d)
        self.assertLess(elapsed, seconds)
        self.assertFalse(os.path.exists(self.path("out.stl")))

    # 1. A link planted at the temporary name the old code used (.NAME.tmp<PID>.<n>.EXT) for the
    # next process ids is not followed: the victim is untouched.
    def test_planted_symlinks_at_temporary_names_are_not_followed(self):
        scene = self.write("s.scad", "cube(1);\n")
        victim = self.write("victim.txt", "precious\n")
        probe = subprocess.Popen(["true"])
        probe.wait()
        for pid in range(probe.pid + 1, probe.pid + 64):
            for n in range(3):
                os.symlink(victim, self.path(f".out.png.tmp{pid}.{n}.png"))
        p = run(scene, "-o", self.path("out.png"), "--imgsize", "32,24", cwd=self.dir)
        self.assertEqual(p.returncode, 0, p.stderr)
        with open(victim) as f:
            self.assertEqual(f.read(), "precious\n")
        self.assertTrue(os.path.isfile(self.path("out.png")) and not os.path.islink(self.path("out.png")))

    # 2. An output written over a 0600 file stays 0600.
    def test_output_keeps_the_mode_of_the_file_it_replaces(self):
        scene = self.write("s.scad", "cube(1);\n")
        out = self.write("out.stl", "old")
        os.chmod(out, 0o600)
        p = run("export", scene, "-o", out)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertEqual(stat.S_IMODE(os.stat(out).st_mode), 0o600)
        with open(out, "rb") as f:
            self.assertNotEqual(f.read(), b"old")

    # 2. The editor's Save: a 0600 scene stays 0600; a symlinked scene updates its target.
    def test_editor_save_keeps_mode_and_symlink(self):
        target = self.write("real.scad", "cube(1);\n")
        os.chmod(target, 0o600)
        link = self.path("link.scad")
        os.symlink("real.scad", link)
        server = EditorServer(R3D, link)
        try:
            status, answer = server.post("/api/save", {"source": "sphere(2);\n"})
            self.assertEqual(status, 200, answer)
        finally:
            stop(server)
        self.assertTrue(os.path.islink(link))
        with open(target) as f:
            self.assertEqual(f.read(), "sphere(2);\n")
        self.assertEqual(stat.S_IMODE(os.stat(target).st_mode), 0o600)
        self.assertEqual(self.leftovers(), [])

    # 3. SIGINT and SIGTERM while an output is being written: no temporary, the old file intact.
    def test_signal_during_write_leaves_no_temporary(self):
        scene = self.write("s.scad", "sphere(1, $fn=64);\n")
        for sig in (signal.SIGINT, signal.SIGTERM):
            out = self.write("out.png", "old image")
            proc = subprocess.Popen([R3D, scene, "-o", out, "--imgsize", "4000,4000", "--aa", "8", "--scanline", "-q"],
                                    stdout=subprocess.PIPE, stderr=subprocess.PIPE)
            deadline = time.time() + 30
            while not self.leftovers() and time.time() < deadline:
                time.sleep(0.02)
            self.assertTrue(self.leftovers(), "the temporary never appeared")
            proc.send_signal(sig)
            proc.communicate(timeout=30)
            self.assertEqual(proc.returncode, -sig)
            self.assertEqual(self.leftovers(), [])
            with open(out) as f:
                self.assertEqual(f.read(), "old image")

    # 3. A killed editor's scratch folder is removed by the next editor.
    def test_stale_editor_scratch_folder_is_removed(self):
        probe = subprocess.Popen(["true"])
        probe.wait()  # a process id that is gone
        stale = os.path.join(tempfile.gettempdir(), f"render3d-edit-{probe.pid}-test{os.getpid()}")
        os.makedirs(stale, exist_ok=True)
        with open(os.path.join(stale, "render.png"), "w") as f:
            f.write("x")
        stop(EditorServer(R3D, self.write("s.scad", "cube(1);\n")))
        exists = os.path.exists(stale)
        if exists:
            subprocess.run(["rm", "-rf", stale])
        self.assertFalse(exists)

    # 5. --timeout: exit 1, "error: timed out after S s" (text and JSON), nothing written.
    def test_timeout_stops_the_run_and_writes_nothing(self):
        scene = self.write("s.scad", "sphere(1, $fn=64);\n")
        out = self.path("out.png")
        t0 = time.time()
        p = run(scene, "-o", out, "--imgsize", "4000,4000", "--aa", "8", "--timeout", "0.5")
        self.assertLess(time.time() - t0, 10)
        self.assertEqual((p.returncode, p.stderr), (1, "render3d: error: timed out after 0.5 s\n"))
        self.assertFalse(os.path.exists(out))
        self.assertEqual(self.leftovers(), [])
        p = run(scene, "-o", out, "--imgsize", "4000,4000", "--aa", "8", "--timeout", "0.5", "--diagnostics", "json")
        self.assertEqual(p.returncode, 1)
        self.assertEqual(json.loads(p.stderr)["message"], "timed out after 0.5 s")
        self.assertEqual(run(scene, "-o", out, "--timeout", "0").returncode, 2)
        p = run(scene, "-o", out, "--imgsize", "32,24", "--timeout", "60")
        self.assertEqual(p.returncode, 0, p.stderr)

    # 7. Out of memory is a message and exit 1, in text and JSON, and no file (a 1 GiB
    # address space for a PNG frame of 16000 x 16000 pixels: 1 GiB of RGBA bytes, which the
    # renderer writes for an 8-bit file instead of floats).
    def test_out_of_memory_is_reported(self):
        scene = self.write("s.scad", "sphere(1, $fn=64);\n")
        out = self.path("out.png")

        def limit_memory():
            resource.setrlimit(resource.RLIMIT_AS, (1 << 30, 1 << 30))

        for extra, expected in (([], "render3d: error: out of memory\n"),
                                (["--diagnostics", "json"], None)):
            p = subprocess.run([R3D, scene, "-o", out, "--imgsize", "16000,16000", *extra], capture_output=True,
                               text=True, preexec_fn=limit_memory, timeout=120)
            if "AddressSanitizer" in p.stderr:
                self.skipTest("AddressSanitizer reserves its shadow memory past any address-space limit "
                              "(the Release stage runs this test)")
            self.assertEqual(p.returncode, 1, p.stderr)
            if expected:
                self.assertEqual(p.stderr, expected)
            else:
                self.assertEqual(json.loads(p.stderr)["message"], "out of memory")
            self.assertFalse(os.path.exists(out))
            self.assertEqual(self.leftovers(), [])

    # 6. A 15 KB PNG DEM of 4000 x 4000 is refused from its header.
    def test_huge_png_dem_is_refused_before_decoding(self):
        blank_png(self.path("dem.png"), 4000, 4000)
        self.assertLess(os.path.getsize(self.path("dem.png")), 20000)
        self.refused_quickly('terrain(file="dem.png");\n', "use step = n", seconds=5)

    # 6. The same for surface(), which read the whole image first.
    def test_huge_png_surface_is_refused_before_decoding(self):
        blank_png(self.path("s.png"), 4000, 4000)
        self.refused_quickly('surface(file="s.png");\n', "over the 2048 x 2048 a surface may have", seconds=5)

    # 6. A 400 KB PNG texture of 20000 x 20000 (44 s and 3.4 GB when it was read whole).
    def test_huge_png_texture_is_refused_before_decoding(self):
        blank_png(self.path("t.png"), 20000, 20000)
        self.refused_quickly('texture(file="t.png", mapping="planar") cube(1);\n',
                             "over the 8192 x 8192 a texture may have", seconds=5)

    # 6. A CSV DEM of 2 x 3 million points.
    def test_huge_csv_dem_is_refused(self):
        with open(self.path("dem.csv"), "w") as f:
            for _ in range(2):
                f.write(",".join(["0"] * 3000000) + "\n")
        self.refused_quickly('terrain(file="dem.csv");\n', "over 2048 x 2048", seconds=20)

    # 6. Blocks that each insert the one before twice, 10 deep: 1024 copies of one circle.
    def test_dxf_doubled_blocks(self):
        circle = "0\nCIRCLE\n8\n0\n10\n0\n20\n0\n40\n10\n"
        blocks = "0\nBLOCK\n8\n0\n2\nB0\n70\n0\n10\n0\n20\n0\n" + circle + "0\nENDBLK\n8\n0\n"
        for d in range(1, 11):
            insert = f"0\nINSERT\n8\n0\n2\nB{d - 1}\n10\n0\n20\n0\n"
            blocks += f"0\nBLOCK\n8\n0\n2\nB{d}\n70\n0\n10\n0\n20\n0\n" + insert * 2 + "0\nENDBLK\n8\n0\n"
        self.write("b.dxf", dxf("0\nINSERT\n8\n0\n2\nB10\n10\n0\n20\n0\n", blocks))
        scene = self.write("s.scad", 'linear_extrude(1) import("b.dxf");\n')
        t0 = time.time()
        p = run("export", scene, "-o", self.path("out.stl"), timeout=120)
        self.assertLess(time.time() - t0, 5)
        # 1024 copies cancel in pairs under the even-odd rule, as in OpenSCAD: nothing is left.
        if os.path.exists(self.path("out.stl")):
            with open(self.path("out.stl"), "rb") as f:
                self.assertEqual(struct.unpack("<I", f.read(84)[80:84])[0], 0)
        # 2^40 copies are refused before they are made.
        blocks += "".join(f"0\nBLOCK\n8\n0\n2\nB{d}\n70\n0\n10\n0\n20\n0\n" +
                          f"0\nINSERT\n8\n0\n2\nB{d - 1}\n10\n0\n20\n0\n" * 2 + "0\nENDBLK\n8\n0\n" for d in range(11, 31))
        self.write("b.dxf", dxf("0\nINSERT\n8\n0\n2\nB30\n10\n0\n20\n0\n", blocks))
        t0 = time.time()
        p = run("export", scene, "-o", self.path("out.stl"), timeout=120)
        self.assertLess(time.time() - t0, 5)
        self.assertEqual(p.returncode, 1, p.stderr)
        self.assertIn("line segments", p.stderr)

    # 6. 2000 overlapping triangles: their crossings are counted and refused.
    def test_dxf_of_crossing_triangles(self):
        import random
        rnd = random.Random(1)
        entities = ""
        for _ in range(2000):
            pts = "".join(f"10\n{rnd.uniform(0, 100):.4f}\n20\n{rnd.uniform(0, 100):.4f}\n" for _ in range(3))
            entities += "0\nLWPOLYLINE\n8\n0\n90\n3\n70\n1\n" + pts
        self.write("t.dxf", dxf(entities))
        self.refused_quickly('linear_extrude(1) import("t.dxf");\n', "cross each other", seconds=10)

    # 6. 1000 atoms 0.2 A apart: not a million bonds.
    def test_xyz_of_crowded_atoms(self):
        lines = [f"C {0.2 * (i % 10):.1f} {0.2 * (i // 10 % 10):.1f} {0.2 * (i // 100):.1f}" for i in range(1000)]
        self.write("m.xyz", "1000\ncrowded\n" + "\n".join(lines) + "\n")
        self.refused_quickly('molecule(file="m.xyz");\n', "within bonding distance", seconds=10)

    # 11. Mesh-reader errors carry file, line and column as fields.
    def test_mesh_reader_errors_are_located(self):
        cases = {
            "bad.off": ("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", 6, 7),
            "bad.obj": ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", 4, 7),
            "bad.ply": ("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                        "property float z\nend_header\n0 0 zz\n", 8, 5),
        }
        for name, (text, line, column) in cases.items():
            self.write(name, text)
            p = run(self.path(name), "-o", self.path("x.png"), "--diagnostics", "json")
            self.assertEqual(p.returncode, 3, p.stderr)
            d = json.loads(p.stderr)
            self.assertEqual((d["file"], d["line"], d["column"]), (self.path(name), line, column), d)
            self.assertNotIn(name + ":", d["message"])

    # 11. A truncated STL is an unreadable file (exit 3), as for the other formats.
    def test_truncated_stl_exits_3(self):
        scene = self.write("s.scad", "cube(1);\n")
        self.assertEqual(run("export", scene, "-o", self.path("c.stl")).returncode, 0)
        with open(self.path("c.stl"), "rb") as f:
            data = f.read()
        with open(self.path("cut.stl"), "wb") as f:
            f.write(data[:300])
        with open(self.path("cut_ascii.stl"), "w") as f:
            f.write("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n")
        for name in ("cut.stl", "cut_ascii.stl"):
            p = run(self.path(name), "-o", self.path("x.png"), "--diagnostics", "json")
            self.assertEqual(p.returncode, 3, p.stderr)
            self.assertEqual(json.loads(p.stderr)["file"], self.path(name))

    # 11. NUL and control bytes from a file do not reach the terminal raw.
    def test_control_bytes_are_escaped_in_text_messages(self):
        self.write("esc\x1b[31m.scad", "cube(1);\n")
        scene = self.write("s.scad", 'include <esc\x1b[31m.scad>\nfoo\x01();\n')
        p = subprocess.run([R3D, scene, "-o", self.path("x.png")], capture_output=True)
        self.assertEqual(p.returncode, 1)
        self.assertNotIn(b"\x1b", p.stderr)
        self.assertNotIn(b"\x01", p.stderr)


if __name__ == "__main__":
    R3D = os.path.abspath(sys.argv.pop(1))
    unittest.main()
