#!/usr/bin/env python3
"""Renders docs/examples/gallery.json into docs/images/ and writes docs/gallery.md.

Run by `cmake --build build --target gallery` with the freshly built render3d.
"""
import argparse
import json
import os
import subprocess
import sys

DOCS = os.path.dirname(os.path.abspath(__file__))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--render3d", required=True)
    ap.add_argument("--out", default=os.path.join(DOCS, "images"))
    ap.add_argument("--markdown", default=os.path.join(DOCS, "gallery.md"))
    a = ap.parse_args()
    spec = json.load(open(os.path.join(DOCS, "examples", "gallery.json")))
    w, h = spec["size"]
    os.makedirs(a.out, exist_ok=True)
    lines = ["# Gallery", "", "Rendered by the build (`cmake --build build --target gallery`) from "
             "[examples/gallery.json](examples/gallery.json); each picture shows the command that made it.", ""]
    for ex in spec["examples"]:
        src = os.path.join("examples", ex["file"])
        out = os.path.join(a.out, ex["name"] + ".png")
        cmd = [a.render3d, os.path.join(DOCS, src), "-o", out, "--imgsize", f"{w},{h}"] + ex["args"]
        p = subprocess.run(cmd, capture_output=True, text=True)
        if p.returncode != 0:
            sys.exit(f"{ex['name']}: render3d failed ({p.returncode}):\n{p.stderr}")
        shown = " ".join(["render3d", src, "-o", f"images/{ex['name']}.png", "--imgsize", f"{w},{h}"] + ex["args"])
        lines += [f"## {ex['caption']}", "", f"![{ex['caption']}](images/{ex['name']}.png)", "",
                  f"```\n{shown}\n```", ""]
        print(f"rendered {out}")
    if a.markdown:
        with open(a.markdown, "w") as f:
            f.write("\n".join(lines))


if __name__ == "__main__":
    main()
