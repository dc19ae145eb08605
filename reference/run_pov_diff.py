#!/usr/bin/env python3
"""Live POV-Ray cross-check of one reference scene.

Renders the scene with render3d, exports it with `render3d export -o x.pov`, renders that with
POV-Ray, and compares the two with `render3d diff` (silhouette band masked through the id AOV).
The actual, expected and difference images stay in the output folder for a person to look at.
"""
import argparse
import json
import os
import subprocess
import sys


def run(cmd):
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"command failed ({p.returncode}): {' '.join(cmd)}\n{p.stdout}{p.stderr}")
    return p.stdout


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--render3d", required=True)
    ap.add_argument("--povray", default="povray")
    ap.add_argument("--scenes", required=True, help="scenes.json")
    ap.add_argument("--data", required=True, help="the shared data folder")
    ap.add_argument("--out", required=True, help="folder for actual/expected/diff images")
    ap.add_argument("scene")
    a = ap.parse_args()

    spec = json.load(open(a.scenes))
    scene = next((s for s in spec["scenes"] if s["name"] == a.scene), None)
    if scene is None:
        sys.exit(f"no scene named {a.scene}")
    here = os.path.dirname(os.path.abspath(a.scenes))
    path = scene["file"].replace("${DATA}", os.path.abspath(a.data))
    path = os.path.join(here, path)
    w, h = spec["size"]
    out = os.path.join(a.out, a.scene)
    os.makedirs(out, exist_ok=True)
    actual, expected = os.path.join(out, "actual.png"), os.path.join(out, "expected.png")
    ids, pov, diff = os.path.join(out, "id.png"), os.path.join(out, "scene.pov"), os.path.join(out, "diff.png")
    common = ["--imgsize", f"{w},{h}", "--background", "transparent"] + scene.get("args", [])

    run([a.render3d, "render", path, "-o", actual, "--aov", f"id={ids}"] + common)
    run([a.render3d, "export", path, "-o", pov] + common)
    # One ray through each pixel centre (-A), alpha for coverage (+UA), sRGB output pinned.
    run([a.povray, f"+I{pov}", f"+O{expected}", f"+W{w}", f"+H{h}", "-D", "-A", "+UA", "+FN",
         "File_Gamma=sRGB", "+WT2", "-GA"])

    cmd = [a.render3d, "diff", actual, expected, "--json", "--mask-edges", ids,
           "--edge-band", str(scene["edge_band"]), "--threshold", str(scene["threshold"]),
           "--allowed", str(scene["allowed"]), "--allowed-coverage", str(scene["allowed_coverage"]),
           "--diff-image", diff]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode not in (0, 1):
        sys.exit(f"render3d diff failed ({p.returncode}): {p.stderr}")
    result = json.loads(p.stdout)
    result["scene"] = a.scene
    with open(os.path.join(out, "result.json"), "w") as f:
        json.dump(result, f, indent=1)
    print(json.dumps(result))
    # The comparison must have looked at something: a blank render would "pass" trivially.
    if result["compared"] < 0.05 * w * h:
        sys.exit(f"{a.scene}: only {result['compared']} pixels compared; is the object in view?")
    if not result["pass"]:
        sys.exit(f"{a.scene}: over tolerance; see {out}/actual.png, expected.png, diff.png")


if __name__ == "__main__":
    main()
