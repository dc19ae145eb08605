#!/usr/bin/env python3
"""End-to-end tests of `render3d views` (three-view drawings): the SVG parses and holds the
expected lines per view, first and third angle swap the views, PNG output, determinism, exit
codes and no file left behind. Run by ctest; by hand:
    python3 tests/cli/views_test.py build/apps/render3d/render3d
"""
import os
import struct
import subprocess
import sys
import unittest
import xml.etree.ElementTree as ET

from scratch import ScratchDirTest

R3D = None
SVG = "{http://www.w3.org/2000/svg}"
BRACKET = """$fn = 48;
difference() {
  union() { cube([40, 30, 8]); cube([8, 30, 35]); }
  translate([25, 15, -1]) cylinder(h = 10, r = 6);
  translate([-1, 10, 18]) cube([10, 10, 10]);
}
"""


def run(*args):
    return subprocess.run([R3D, *args], capture_output=True, text=True)


def read_bytes(path):
    with open(path, "rb") as f:
        return f.read()


def views_of(path):
    """{view id: {"visible"|"hidden": [(x1, y1, x2, y2)]}} and the root, from an SVG file."""
    root = ET.parse(path).getroot()
    out = {}
    for g in root.findall(SVG + "g"):
        if g.get("id") in ("front", "top", "right", "iso"):
            out[g.get("id")] = {
                sub.get("class"): [tuple(float(l.get(k)) for k in ("x1", "y1", "x2", "y2")) for l in sub.findall(SVG + "line")]
                for sub in g.findall(SVG + "g")}
    return out, root


def box(lines):
    xs = [v for l in lines for v in (l[0], l[2])]
    ys = [v for l in lines for v in (l[1], l[3])]
    return min(xs), min(ys), max(xs), max(ys)


class Views(ScratchDirTest):
    def test_cube_has_four_visible_lines_per_view(self):
        scene = self.scene("cube.scad", "cube(10);")
        out = os.path.join(self.dir, "cube.svg")
        p = run("views", scene, "-o", out)
        self.assertEqual(p.returncode, 0, p.stderr)
        views, root = views_of(out)
        self.assertEqual(sorted(views), ["front", "right", "top"])
        for name, kinds in views.items():
            self.assertEqual(len(kinds.get("visible", [])), 4, name)
            self.assertEqual(len(kinds.get("hidden", [])), 0, name)
        # Every other <line> of the file is in the projection symbol: a cone's four sides, two
        # centre lines, beside its end view's two circles (no dimensions asked for).
        self.assertEqual(len(list(root.iter(SVG + "line"))), 12 + 6)
        symbol = [g for g in root.iter(SVG + "g") if g.get("id") == "projection-symbol"]
        self.assertEqual(len(symbol), 1)
        self.assertEqual(len(symbol[0].findall(SVG + "line")), 6)
        self.assertEqual(len(symbol[0].findall(SVG + "circle")), 2)
        self.assertTrue(root.get("width").endswith("mm"))

    def test_bracket_hidden_lines_dashed_and_angles_swap(self):
        scene = self.scene("bracket.scad", BRACKET)
        third, first = os.path.join(self.dir, "third.svg"), os.path.join(self.dir, "first.svg")
        self.assertEqual(run("views", scene, "-o", third).returncode, 0)
        p = run("views", scene, "-o", first, "--angle", "first")
        self.assertEqual(p.returncode, 0, p.stderr)
        for path in (third, first):
            views, root = views_of(path)
            counts = {n: (len(k.get("visible", [])), len(k.get("hidden", []))) for n, k in views.items()}
            self.assertEqual(counts, {"front": (6, 4), "right": (9, 2), "top": (53, 2)})
            for g in root.iter(SVG + "g"):
                if g.get("class") == "hidden":
                    self.assertEqual(g.get("stroke-dasharray"), "3 1.5")
                    self.assertEqual(g.get("stroke-width"), "0.25")
                if g.get("class") == "visible":
                    self.assertIsNone(g.get("stroke-dasharray"))
                    self.assertEqual(g.get("stroke-width"), "0.5")
        t, _ = views_of(third)
        f, _ = views_of(first)
        box_of = lambda v, n: box(v[n]["visible"])
        # Third angle (y down on the sheet): top above front, right view to the right.
        self.assertLess(box_of(t, "top")[3], box_of(t, "front")[1])
        self.assertGreater(box_of(t, "right")[0], box_of(t, "front")[2])
        # First angle: top below front, right view to the left.
        self.assertGreater(box_of(f, "top")[1], box_of(f, "front")[3])
        self.assertLess(box_of(f, "right")[2], box_of(f, "front")[0])
        # Front and top share x; front and right share z (the sheet's y).
        for v in (t, f):
            self.assertAlmostEqual(box_of(v, "front")[0], box_of(v, "top")[0], places=6)
            self.assertAlmostEqual(box_of(v, "front")[2], box_of(v, "top")[2], places=6)
            self.assertAlmostEqual(box_of(v, "front")[1], box_of(v, "right")[1], places=6)
            self.assertAlmostEqual(box_of(v, "front")[3], box_of(v, "right")[3], places=6)

    def test_iso_dimensions_scale_and_determinism(self):
        scene = self.scene("bracket.scad", BRACKET)
        a, b = os.path.join(self.dir, "a.svg"), os.path.join(self.dir, "b.svg")
        for out in (a, b):
            p = run("views", scene, "-o", out, "--iso", "--dimensions", "--scale", "1:2")
            self.assertEqual(p.returncode, 0, p.stderr)
        self.assertEqual(read_bytes(a), read_bytes(b))
        views, root = views_of(a)
        self.assertIn("iso", views)
        self.assertEqual(len(views["iso"].get("hidden", [])), 0)
        x0, _, x1, _ = box(views["front"]["visible"])
        self.assertAlmostEqual(x1 - x0, 20.0, places=6)  # 40 mm at 1:2
        texts = [t.text for t in root.iter(SVG + "text")]
        for want in ("40", "30", "35", "FRONT", "TOP", "RIGHT", "ISOMETRIC"):
            self.assertIn(want, texts)
        self.assertIn("THIRD ANGLE PROJECTION   SCALE 1:2", texts)

    def test_png_is_written_deterministically(self):
        scene = self.scene("bracket.scad", BRACKET)
        a, b = os.path.join(self.dir, "a.png"), os.path.join(self.dir, "b.png")
        for out in (a, b):
            p = run("views", scene, "-o", out, "--iso", "--dpi", "100")
            self.assertEqual(p.returncode, 0, p.stderr)
        data = read_bytes(a)
        self.assertEqual(data, read_bytes(b))
        self.assertEqual(data[:8], b"\x89PNG\r\n\x1a\n")
        w, h = struct.unpack(">II", data[16:24])
        svg = os.path.join(self.dir, "a.svg")
        self.assertEqual(run("views", scene, "-o", svg, "--iso").returncode, 0)
        root = ET.parse(svg).getroot()
        self.assertEqual(w, int(-(-float(root.get("width")[:-2]) * 100 // 25.4)))
        self.assertEqual(h, int(-(-float(root.get("height")[:-2]) * 100 // 25.4)))

    def test_errors_exit_codes_and_nothing_left_behind(self):
        good = self.scene("cube.scad", "cube(1);")
        bad = self.scene("bad.scad", "cube(1);\nfoo();\n")
        empty = self.scene("empty.scad", "echo(1);\n")
        out = os.path.join(self.dir, "out.svg")
        cases = [
            (["views", good, "-o", out, "--angle", "second"], 2),
            (["views", good, "-o", os.path.join(self.dir, "out.stl")], 2),
            (["views", good, "-o", out, "--scale", "1:0"], 2),
            (["views", good, "-o", out, "--dpi", "0"], 2),
            (["views", os.path.join(self.dir, "missing.scad"), "-o", out], 3),
            (["views", good, "-o", os.path.join(self.dir, "no", "such", "dir", "out.svg")], 3),
            (["views", bad, "-o", out], 1),
            (["views", empty, "-o", out], 1),
        ]
        for args, code in cases:
            p = run(*args)
            self.assertEqual(p.returncode, code, f"{args}: {p.stderr}")
            self.assertIn("error", p.stderr)
        p = run("views", bad, "-o", out)
        self.assertIn("bad.scad:2:1: error", p.stderr)
        p = run("views", bad, "-o", out, "--diagnostics", "json")
        self.assertIn('"line":2', p.stderr.replace(" ", ""))
        self.assertEqual(sorted(os.listdir(self.dir)), ["bad.scad", "cube.scad", "empty.scad"])


if __name__ == "__main__":
    R3D = sys.argv.pop(1)
    unittest.main()
