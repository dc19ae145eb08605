#!/usr/bin/env python3
"""Makes the pictures of docs/batch.md with `render3d batch`: a contact sheet of the OpenSCAD
examples rendered as thumbnails by one batch (tiled by OpenImageIO's oiiotool --mosaic), and
the frames of the animation example assembled into an animated PNG by --animate --assemble.

Run by `cmake --build build --target batch_pictures` with the freshly built render3d (into
docs/images/); the `batch_pictures` test runs it with --quick into the build folder.
"""
import argparse
import json
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile

DOCS = pathlib.Path(__file__).resolve().parent
THUMB = [120, 90]
COLUMNS = 10


def run(cmd):
    print("+ " + " ".join(map(str, cmd)), flush=True)
    return subprocess.run(list(map(str, cmd))).returncode


def contact_sheet(render3d, examples, out, work, quick):
    scenes = sorted(examples.glob("*/*.scad"))[: 6 if quick else None]
    listing = work / "thumbnails.jsonl"
    listing.write_text("".join(json.dumps({"scene": str(s), "output": f"{s.parent.name}_{s.stem}.png",
                                           "imgsize": THUMB, "viewall": True, "autocenter": True}) + "\n"
                               for s in scenes))
    thumbs = work / "thumbnails"
    # Exit 1 when a job failed: the sheet shows the others (results.jsonl says which).
    if run([render3d, "batch", listing, "-o", thumbs, "-q"]) not in (0, 1):
        sys.exit("render3d batch failed")
    with open(thumbs / "results.jsonl") as f:
        done = [thumbs / r["output"] for r in map(json.loads, f) if r["ok"]]
    rows = -(-len(done) // COLUMNS)
    # --nosoftwareattrib: no command line (with its temporary folder) in the file, so that the
    # same thumbnails give the same bytes.
    if run(["oiiotool", "--nosoftwareattrib", *done, "--mosaic:pad=2", f"{min(COLUMNS, len(done))}x{rows}", "-o", out]) != 0:
        sys.exit("oiiotool --mosaic failed")


def animation(render3d, scene, out, work, quick):
    frames = work / "frames"
    code = run([render3d, "batch", "--animate", 4 if quick else 30, scene, "-o", frames, "--assemble", "animation.png",
                "--fps", 10, "--imgsize", "240,180", "--camera", "0,-60,200,0,15,0", "-q"])
    if code != 0:
        sys.exit("render3d batch --animate failed")
    shutil.copyfile(frames / "animation.png", out)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--render3d", required=True)
    ap.add_argument("--out", default=DOCS / "images", type=pathlib.Path)
    ap.add_argument("--data", type=pathlib.Path,
                    default=os.environ.get("R3D_TEST_DATA_DIR", DOCS.parents[1] / "shared" / "data"))
    ap.add_argument("--quick", action="store_true", help="6 thumbnails and 4 frames (the test)")
    args = ap.parse_args()
    examples = pathlib.Path(args.data) / "openscad-examples"
    if not examples.is_dir():
        sys.exit(f"no OpenSCAD examples at {examples} (--data or R3D_TEST_DATA_DIR)")
    args.out.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as work:
        work = pathlib.Path(work)
        contact_sheet(args.render3d, examples, args.out / "batch_examples.png", work, args.quick)
        animation(args.render3d, examples / "Advanced" / "animation.scad", args.out / "batch_animation.png", work,
                  args.quick)


if __name__ == "__main__":
    main()
