#!/usr/bin/env python3
"""Makes the pictures of docs/drawings.md with `render3d views` (SVG and PNG of each drawing
into docs/images/) and writes docs/drawings.md, so every picture shows the command that made it.

Run by `cmake --build build --target drawings` with the freshly built render3d; the `drawings`
test runs it into the build folder.
"""
import argparse
import os
import subprocess
import sys

DOCS = os.path.dirname(os.path.abspath(__file__))

# (name, scene under docs/, arguments, caption)
DRAWINGS = [
    ("drawing_house", "examples/house.scad", ["--iso"],
     "The house example (examples/house.scad), third angle with an isometric view. The chimney "
     "behind the roof's front slope and the walls' inner faces are hidden, so dashed; the side "
     "window on the far wall shows dashed in the right view."),
    ("drawing_bracket", "examples/bracket.scad", ["--iso", "--dimensions"],
     "A CSG part (examples/bracket.scad: a union with a gusset, minus a drilled hole and a slot), "
     "with overall dimensions. The hole's silhouettes are dashed in the front and right views, "
     "the slot's edges in the front and top views; the hole has centre lines in the top view."),
    ("drawing_bracket_first", "examples/bracket.scad", ["--angle", "first"],
     "The same part in first angle projection (ISO method E): the top view below the front view, "
     "the right view on its left, and the symbol's end view on the cone's right."),
]

INTRO = """# Three-view drawings

`render3d views SCENE -o OUT.svg|.png [--angle third|first] [--iso]` draws the front, top and
right views of a scene in parallel projection at one scale, laid out as engineering drawings
are: third angle (ANSI, the default: top view above the front view, right view on its right) or
first angle (ISO method E: top view below, right view on the left). Front and top views share
x, front and right views share z, exactly. `--iso` adds an isometric view (visible lines only,
as drawings show it) in the free corner. Each view is labelled; the title line gives the
projection method, its ISO 5456-2 symbol and the scale.

The same drawing from C++ is `r3d::draw_views(scene, options, diagnostics)` (`r3d/drawing/multiview.h`), a
`Drawing` of sheet lines in millimetres, written by `r3d::write_drawing` (`r3d/drawing/drawing_writer.h`);
from Python `render3d.views(scene_or_path, ...)` returns a `Drawing` (lines as numpy arrays,
`svg()`, `to_image()`, shown inline in Jupyter) and `render3d.write_views(...)` writes it.

## Lines

- **Visible** edges are solid, 0.5 mm; **hidden** edges are dashed (3 mm dashes, 1.5 mm gaps),
  0.25 mm; dimension and extension lines are thin, 0.13 mm (ISO 128 line types, kernelCAD's
  weights).
- The edges drawn are the scene's feature edges (boundaries, edges of more than two faces, and
  creases: faces meeting at more than `--crease-angle`, default 40 degrees) and the
  **silhouettes** of curved surfaces: edges between a face turned towards the viewer and one
  turned away or seen edge-on. A cylinder's facets (7.5 degrees apart at `$fn = 48`) draw no
  lines; its outline does.
- Visibility is computed **exactly in vector form**, not by sampling: every edge is split where
  it crosses the outline of an occluding triangle, passes one of its corners or pierces its
  plane; between two cuts visibility cannot change, so each piece is tested once, at points
  just beside its midpoint on both sides (hidden when both lie inside a nearer triangle; an
  edge running along an outline shows). Collinear pieces are merged, and a hidden piece under a
  visible one is dropped, so each line of the drawing is drawn once: a cube's views have exactly
  four lines each.
- The scene's closed objects are drawn as their **union** (lines where parts meet, none inside
  one another), as OpenSCAD unions the top level; `--no-merge` draws each object on its own.
  Scenes in the language are already united by the loader; edges between two colours of one
  flat face are not drawn.
- **Centre lines** (thin, long-dash-dotted: 8 mm, 1.5 gap, 1 mm, 1.5 gap, the short dash on the
  centre) cross every circle a principal view shows end on (a closed chain of 8 or more pieces
  whose corners all lie one distance from their centre: a hole, boss or sphere), reaching 3 mm
  past it; concentric circles share one pair. `--no-center-lines` leaves them out.
- `--no-hidden` leaves hidden lines out. Hidden lines made of short pieces (a curve's facets)
  are chained, and each piece's dash pattern starts where the previous one's left off
  (`stroke-dashoffset`), so dashes run on along curves.
- The views are computed in parallel (`--threads N`, default all cores); the output does not
  depend on the thread count.

## Scale, sheet and output

- `--scale 1:2` (or `2:1`, or a factor): sheet millimetres per world unit (world units are mm
  in drawings, SPEC §1). By default the largest ISO 5455 standard scale (1, 2 or 5 times a
  power of ten) at which the views fit A4 landscape (277 x 190 mm inside the border).
- `--dimensions` adds the overall width (under the front view), height (left of it) and depth
  (under the right view), world units, ISO 129 aligned text.
- SVG is the primary output: millimetre units (`width="...mm"`), one `<line>` per line,
  grouped per view (`<g id="front">`) and kind (`<g class="visible|hidden|thin">`), texts in
  Liberation Sans. PNG (or .jpg/.tif) rasterizes the same lines with the project's capsule line
  rasterizer at `--dpi` (default 150), 3 x 3 samples per pixel, texts filled from the font's
  glyph outlines. Both are deterministic, byte for byte.
- Errors follow the rest of the CLI (SPEC §3): exit 2 for a bad option or output extension, 3
  for a file that cannot be read or written, 1 for a scene that is wrong or empty; no output file
  is left behind.

## Known limits

- Hidden lines are tested at points 1e-7 of the scene's size beside each piece; pieces shorter
  than 1e-6 of it are joined to their neighbours. Nothing a drawing can show is that small.
- Curved surfaces are drawn from their facets: a sphere's outline is the polygon of its
  silhouette edges, within `r (1 - cos(pi / $fn))` of the true circle.
- No section views, no centre lines along the axes of holes seen from the side, no dimensions
  other than the overall ones; the isometric view has no hidden lines. A circle broken by other
  lines ending on it gets no centre lines.
- Overlapping solids are united piece by piece: each connected piece of a closed object (a
  molecule's balls and sticks, each its own piece) with the pieces it meets. More than 128 such
  pieces or 200k triangles are not united, nor are pieces that intersect themselves: those are
  drawn apart with a warning, and lines inside other solids show (dashed).
- The drawing of an organic scanned mesh is correct but busy: every silhouette fold of a
  tessellated surface is a line.

"""


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--render3d", required=True)
    ap.add_argument("--out", default=os.path.join(DOCS, "images"))
    ap.add_argument("--markdown", default=os.path.join(DOCS, "drawings.md"))
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    lines = [INTRO]
    for name, scene, args, caption in DRAWINGS:
        for ext in (".svg", ".png"):
            out = os.path.join(a.out, name + ext)
            p = subprocess.run([a.render3d, "views", os.path.join(DOCS, scene), "-o", out, *args],
                               capture_output=True, text=True)
            if p.returncode != 0:
                sys.exit(f"{name}: render3d views failed ({p.returncode}):\n{p.stderr}")
            print(f"drew {out}")
        shown = " ".join(["render3d views", scene, "-o", f"images/{name}.svg", *args])
        lines += [f"## {name.replace('drawing_', '').replace('_', ' ')}", "", caption, "",
                  f"![{name}](images/{name}.png)", "",
                  f"```\n{shown}\n```", "",
                  f"(vector: [images/{name}.svg](images/{name}.svg); the PNG is the same command with `-o images/{name}.png`)", ""]
    if a.markdown:
        with open(a.markdown, "w") as f:
            f.write("\n".join(lines))


if __name__ == "__main__":
    main()
