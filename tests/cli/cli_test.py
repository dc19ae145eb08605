#!/usr/bin/env python3
"""End-to-end tests of the render3d command line: exit codes, messages, no file left behind,
determinism of the written bytes. Run by ctest with the built binary; also runnable by hand:
    python3 tests/cli/cli_test.py build/apps/render3d/render3d
"""
import hashlib
import json
import os
import struct
import subprocess
import sys
import tempfile
import unittest

R3D = None
HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
import pngfile  # noqa: E402
from scratch import ScratchDirTest  # noqa: E402
SCENES = os.path.join(HERE, "..", "..", "reference", "scenes")
DATA = os.path.join(HERE, "..", "..", "..", "shared", "data")


def run(*args):
    return subprocess.run([R3D, *args], capture_output=True, text=True)


def png_size_and_alpha(path):
    """Width, height and the decoded RGBA rows of an 8-bit RGBA PNG."""
    data = open(path, "rb").read()
    w, h, depth, ctype = pngfile.header(data)
    assert depth == 8 and ctype == 6, "expected 8-bit RGBA"
    return w, h, [bytes(line) for line in pngfile.rows(data)[0]]


class Cli(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def out(self, name):
        return os.path.join(self.dir, name)

    def assert_nothing_written(self):
        self.assertEqual(os.listdir(self.dir), [], "a failed run left files behind")

    def test_render_mesh_from_shared_data(self):
        out = self.out("spot.png")
        p = run(os.path.join(DATA, "meshes/spot/spot_triangulated.obj"), "-o", out,
                "--imgsize", "160,120", "--background", "transparent")
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertEqual(p.stderr, "")  # no progress bar or other noise when stderr is not a terminal
        w, h, rows = png_size_and_alpha(out)
        self.assertEqual((w, h), (160, 120))
        covered = sum(r[i] > 0 for r in rows for i in range(3, len(r), 4))
        self.assertGreater(covered, 0.05 * w * h)  # the cow is in view
        self.assertLess(covered, 0.9 * w * h)

    def test_same_bytes_for_any_thread_count(self):
        digests = set()
        for threads, extra in (("1", []), ("2", []), ("3", ["--scanline"])):
            out = self.out(f"t{threads}.png")
            # Over 65536 pixels: the PNG's colour encoding runs in more than one block.
            p = run(os.path.join(SCENES, "sphere.obj"), "-o", out, "--imgsize", "400,300",
                    "--aa", "2", "--threads", threads, *extra)
            self.assertEqual(p.returncode, 0, p.stderr)
            data = open(out, "rb").read()
            digests.add(hashlib.sha256(data).hexdigest())
            # The image data in several row groups (io/png_deflate.h), each deflated on its
            # own: every group but the last ends with a sync flush's empty stored block.
            stream = b"".join(body for kind, body in pngfile.chunks(data) if kind == b"IDAT")
            self.assertGreaterEqual(stream.count(b"\x00\x00\xff\xff"), 3)
        self.assertEqual(len(digests), 1)

    def test_transparency_same_bytes_and_shows_what_is_behind(self):
        # A cube of alpha 0.4 before a red sphere, with shadows through it: any thread count,
        # scan-line mode, AA; the sphere shows through the cube; the POV-Ray export traces
        # enough levels for it.
        scene = os.path.join(SCENES, "transparent_cube_sphere.scad")
        digests = set()
        for threads, extra in (("1", []), ("2", []), ("3", ["--scanline"])):
            out = self.out(f"glass{threads}.png")
            p = run(scene, "-o", out, "--imgsize", "160,120", "--aa", "2", "--threads", threads, *extra)
            self.assertEqual(p.returncode, 0, p.stderr)
            digests.add(hashlib.sha256(open(out, "rb").read()).hexdigest())
        self.assertEqual(len(digests), 1)
        opaque = self.out("opaque.scad")
        with open(scene) as f:
            text = f.read()
        with open(opaque, "w") as f:
            f.write(text.replace("alpha = 0.4", "alpha = 1"))
        self.assertEqual(run(opaque, "-o", self.out("opaque.png"), "--imgsize", "160,120").returncode, 0)
        self.assertEqual(run(scene, "-o", self.out("glass.png"), "--imgsize", "160,120").returncode, 0)
        glass = pngfile.rows(open(self.out("glass.png"), "rb").read())[0]
        solid = pngfile.rows(open(self.out("opaque.png"), "rb").read())[0]
        # Where the sphere is behind the cube: red through the glass, blue without.
        x, y, c = 89, 54, len(glass[0]) // 160
        self.assertGreater(glass[y][c * x], glass[y][c * x + 2], "the sphere does not show through")
        self.assertLess(solid[y][c * x], solid[y][c * x + 2])
        pov = self.out("glass.pov")
        self.assertEqual(run("export", scene, "-o", pov).returncode, 0)
        text = open(pov).read()
        self.assertIn("max_trace_level 256 adc_bailout 0", text)
        self.assertIn("0.600000024> }", text)  # transmit 1 - alpha

    def test_textures_same_bytes_and_located_errors(self):
        # The globe scene (spherical and cylindrical image textures) and the checker floor: the
        # same bytes for any thread count and in scan-line mode; a missing or damaged image is
        # an error at the texture() call (exit 1), or for --texture a file error (exit 3); the
        # export names the image for POV-Ray.
        scene = os.path.join(SCENES, "textured_globe.scad")
        digests = set()
        for threads, extra in (("1", []), ("3", []), ("2", ["--scanline"])):
            out = self.out(f"globe{threads}.png")
            p = run(scene, "-o", out, "--imgsize", "160,120", "--aa", "2", "--threads", threads, *extra)
            self.assertEqual(p.returncode, 0, p.stderr)
            digests.add(hashlib.sha256(open(out, "rb").read()).hexdigest())
        self.assertEqual(len(digests), 1)
        damaged = self.out("damaged.png")
        with open(damaged, "wb") as f:
            f.write(b"\x89PNG\r\n\x1a\n" + b"x" * 64)
        for name in ("missing.png", "damaged.png"):
            bad = self.out("bad.scad")
            with open(bad, "w") as f:
                f.write(f'cube(1);\n  texture(file = "{name}") sphere(1);\n')
            p = run(bad, "-o", self.out("bad.png"))
            self.assertEqual(p.returncode, 1, p.stderr)
            self.assertIn(f"bad.scad:2:3: error: cannot read the texture '", p.stderr)
            self.assertFalse(os.path.exists(self.out("bad.png")))
        spot = os.path.join(DATA, "meshes", "spot", "spot_triangulated.obj")
        p = run(spot, "-o", self.out("spot.png"), "--texture", self.out("missing.png"))
        self.assertEqual(p.returncode, 3, p.stderr)
        self.assertIn("cannot read the texture", p.stderr)
        pov = self.out("globe.pov")
        self.assertEqual(run("export", scene, "-o", pov).returncode, 0)
        text = open(pov).read()
        self.assertIn("texture_map.png\" gamma srgb interpolate 2 map_type 1 }", text)
        self.assertIn("map_type 2", text)

    def test_texture_filters_options_and_refusals(self):
        # --texture-filter changes the look-ups (bilinear is POV-Ray's point sample, the default
        # filters the footprint), each filter gives the same bytes at any thread count and in
        # scan-line mode; bad values and a mesh without texture coordinates are refused with a
        # message, not a crash.
        spot = os.path.join(DATA, "meshes", "spot", "spot_triangulated.obj")
        tex = os.path.join(DATA, "meshes", "spot", "spot_texture.png")
        by_filter = {}
        for filt in ("anisotropic", "bilinear", "closest"):
            digests = set()
            for threads, extra in (("1", []), ("2", ["--scanline"]), ("3", [])):
                out = self.out(f"spot_{filt}{threads}.png")
                p = run(spot, "-o", out, "--imgsize", "160,120", "--texture", tex, "--texture-filter", filt,
                        "--threads", threads, *extra)
                self.assertEqual(p.returncode, 0, p.stderr)
                digests.add(hashlib.sha256(open(out, "rb").read()).hexdigest())
            self.assertEqual(len(digests), 1, filt)
            by_filter[filt] = digests.pop()
        self.assertEqual(len(set(by_filter.values())), 3)
        plain = self.out("spot_plain.png")
        self.assertEqual(run(spot, "-o", plain, "--imgsize", "160,120").returncode, 0)
        self.assertNotEqual(hashlib.sha256(open(plain, "rb").read()).hexdigest(), by_filter["anisotropic"])
        p = run(spot, "-o", self.out("x.png"), "--texture", tex, "--texture-filter", "fuzzy")
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("--texture-filter: expected anisotropic, trilinear, bilinear or closest, got 'fuzzy'", p.stderr)
        cube = self.out("cube.off")
        with open(cube, "w") as f:
            f.write("OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")
        p = run(cube, "-o", self.out("x.png"), "--texture", tex)
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("--texture: the scene has no texture coordinates", p.stderr)
        bad = self.out("filter.scad")
        with open(bad, "w") as f:
            f.write(f'cube(1);\ntexture(file = "{tex}", filter = "fuzzy") sphere(1);\n')
        p = run(bad, "-o", self.out("x.png"))
        self.assertEqual(p.returncode, 1, p.stderr)
        self.assertIn('filter.scad:2:1: error: texture(): filter must be "anisotropic", "trilinear", "bilinear" or '
                      '"closest", not "fuzzy"', p.stderr)
        pov = self.out("closest.pov")
        self.assertEqual(run("export", spot, "-o", pov, "--texture", tex, "--texture-filter", "closest").returncode, 0)
        text = open(pov).read()
        self.assertIn("uv_mapping image_map { png", text)
        self.assertNotIn("interpolate", text)

    def test_same_bytes_whatever_the_heap_layout(self):
        # CGAL's booleans order their output partly by memory address: this wheel (spokes
        # unioned into a rim) once exported in five different byte streams under these malloc
        # settings; results are now put in a geometric order (csg/cgal/exact_mesh.cpp).
        scene = self.out("wheel.scad")
        with open(scene, "w") as f:
            f.write("use <render3d/wheel.scad>\nwheel(radius = 8, spokes = 12, spoke = 0.25, $fn = 48);\n")
        digests = set()
        for tunables in ("", "glibc.malloc.mmap_threshold=4096", "glibc.malloc.mmap_threshold=16384",
                         "glibc.malloc.mmap_threshold=131072", "glibc.malloc.arena_max=4:glibc.malloc.top_pad=262144"):
            out = self.out("wheel.stl")
            env = dict(os.environ, GLIBC_TUNABLES=tunables)
            p = subprocess.run([R3D, "export", scene, "-o", out], capture_output=True, text=True, env=env)
            self.assertEqual(p.returncode, 0, p.stderr)
            digests.add(hashlib.sha256(open(out, "rb").read()).hexdigest())
        self.assertEqual(len(digests), 1)

    def test_scanline_mode_bounds_memory(self):
        # Peak memory of a child process, measured in a fresh interpreter so that nothing
        # else counts towards RUSAGE_CHILDREN.
        probe = ("import resource, subprocess, sys; subprocess.run(sys.argv[1:], check=True); "
                 "print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)")
        peaks = {}
        for mode in ("whole", "scanline"):
            out = self.out(mode + ".png")
            cmd = [sys.executable, "-c", probe, R3D, os.path.join(SCENES, "cube.off"), "-o", out,
                   "--imgsize", "4000,4000"] + (["--scanline"] if mode == "scanline" else [])
            peaks[mode] = int(subprocess.run(cmd, capture_output=True, text=True, check=True).stdout)
        self.assertEqual(open(self.out("whole.png"), "rb").read(), open(self.out("scanline.png"), "rb").read())
        # The whole frame alone is 4000 x 4000 x 4 bytes = 64 MB (a PNG's frame is rendered as
        # 8-bit RGBA); scan-line mode never holds it. ru_maxrss is in KB.
        self.assertLess(peaks["scanline"], peaks["whole"] - 50_000, peaks)

    def test_render_word_may_be_omitted(self):
        a, b = self.out("a.png"), self.out("b.png")
        self.assertEqual(run("render", os.path.join(SCENES, "cube.off"), "-o", a, "--imgsize", "64,48").returncode, 0)
        self.assertEqual(run(os.path.join(SCENES, "cube.off"), "-o", b, "--imgsize", "64,48").returncode, 0)
        self.assertEqual(open(a, "rb").read(), open(b, "rb").read())

    def test_missing_file_exit_3(self):
        p = run(self.out("nope.stl"), "-o", self.out("x.png"))
        self.assertEqual(p.returncode, 3)
        self.assertIn("nope.stl", p.stderr)
        self.assertIn("error", p.stderr)
        self.assert_nothing_written()

    def test_unreadable_mesh_exit_3(self):
        bad = os.path.join(self.dir, "bad.off")
        open(bad, "w").write("this is not an OFF file\n")
        out = self.out("x.png")
        p = run(bad, "-o", out)
        self.assertEqual(p.returncode, 3, p.stderr)
        self.assertIn("bad.off", p.stderr)
        self.assertFalse(os.path.exists(out))
        self.assertEqual(os.listdir(self.dir), ["bad.off"])

    def test_mesh_without_faces_exit_1(self):
        empty = os.path.join(self.dir, "empty.off")
        open(empty, "w").write("OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n")
        p = run(empty, "-o", self.out("x.png"))
        self.assertEqual(p.returncode, 1, p.stderr)
        self.assertIn("no faces", p.stderr)
        self.assertEqual(os.listdir(self.dir), ["empty.off"])

    def test_bad_options_exit_2(self):
        cube = os.path.join(SCENES, "cube.off")
        for args in (["--imgsize", "0,10"], ["--imgsize", "abc"], ["--shading", "toon"],
                     ["--view", "sideways"], ["--camera", "1,2,3"], ["--projection", "fisheye"],
                     ["--aa", "0"], ["--background", "notacolour"], ["--aov", "bogus=x.exr"],
                     ["--color", "2,0,0"], ["--light", "0,0,0"], ["--no-such-option"]):
            with self.subTest(args=args):
                p = run(cube, "-o", self.out("x.png"), *args)
                self.assertEqual(p.returncode, 2, p.stderr)
                self.assertIn("error", p.stderr)
                self.assert_nothing_written()

    def test_unwritable_output(self):
        p = run(os.path.join(SCENES, "cube.off"), "-o", os.path.join(self.dir, "no/such/dir/x.png"))
        self.assertEqual(p.returncode, 3, p.stderr)
        self.assert_nothing_written()
        p = run(os.path.join(SCENES, "cube.off"), "-o", self.out("x.bmpx"))
        self.assertEqual(p.returncode, 2, p.stderr)
        self.assert_nothing_written()

    def test_png_has_no_timestamp(self):
        out = self.out("x.png")
        run(os.path.join(SCENES, "cube.off"), "-o", out, "--imgsize", "32,32")
        data = open(out, "rb").read()
        self.assertNotIn(b"tIME", data)
        self.assertNotIn(b"DateTime", data)

    def test_tiff_and_exr_have_no_timestamp(self):
        # OpenImageIO stamps the time of writing into both unless told not to: the same image
        # must give the same bytes (TIFF's DateTime tag is "YYYY:MM:DD hh:mm:ss").
        import re
        for ext in ("tif", "exr"):
            out = self.out("x." + ext)
            p = run(os.path.join(SCENES, "cube.off"), "-o", out, "--imgsize", "32,32")
            self.assertEqual(p.returncode, 0, p.stderr)
            data = open(out, "rb").read()
            self.assertNotIn(b"DateTime", data, ext)
            self.assertIsNone(re.search(rb"\d{4}:\d\d:\d\d \d\d:\d\d:\d\d", data), ext)

    def test_aovs_and_export(self):
        cube = os.path.join(SCENES, "cube.off")
        d, i, n = self.out("d.exr"), self.out("id.png"), self.out("n.exr")
        p = run(cube, "-o", self.out("c.png"), "--imgsize", "64,48", "--aov", f"depth={d},id={i},normal={n}")
        self.assertEqual(p.returncode, 0, p.stderr)
        for f in (d, i, n):
            self.assertTrue(os.path.getsize(f) > 0)
        # Asking for AOVs changes no colour: the same PNG bytes as without them (a smooth
        # sphere's AOV rows took another shading path, 1 pixel in 300,000 one code apart).
        scene = self.out("ball.scad")
        with open(scene, "w") as f:
            f.write("$fn = 96; sphere(1); translate([1.5, 0, 0]) cube(1);\n")
        for aa in ("1", "3"):
            plain, with_aovs = self.out(f"plain{aa}.png"), self.out(f"aovs{aa}.png")
            self.assertEqual(run(scene, "-o", plain, "--imgsize", "640,480", "--aa", aa).returncode, 0)
            p = run(scene, "-o", with_aovs, "--imgsize", "640,480", "--aa", aa, "--aov", f"depth={d},normal={n}")
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertEqual(open(plain, "rb").read(), open(with_aovs, "rb").read(), f"--aa {aa}")
        pov = self.out("c.pov")
        self.assertEqual(run("export", cube, "-o", pov).returncode, 0)
        text = open(pov).read()
        self.assertIn("mesh2", text)
        self.assertIn("face_indices { 12", text)
        stl = self.out("c.stl")
        self.assertEqual(run("export", cube, "-o", stl).returncode, 0)
        self.assertEqual(os.path.getsize(stl), 84 + 12 * 50)  # binary STL of 12 triangles

    def test_touching_solids_export_clean(self):
        # Solids touching at a corner or along an edge inside a face: the first crashed render3d
        # on the Nef path (found by fuzz_csg), the others warned of intersecting triangles.
        # Each must now export with --werror (no warning) and the right volume.
        notch = ("polyhedron([[0, 1, 1], [1, 0.5, 0.5], [1, 1.5, 0.5], [1, 1, 1.5]], "
                 "[[0, 1, 2], [0, 2, 3], [0, 3, 1], [1, 3, 2]])")
        scenes = {
            # A cavity's apex on the face x = 0 of a solid already non-manifold (two boxes
            # sharing an edge), so the exact boolean takes the Nef path.
            "notch": (f"difference() {{ union() {{ cube(2); translate([2, 2, 0]) cube(1); }} {notch}; }}\n",
                      8 + 1 - 1 / 6),
            "apex": ("cube([2, 2, 1]); polyhedron([[1, 1, 1], [0, 0, 2], [1, 2, 2], [2, 0, 2]], "
                     "[[0, 2, 1], [0, 3, 2], [0, 1, 3], [1, 2, 3]]);\n", 4 + 2 / 3),
            "wedge": ("cube([2, 2, 1]); hull() polyhedron([[0.5, 1, 1], [1.5, 1, 1], [0.5, 0.5, 2], "
                      "[0.5, 1.5, 2], [1.5, 0.5, 2], [1.5, 1.5, 2]], [[0, 1, 2]]);\n", 4.5),
        }
        for name, (source, volume) in scenes.items():
            with self.subTest(scene=name):
                path, stl = self.out(name + ".scad"), self.out(name + ".stl")
                with open(path, "w") as f:
                    f.write(source)
                p = run("export", path, "-o", stl, "--werror")
                self.assertEqual((p.returncode, p.stderr), (0, ""))
                data = open(stl, "rb").read()
                count = struct.unpack("<I", data[80:84])[0]
                total = 0.0
                for t in range(count):
                    v = struct.unpack("<9f", data[84 + 50 * t + 12:84 + 50 * t + 48])
                    a, b, c = v[0:3], v[3:6], v[6:9]
                    total += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                              a[2] * (b[0] * c[1] - b[1] * c[0])) / 6
                self.assertAlmostEqual(total, volume, places=5)

    def test_rotated_cubes_export_clean(self):
        # The old design's own CSG example warned "rounding the exact result to double precision
        # left 54 intersecting or degenerate triangles": its rotated cube's edges pass within an
        # ulp of the other's, and the slivers between them must collapse cleanly when rounded.
        # Each boolean exports with --werror, every edge once each way, and the volumes agree:
        # difference + intersection = the cube, union = two cubes - intersection.
        volume = {}
        for op in ("difference", "intersection", "union"):
            with self.subTest(op=op):
                # OFF keeps the doubles (OBJ and STL are written in single precision).
                path, off = self.out(op + ".scad"), self.out(op + ".off")
                with open(path, "w") as f:
                    f.write(f"{op}() {{ cube(4, center = true); rotate([30, 30, 0]) cube(4, center = true); }}\n")
                p = run("export", path, "-o", off, "--werror")
                self.assertEqual((p.returncode, p.stderr), (0, ""))
                words = open(off).read().split()
                nv, nf = int(words[1]), int(words[2])
                points = [tuple(float(x) for x in words[4 + 3 * i:7 + 3 * i]) for i in range(nv)]
                at = 4 + 3 * nv
                faces = [[points[int(x)] for x in words[at + 4 * i + 1:at + 4 * i + 4]] for i in range(nf)]
                edges = {}
                total = 0.0
                for a, b, c in faces:
                    self.assertTrue(a != b and b != c and a != c)
                    for e in ((a, b), (b, c), (c, a)):
                        edges[e] = edges.get(e, 0) + 1
                    total += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                              a[2] * (b[0] * c[1] - b[1] * c[0])) / 6
                self.assertTrue(all(n == 1 and edges.get((e[1], e[0])) == 1 for e, n in edges.items()))
                volume[op] = total
        self.assertAlmostEqual(volume["difference"] + volume["intersection"], 64, places=9)
        self.assertAlmostEqual(volume["union"] + volume["intersection"], 128, places=9)

    def test_many_part_booleans_same_bytes_any_threads(self):
        # A plate loses its 36 holes in one boolean and a grid of touching cubes is united by a
        # tree of booleans over their boxes, halves in parallel (csg/evaluate.cpp): the OFF
        # must be the same bytes at 1 and 2 threads, closed (every edge once each way) and of
        # the expected volume. A self-crossing polyhedron() among them is still refused.
        import math
        hole = 16 * math.sin(2 * math.pi / 16) / 2  # area of a $fn = 16 circle of radius 1
        cases = {
            "plate": ("difference() { cube([24, 24, 2]); for (i = [0:5], j = [0:5]) "
                      "translate([2 + 4 * i, 2 + 4 * j, -1]) cylinder(r = 1, h = 4, $fn = 16); }",
                      24 * 24 * 2 - 36 * hole * 2),
            "cubes": ("union() for (i = [0:5], j = [0:5], k = [0:2]) translate([i, j, k]) cube(1);", 108.0),
        }
        for name, (src, volume) in cases.items():
            with self.subTest(case=name):
                path = self.out(name + ".scad")
                open(path, "w").write(src + "\n")
                outs = []
                for threads in ("1", "2"):
                    off = self.out(f"{name}.{threads}.off")
                    p = run("export", path, "-o", off, "--werror", "--threads", threads)
                    self.assertEqual((p.returncode, p.stderr), (0, ""))
                    outs.append(open(off, "rb").read())
                self.assertEqual(outs[0], outs[1])
                words = outs[0].decode().split()
                nv, nf = int(words[1]), int(words[2])
                points = [tuple(float(x) for x in words[4 + 3 * i:7 + 3 * i]) for i in range(nv)]
                at = 4 + 3 * nv
                edges, total = {}, 0.0
                for i in range(nf):
                    a, b, c = (points[int(x)] for x in words[at + 4 * i + 1:at + 4 * i + 4])
                    for e in ((a, b), (b, c), (c, a)):
                        edges[e] = edges.get(e, 0) + 1
                    total += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                              a[2] * (b[0] * c[1] - b[1] * c[0])) / 6
                self.assertTrue(all(n == 1 and edges.get((e[1], e[0])) == 1 for e, n in edges.items()))
                self.assertAlmostEqual(total, volume, places=9)
        bad = self.out("bad.scad")
        open(bad, "w").write("union() { cube(3);\n  polyhedron(points = [[0,0,0],[2,0,0],[0,2,0],[0,0,2],"
                             "[0.5,0.5,0.5],[2.5,0.5,0.5],[0.5,2.5,0.5],[0.5,0.5,2.5]], faces = [[0,1,2],[0,3,1],"
                             "[0,2,3],[1,3,2],[4,5,6],[4,7,5],[4,6,7],[5,7,6]]); }\n")
        p = run("export", bad, "-o", self.out("bad.off"))
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("bad.scad:2:", p.stderr)
        self.assertIn("intersects itself", p.stderr)

    def test_2d_export_dxf_and_svg(self):
        scad = self.out("ring.scad")
        open(scad, "w").write("difference() { square(10, center=true); square(4, center=true); }\n")
        dxf, svg = self.out("ring.dxf"), self.out("ring.svg")
        self.assertEqual(run("export", scad, "-o", dxf).returncode, 0)
        self.assertEqual(run("export", scad, "-o", svg).returncode, 0)
        # Four edges for each of the two outlines, and their signed area is 100 - 16.
        pairs = open(dxf).read().split("\n")
        nums = {c: [] for c in (" 10", " 20", " 11", " 21")}
        for code, val in zip(pairs[::2], pairs[1::2]):
            if code in nums:
                nums[code].append(float(val))
        self.assertEqual(len(nums[" 10"]), 8)
        area = sum(x0 * y1 - x1 * y0 for x0, y0, x1, y1 in zip(nums[" 10"], nums[" 20"], nums[" 11"], nums[" 21"])) / 2
        self.assertAlmostEqual(area, 84.0, places=9)
        self.assertIn('viewBox="-5 -5 10 10"', open(svg).read())
        # A 2D top level is no solid, and a solid has no 2D export: exit 1, nothing written.
        os.remove(dxf), os.remove(svg)
        p = run("export", scad, "-o", self.out("ring.stl"))
        self.assertEqual(p.returncode, 1)
        self.assertIn("2D", p.stderr)
        open(scad, "w").write("cube(1);\n")
        p = run("export", scad, "-o", dxf)
        self.assertEqual(p.returncode, 1)
        self.assertIn("not 2D", p.stderr)
        self.assertEqual(os.listdir(self.dir), ["ring.scad"])

    def test_standard_library_without_flags(self):
        # use <render3d/NAME.scad> finds the library next to the build (or the install), with
        # no option and no OPENSCADPATH; an OPENSCADPATH folder comes first, as in OpenSCAD.
        scene = self.out("uses_library.scad")
        with open(scene, "w") as f:
            f.write("use <render3d/gear.scad>\nuse <render3d/house.scad>\ngear(teeth = 8);\nhouse();\n")
        env = {k: v for k, v in os.environ.items() if k != "OPENSCADPATH"}
        p = subprocess.run([R3D, "export", scene, "-o", self.out("g.stl")], capture_output=True, text=True, env=env)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertGreater(os.path.getsize(self.out("g.stl")), 84 + 50 * 100)
        own = os.path.join(self.tmp.name, "own", "render3d")
        os.makedirs(own)
        with open(os.path.join(own, "gear.scad"), "w") as f:
            f.write("module gear(teeth) cube(1);\n")
        with open(os.path.join(own, "house.scad"), "w") as f:
            f.write("module house() translate([5, 0, 0]) cube(1);\n")
        p = subprocess.run([R3D, "export", scene, "-o", self.out("own.stl")], capture_output=True, text=True,
                           env=dict(env, OPENSCADPATH=os.path.dirname(own)))
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertEqual(os.path.getsize(self.out("own.stl")), 84 + 50 * 24)  # two unit cubes
        missing = self.out("missing.scad")
        with open(missing, "w") as f:
            f.write("use <render3d/no_such_macro.scad>\ncube(1);\n")
        p = subprocess.run([R3D, "export", missing, "-o", self.out("m.stl")], capture_output=True, text=True, env=env)
        self.assertEqual(p.returncode, 3, p.stderr)
        self.assertIn("missing.scad:1:1", p.stderr)
        self.assertIn("cannot find 'render3d/no_such_macro.scad'", p.stderr)

    def test_diff_exit_codes(self):
        a, b = self.out("a.png"), self.out("b.png")
        cube = os.path.join(SCENES, "cube.off")
        run(cube, "-o", a, "--imgsize", "64,48")
        run(cube, "-o", b, "--imgsize", "64,48", "--color", "1,0,0")
        self.assertEqual(run("diff", a, a).returncode, 0)
        p = run("diff", a, b, "--json")
        self.assertEqual(p.returncode, 1)
        self.assertIn('"pass": false', p.stdout)
        self.assertEqual(run("diff", a, self.out("missing.png")).returncode, 3)


class DiagnosticsOutput(ScratchDirTest):
    """--diagnostics text|json and --werror (SPEC section 3, docs/testing.md)."""

    def json_lines(self, stderr):
        """Every stderr line that is not echo output is one JSON object."""
        return [json.loads(line) for line in stderr.splitlines() if not line.startswith("ECHO:")]

    def test_parse_error_json(self):
        path = self.scene("p.scad", "cube(1);\nsphere(2\n")
        out = os.path.join(self.dir, "x.png")
        p = run(path, "-o", out, "--diagnostics", "json")
        self.assertEqual(p.returncode, 1, p.stderr)
        [d] = self.json_lines(p.stderr)
        self.assertEqual(list(d), ["file", "line", "column", "severity", "message", "notes"])
        self.assertEqual((d["file"], d["line"], d["column"], d["severity"], d["notes"]), (path, 3, 1, "error", []))
        self.assertIn("expected ')'", d["message"])
        self.assertFalse(os.path.exists(out))

    def test_eval_error_json_with_notes(self):
        path = self.scene("e.scad", "module inner() { arch(); }\nmodule outer() inner();\nouter();\n")
        p = run(path, "-o", os.path.join(self.dir, "x.png"), "--diagnostics", "json")
        self.assertEqual(p.returncode, 1, p.stderr)
        [d] = self.json_lines(p.stderr)
        self.assertEqual((d["file"], d["line"], d["column"], d["severity"]), (path, 1, 18, "error"))
        self.assertEqual(d["message"], "unknown module 'arch'")
        self.assertEqual(d["notes"], [
            {"file": path, "line": 2, "column": 16, "message": "in module 'inner' instantiated"},
            {"file": path, "line": 3, "column": 1, "message": "in module 'outer' instantiated"}])
        # The default text form says the same in compiler style.
        p = run(path, "-o", os.path.join(self.dir, "x.png"))
        self.assertEqual(p.stderr.splitlines(), [
            f"{path}:1:18: error: unknown module 'arch'",
            f"note: in module 'inner' instantiated at {path}:2:16",
            f"note: in module 'outer' instantiated at {path}:3:1"])

    def test_warning_json_and_echo(self):
        path = self.scene("w.scad", "echo(1);\ncube(1, foo=2);\n")
        out = os.path.join(self.dir, "x.png")
        p = run(path, "-o", out, "--imgsize", "32,24", "--diagnostics", "json")
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertIn("ECHO: 1", p.stderr.splitlines())
        [d] = self.json_lines(p.stderr)
        self.assertEqual(d, {"file": path, "line": 2, "column": 9, "severity": "warning",
                             "message": "cube() has no parameter 'foo'", "notes": []})
        self.assertTrue(os.path.exists(out))

    def test_mesh_warning_json(self):
        # A degenerate face (a repeated vertex) is dropped with a warning on the file.
        path = self.scene("d.off", "OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 0 1\n")
        p = run("export", path, "-o", os.path.join(self.dir, "d.stl"), "--diagnostics", "json")
        self.assertEqual(p.returncode, 0, p.stderr)
        [d] = self.json_lines(p.stderr)
        self.assertEqual((d["file"], d["line"], d["column"], d["severity"]), (path, 0, 0, "warning"))
        self.assertIn("dropped", d["message"])

    def test_werror_fails_and_writes_nothing(self):
        path = self.scene("w.scad", "cube(1, foo=2);\n")
        for command, out in (("render", "x.png"), ("export", "x.stl")):
            for form in ("text", "json"):
                with self.subTest(command=command, form=form):
                    out_path = os.path.join(self.dir, out)
                    p = run(command, path, "-o", out_path, "--werror", "--diagnostics", form)
                    self.assertEqual(p.returncode, 1, p.stderr)
                    self.assertEqual(sorted(os.listdir(self.dir)), ["w.scad"])
                    if form == "text":
                        self.assertEqual(p.stderr.splitlines(), [
                            f"{path}:1:9: error: cube() has no parameter 'foo' [--werror]",
                            "render3d: error: 1 warning treated as an error (--werror)"])
                    else:
                        first, last = self.json_lines(p.stderr)
                        self.assertEqual((first["severity"], first["line"], first["column"]), ("error", 1, 9))
                        self.assertEqual((last["file"], last["severity"]), (None, "error"))
        # Without warnings --werror changes nothing.
        ok = self.scene("ok.scad", "cube(1);\n")
        p = run(ok, "-o", os.path.join(self.dir, "ok.png"), "--imgsize", "32,24", "--werror")
        self.assertEqual((p.returncode, p.stderr), (0, ""))

    def test_empty_top_level(self):
        # As OpenSCAD (SPEC section 6): a warning; export writes nothing and exits 1, render
        # writes the empty image.
        path = self.scene("empty.scad", "x = 1;\nif (false) cube(1);\n")
        warning = f"{path}: warning: Current top level object is empty"
        for ext in ("stl", "off", "pov", "dxf"):
            with self.subTest(ext=ext):
                p = run("export", path, "-o", os.path.join(self.dir, "e." + ext))
                self.assertEqual(p.returncode, 1, p.stderr)
                self.assertEqual(p.stderr.splitlines()[0], warning)
                self.assertIn("nothing to export", p.stderr)
                self.assertEqual(sorted(os.listdir(self.dir)), ["empty.scad"])
        out = os.path.join(self.dir, "e.png")
        p = run(path, "-o", out, "--imgsize", "32,24")
        self.assertEqual((p.returncode, p.stderr.splitlines()), (0, [warning]))
        self.assertEqual(png_size_and_alpha(out)[:2], (32, 24))

    def test_echo_export(self):
        # `-o x.echo` as OpenSCAD's echo export: the ECHO lines in the file, the language only
        # (no geometry, so no empty-top-level warning and no CSG).
        path = self.scene("e.scad", "echo(1, \"a\");\nfor (i = [0:1]) echo(i = i);\n")
        out = os.path.join(self.dir, "e.echo")
        p = run("export", path, "-o", out)
        self.assertEqual((p.returncode, p.stderr), (0, ""))
        with open(out) as f:
            self.assertEqual(f.read(), 'ECHO: 1, "a"\nECHO: i = 0\nECHO: i = 1\n')
        # A failed assert fails the export and leaves no file.
        bad = self.scene("bad.scad", "echo(1);\nassert(false);\n")
        p = run("export", bad, "-o", os.path.join(self.dir, "bad.echo"))
        self.assertEqual(p.returncode, 1, p.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.dir, "bad.echo")))

    def test_bad_diagnostics_value_exit_2(self):
        p = run(os.path.join(SCENES, "cube.off"), "-o", os.path.join(self.dir, "x.png"), "--diagnostics", "xml")
        self.assertEqual(p.returncode, 2, p.stderr)
        self.assertEqual(os.listdir(self.dir), [])


if __name__ == "__main__":
    R3D = os.path.abspath(sys.argv.pop(1))
    unittest.main(verbosity=2)
