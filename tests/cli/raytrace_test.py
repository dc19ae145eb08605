#!/usr/bin/env python3
"""The CLI's ray tracer (--renderer raytrace): the same bytes at any thread count and in
scan-line mode, Embree loaded only when asked for, and bad input refused with a located error
and nothing written.
    raytrace_test.py RENDER3D"""
import hashlib
import os
import subprocess
import sys
import unittest

from scratch import ScratchDirTest

R3D = None
HERE = os.path.dirname(os.path.abspath(__file__))
SCENES = os.path.join(HERE, "..", "..", "reference", "scenes")
DATA = os.path.join(HERE, "..", "..", "..", "shared", "data")


def run(*args, env=None):
    if "raytrace" in args and "ASAN_OPTIONS" in os.environ:
        # LeakSanitizer's exit-time scan crashes on Embree's TBB worker threads ("Tracer caught
        # signal 11"; TBB is not instrumented): the ray tracer's runs keep ASan and UBSan, not
        # the leak check.
        env = dict(env or os.environ)
        env["ASAN_OPTIONS"] = env["ASAN_OPTIONS"] + ":detect_leaks=0"
    return subprocess.run([R3D, *args], capture_output=True, text=True, env=env)


class RayTrace(ScratchDirTest):
    def digest(self, path):
        with open(path, "rb") as f:
            return hashlib.sha256(f.read()).hexdigest()

    def test_same_bytes_for_any_thread_count(self):
        # Reflection, refraction, an area light and ambient occlusion in one scene.
        glass = os.path.join(SCENES, "glass_ball.scad")
        with open(os.path.join(SCENES, "soft_shadow_teapot.scad")) as f:
            teapot = f.read()
        soft = self.scene("soft.scad", teapot + "material(reflect = 0.5) translate([2, 1, 0.5]) sphere(0.5, $fn = 24);\n")
        for src in (glass, soft):
            digests = set()
            for extra in (["--threads", "1"], ["--threads", "2"], ["--threads", "5"], ["--threads", "3", "--scanline"]):
                out = os.path.join(self.dir, "x.png")
                p = run(src, "-o", out, "--imgsize", "96,72", "--renderer", "raytrace", "--ao", "4", *extra)
                self.assertEqual(p.returncode, 0, p.stderr)
                digests.add(self.digest(out))
            self.assertEqual(len(digests), 1, f"{src}: the bytes depend on the threads or scan-line mode")

    def test_large_mesh_same_bytes_for_any_thread_count(self):
        # The BVH comes from Embree's Morton builder, run on the render's threads (a large mesh
        # keeps them all busy): the bytes must not change with them.
        big = self.scene("big.scad", "sphere(1, $fn = 300);\ntranslate([0, 0, -1]) cube([4, 4, 0.1], center = true);\n"
                                     "light(direction = [1, -1, 2]);\n")
        digests = set()
        for threads in ("1", "2", "3"):
            out = os.path.join(self.dir, "big.png")
            p = run(big, "-o", out, "--imgsize", "96,72", "--renderer", "raytrace", "--threads", threads)
            self.assertEqual(p.returncode, 0, p.stderr)
            digests.add(self.digest(out))
        self.assertEqual(len(digests), 1)

    def test_textures_same_bytes_for_any_thread_count(self):
        # Image textures on uv (Spot) and spherical / cylindrical mappings (the globe), each
        # seen in a mirror too, so the ray differentials go through reflection; the checker.
        spot = os.path.join(DATA, "meshes", "spot", "spot_triangulated.obj")
        tex = os.path.join(DATA, "meshes", "spot", "spot_texture.png")
        with open(os.path.join(SCENES, "textured_globe.scad")) as f:
            globe = f.read().replace('"texture_map.png"', '"' + os.path.join(SCENES, "texture_map.png") + '"')
        mirrored = self.scene("mirrored.scad", globe + "material(reflect = 0.6) translate([0, 3, 1]) cube([6, 0.2, 3], center = true);\n")
        cases = [(spot, ["--texture", tex]), (spot, ["--texture", tex, "--texture-filter", "trilinear"]),
                 (mirrored, []), (os.path.join(SCENES, "textured_planar.scad"), [])]
        for src, args in cases:
            digests = set()
            for extra in (["--threads", "1"], ["--threads", "2"], ["--threads", "3", "--scanline"]):
                out = os.path.join(self.dir, "x.png")
                p = run(src, "-o", out, "--imgsize", "96,72", "--renderer", "raytrace", *args, *extra)
                self.assertEqual(p.returncode, 0, p.stderr)
                digests.add(self.digest(out))
            self.assertEqual(len(digests), 1, f"{src} {args}: the bytes depend on the threads or scan-line mode")
        plain, textured = os.path.join(self.dir, "plain.png"), os.path.join(self.dir, "textured.png")
        self.assertEqual(run(spot, "-o", plain, "--imgsize", "96,72", "--renderer", "raytrace").returncode, 0)
        self.assertEqual(run(spot, "-o", textured, "--imgsize", "96,72", "--renderer", "raytrace", "--texture", tex)
                         .returncode, 0)
        self.assertNotEqual(self.digest(plain), self.digest(textured))

    def test_raytrace_differs_from_raster_where_it_should(self):
        # The mirror ball reflects the floor only when ray traced.
        src = os.path.join(SCENES, "mirror_ball.scad")
        a, b = os.path.join(self.dir, "a.png"), os.path.join(self.dir, "b.png")
        self.assertEqual(run(src, "-o", a, "--imgsize", "96,72").returncode, 0)
        self.assertEqual(run(src, "-o", b, "--imgsize", "96,72", "--renderer", "raytrace").returncode, 0)
        self.assertNotEqual(self.digest(a), self.digest(b))

    def test_embree_loads_only_for_the_ray_tracer(self):
        src = os.path.join(SCENES, "shadow_ball.scad")
        env = dict(os.environ, LD_DEBUG="files")
        out = os.path.join(self.dir, "x.png")
        raster = run(src, "-o", out, "--imgsize", "32,24", env=env)
        traced = run(src, "-o", out, "--imgsize", "32,24", "--renderer", "raytrace", env=env)
        self.assertEqual((raster.returncode, traced.returncode), (0, 0), raster.stderr[-500:] + traced.stderr[-500:])
        self.assertNotIn("libembree3", raster.stderr)
        self.assertIn("libembree3", traced.stderr)

    def test_bad_scene_values_are_located_errors(self):
        cases = [
            ("material(ior = 0) cube(1);\n", "1:1", "ior must be a positive number"),
            ("cube(1);\n  material(reflect = 2) cube(1);\n", "2:3", "reflect must be between 0 and 1"),
            ("cube(1);\nlight(position = [1, 2, 3], samples = 1000000);\n", "2:1", "samples must be a whole number"),
            ("cube(1);\nlight(position = [1, 2, 3], samples = 2.5);\n", "2:1", "samples must be a whole number"),
            ("cube(1);\nlight(direction = [1, 2, 3], size = 2);\n", "2:1", "needs position="),
            ("cube(1);\nlight(position = [1, 2, 3], size = -1);\n", "2:1", "size must be a number >= 0"),
        ]
        for text, where, message in cases:
            path = self.scene("bad.scad", text)
            out = os.path.join(self.dir, "bad.png")
            p = run(path, "-o", out, "--renderer", "raytrace")
            self.assertEqual(p.returncode, 1, text + p.stderr)
            self.assertIn(f"bad.scad:{where}: error:", p.stderr)
            self.assertIn(message, p.stderr)
            self.assertFalse(os.path.exists(out))

    def test_bad_options_exit_2(self):
        src = os.path.join(SCENES, "cube.off")
        out = os.path.join(self.dir, "x.png")
        for args in (["--renderer", "pathtrace"], ["--max-depth", "1000"], ["--max-depth", "-1"],
                     ["--ao", "100000000"], ["--ao-distance", "-3"]):
            p = run(src, "-o", out, *(args if args[0] == "--renderer" else ["--renderer", "raytrace"] + args))
            self.assertEqual(p.returncode, 2, f"{args}: {p.stderr}")
            self.assertFalse(os.path.exists(out))

    def test_export_writes_povray_ray_features(self):
        def export(name, *args):
            out = os.path.join(self.dir, name + ".pov")
            p = run("export", os.path.join(SCENES, name + ".scad"), "-o", out, *args)
            self.assertEqual(p.returncode, 0, p.stderr)
            with open(out) as f:
                return f.read()
        glass = export("glass_ball", "--max-depth", "5")
        self.assertIn("max_trace_level 6", glass)  # the depth bound + the camera ray
        self.assertIn("interior { ior 1.5 }", glass)
        self.assertIn("reflection { 0, 1 fresnel on } conserve_energy", glass)
        self.assertIn("inside_vector", glass)
        self.assertIn("reflection { 0.8", export("mirror_ball"))
        soft = export("soft_shadow_teapot")
        self.assertIn("area_light", soft)
        self.assertIn(", 9, 9 adaptive", soft)
        self.assertIn("max_trace_level 1 ", soft)  # nothing reflects: one ray per pixel

    def test_line_drawings_need_the_rasterizer(self):
        p = run(os.path.join(SCENES, "cube.off"), "-o", os.path.join(self.dir, "x.png"), "--renderer", "raytrace",
                "--shading", "wireframe")
        self.assertEqual(p.returncode, 2, p.stderr)
        self.assertIn("--renderer raster", p.stderr)


if __name__ == "__main__":
    R3D = os.path.abspath(sys.argv.pop(1))
    unittest.main(verbosity=2)
