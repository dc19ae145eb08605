#!/usr/bin/env python3
"""What a render3d process loads: `--version` and a render to PNG never load OpenImageIO (its
~250 libraries cost 0.4 s of start-up) nor the editor's HTTP server (httplib and OpenSSL,
~5 ms); JPEG, TIFF and EXR still work through the plugin librender3d_oiio.so, and a missing
plugin is a clear error. Not timed: the loader's own log
(LD_DEBUG=files) says which libraries a run opened. Run by ctest with the built binary:
    python3 tests/cli/startup_test.py build/apps/render3d/render3d
"""
import os
import struct
import subprocess
import sys
import tempfile
import unittest
import zlib

R3D = None


def run(*args, env=None):
    return subprocess.run([R3D, *args], capture_output=True, text=True, env={**os.environ, **(env or {})})


def loaded_libraries(*args, env=None):
    """The exit status and the file names of every shared library the run loaded."""
    p = run(*args, env={"LD_DEBUG": "files", **(env or {})})
    names = set()
    for line in p.stderr.splitlines():
        # "  1234:	file=libfoo.so.1 [0];  needed by ..." or "...;  dynamically loaded by ..."
        if "file=" in line and ("needed by" in line or "dynamically loaded by" in line):
            names.add(os.path.basename(line.split("file=", 1)[1].split(" ", 1)[0]))
    return p.returncode, names


def png_chunk(kind, body):
    return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))


class Startup(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name
        self.cube = os.path.join(self.dir, "c.scad")
        with open(self.cube, "w") as f:
            f.write("cube(1);\n")

    def tearDown(self):
        self.tmp.cleanup()

    def out(self, name):
        return os.path.join(self.dir, name)

    def assert_without_openimageio(self, libs):
        self.assertTrue(any(n.startswith("libc.so") for n in libs), "LD_DEBUG=files gave no list")
        heavy = ("OpenImageIO", "render3d_oiio", "render3d_http", "httplib", "libssl", "libcrypto")
        self.assertFalse({n for n in libs if any(h in n for h in heavy)}, "heavy libraries were loaded")

    def test_version_loads_no_openimageio(self):
        status, libs = loaded_libraries("--version")
        self.assertEqual(status, 0)
        self.assert_without_openimageio(libs)

    def test_png_render_and_diff_load_no_openimageio(self):
        png = self.out("c.png")
        status, libs = loaded_libraries(self.cube, "-o", png, "--imgsize", "480,360")
        self.assertEqual(status, 0)
        self.assert_without_openimageio(libs)
        status, libs = loaded_libraries("diff", png, png, "--diff-image", self.out("d.png"))
        self.assertEqual(status, 0)
        self.assert_without_openimageio(libs)

    def test_exr_jpg_tif_through_the_plugin(self):
        png = self.out("c.png")
        self.assertEqual(run(self.cube, "-o", png, "--imgsize", "64,48").returncode, 0)
        for ext in ("exr", "jpg", "tif"):
            path = self.out("c." + ext)
            env = None
            if ext == "jpg" and "ASAN_OPTIONS" in os.environ:
                # LeakSanitizer's exit-time scan crashes ("Tracer caught signal 11") on a bogus
                # dynamic-TLS range after OpenImageIO's JPEG writer ran (LLVM 14; the range is
                # the loader's, no allocation of ours): ASan and UBSan stay, the leak check goes.
                env = {"ASAN_OPTIONS": os.environ["ASAN_OPTIONS"] + ":detect_leaks=0"}
            status, libs = loaded_libraries(self.cube, "-o", path, "--imgsize", "64,48", env=env)
            self.assertEqual(status, 0)
            self.assertIn("librender3d_oiio.so", libs)
            self.assertTrue(os.path.getsize(path) > 0)
            # Read back through the plugin too: EXR and TIFF hold the PNG's pixels; JPEG is
            # lossy (ringing at the edges) and has no alpha.
            lossy = ["--threshold", "40", "--allowed", "0.05", "--allowed-coverage", "1"]
            p = run("diff", png, path, *(lossy if ext == "jpg" else ["--threshold", "0"]))
            self.assertEqual(p.returncode, 0, ext + ": " + p.stdout + p.stderr)

    def test_missing_plugin_is_a_clear_error(self):
        missing = {"RENDER3D_PLUGIN_DIR": self.out("nowhere")}
        p = run(self.cube, "-o", self.out("c.exr"), "--imgsize", "64,48", env=missing)
        self.assertEqual(p.returncode, 3, p.stderr)
        self.assertIn("cannot write '" + self.out("c.exr") + "'", p.stderr)
        self.assertIn("OpenImageIO plugin: render3d's plugin librender3d_oiio.so is not installed", p.stderr)
        self.assertIn(self.out("nowhere/librender3d_oiio.so"), p.stderr)  # where it looked
        self.assertEqual(sorted(os.listdir(self.dir)), ["c.scad"])  # nothing half written
        # PNG needs no plugin.
        p = run(self.cube, "-o", self.out("c.png"), "--imgsize", "64,48", env=missing)
        self.assertEqual(p.returncode, 0, p.stderr)

    def test_editor_without_its_http_plugin_is_a_clear_error(self):
        p = run("edit", self.cube, "--port", "0", env={"RENDER3D_PLUGIN_DIR": self.out("nowhere")})
        self.assertEqual(p.returncode, 1, p.stderr)
        self.assertIn("the editor needs its HTTP server: render3d's plugin librender3d_http.so is not installed",
                      p.stderr)

    def test_libpng_errors_are_located_messages_not_raw_output(self):
        # A PNG whose header is fine and whose image data is cut short.
        header = png_chunk(b"IHDR", struct.pack(">IIBBBBB", 8, 8, 8, 6, 0, 0, 0))
        data = zlib.compress(bytes(8 * 33))[:10]
        bad = self.out("bad.png")
        with open(bad, "wb") as f:
            f.write(b"\x89PNG\r\n\x1a\n" + header + png_chunk(b"IDAT", data) + png_chunk(b"IEND", b""))
        p = run("diff", bad, bad)
        self.assertEqual(p.returncode, 3)
        lines = p.stderr.splitlines()
        self.assertEqual(len(lines), 1, p.stderr)  # libpng printed nothing of its own
        self.assertTrue(lines[0].startswith("render3d: error: cannot read image '" + bad + "': "), lines[0])


if __name__ == "__main__":
    R3D = os.path.abspath(sys.argv.pop(1))
    unittest.main(verbosity=2)
