#!/usr/bin/env python3
"""Live POV-Ray cross-check of one reference scene.

Renders the scene with render3d, exports it with `render3d export -o x.pov`, renders that with
POV-Ray, and compares the two with `render3d diff` (silhouette band masked through the id AOV).
The actual, expected and difference images stay in the output folder for a person to look at.

With --versus-raster the expected image is render3d's rasterizer instead of POV-Ray, and the
actual one its ray tracer (--renderer raytrace): where both renderers apply they must agree
as closely as each agrees with POV-Ray (the same thresholds). With --raytrace the ray tracer
is checked against POV-Ray itself.
"""
import argparse
import json
import os
import struct
import subprocess
import sys
import zlib


def run(cmd):
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"command failed ({p.returncode}): {' '.join(cmd)}\n{p.stdout}{p.stderr}")
    return p.stdout


def read_png(path):
    """A non-interlaced PNG (8 or 16 bits, grey/RGB/RGBA) as (width, height, channels, values):
    written here so the check needs nothing beyond the standard library."""
    data = open(path, "rb").read()
    pos, idat = 8, b""
    while pos < len(data):
        n = struct.unpack(">I", data[pos:pos + 4])[0]
        kind, body = data[pos + 4:pos + 8], data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, ctype, _, _, interlace = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    if interlace or depth not in (8, 16) or ctype not in (0, 2, 4, 6):
        sys.exit(f"{path}: PNG layout not supported here")
    channels = {0: 1, 2: 3, 4: 2, 6: 4}[ctype]
    bpp = channels * depth // 8
    stride = w * bpp
    raw = zlib.decompress(idat)
    rows, prev = [], bytearray(stride)
    for y in range(h):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    flat = b"".join(rows)
    if depth == 16:
        values = list(struct.unpack(f">{len(flat) // 2}H", flat))
    else:
        values = list(flat)
    return w, h, channels, values


def rgb_of(path):
    """8-bit RGB values of a PNG, 3 per pixel (alpha dropped)."""
    w, h, c, v = read_png(path)
    if c == 3:
        return w, h, v
    return w, h, [v[i * c + k] if c >= 3 else v[i * c] for i in range(w * h) for k in range(3)]


def near(mask, w, h, band):
    """Pixels within `band` pixels (a square) of a pixel set in mask."""
    rows = [[False] * w for _ in range(h)]
    for y in range(h):
        for x in range(w):
            if mask[y * w + x]:
                for yy in range(max(0, y - band), min(h, y + band + 1)):
                    r = rows[yy]
                    for xx in range(max(0, x - band), min(w, x + band + 1)):
                        r[xx] = True
    return [v for r in rows for v in r]


def changes(values, w, h):
    """Both pixels of every horizontally or vertically adjacent pair that differ."""
    out = [False] * (w * h)
    for y in range(h):
        for x in range(w):
            i = y * w + x
            if x + 1 < w and values[i] != values[i + 1]:
                out[i] = out[i + 1] = True
            if y + 1 < h and values[i] != values[i + w]:
                out[i] = out[i + w] = True
    return out


def shadow_check(a, scene, common, path, out, actual, expected, ids):
    """Shadowed area of render3d against POV-Ray's exact shadows.

    A pixel is in shadow when the render without shadows is brighter by more than 8/255 in some
    channel. Pixels within `band` of a shadow boundary (in either image) or of a silhouette are
    not compared; elsewhere the two shadow masks must agree, and the colours must be within the
    scene's threshold.
    """
    spec = scene["shadows"]
    band = spec.get("band", 2)
    pov_ns, actual_ns = os.path.join(out, "scene_noshadow.pov"), os.path.join(out, "actual_noshadow.png")
    expected_ns = os.path.join(out, "expected_noshadow.png")
    run([a.render3d, "render", path, "-o", actual_ns, "--no-shadows"] + common + a.actual_args)
    render_expected(a, path, pov_ns, expected_ns, common + ["--no-shadows"], a.width, a.height)
    imgs = {}
    for name, p in (("a", actual), ("a_ns", actual_ns), ("e", expected), ("e_ns", expected_ns)):
        w, h, imgs[name] = rgb_of(p)
    _, _, _, id_values = read_png(ids)

    def mask(lit, shadowed):
        return [id_values[i] != 0 and max(lit[3 * i + c] - shadowed[3 * i + c] for c in range(3)) > 8
                for i in range(w * h)]

    s_r, s_p = mask(imgs["a_ns"], imgs["a"]), mask(imgs["e_ns"], imgs["e"])
    edges = [p or q or r for p, q, r in zip(changes(s_r, w, h), changes(s_p, w, h), changes(id_values, w, h))]
    excluded = near(edges, w, h, band)
    compared = [id_values[i] != 0 and not excluded[i] for i in range(w * h)]
    mismatch = sum(1 for i in range(w * h) if compared[i] and s_r[i] != s_p[i])
    shadow_r = sum(1 for i in range(w * h) if compared[i] and s_r[i])
    shadow_p = sum(1 for i in range(w * h) if compared[i] and s_p[i])
    union = sum(1 for i in range(w * h) if compared[i] and (s_r[i] or s_p[i]))
    thr = scene["threshold"]
    failed = sum(1 for i in range(w * h) if compared[i] and
                 max(abs(imgs["a"][3 * i + c] - imgs["e"][3 * i + c]) for c in range(3)) > thr)
    n = sum(compared)
    result = {"shadow_pixels_render3d": shadow_r, "shadow_pixels_povray": shadow_p,
              "shadow_mask_mismatch": mismatch, "shadow_iou": (union - mismatch) / union if union else 1.0,
              "compared_outside_bands": n, "failed_outside_bands": failed,
              "excluded_band_pixels": sum(1 for i in range(w * h) if id_values[i] != 0 and excluded[i])}
    ok = (union > 0 and mismatch <= spec.get("max_mismatch", 0.0) * union and
          failed <= spec.get("allowed", 0.0) * n and shadow_p >= spec.get("min_shadow_pixels", 1))
    return result, ok


def newell_patches(path):
    """Newell's patch file: count, 16 one-based indices per patch, count, x,y,z per vertex."""
    lines = [l.strip() for l in open(path) if l.strip()]
    n = int(lines[0])
    patches = [[int(i) - 1 for i in l.split(",")] for l in lines[1:1 + n]]
    verts = [tuple(float(c) for c in l.split(",")) for l in lines[2 + n:2 + n + int(lines[1 + n])]]
    return [[verts[i] for i in p] for p in patches]


def replace_mesh_with_patches(text, newell, steps):
    """The exported scene with its (single) mesh2 object drawn as bicubic_patch objects,
    keeping the mesh's pigment and finish."""
    start = text.index("mesh2 {")
    end = text.index("\n}\n", start) + 3
    keep = [l for l in text[start:end].splitlines() if l.strip().startswith(("pigment", "finish", "no_shadow"))]
    out = ["union {"]
    for p in newell_patches(newell):
        pts = ", ".join("<%r,%r,%r>" % q for q in p)
        out.append(f"  bicubic_patch {{ type 1 flatness 0 u_steps {steps} v_steps {steps} {pts} }}")
    out += keep + ["}"]
    return text[:start] + "\n".join(out) + "\n" + text[end:]


def render_expected(a, path, pov, expected, common, w, h, edit=None):
    """The expected image: POV-Ray's render of the exported scene (`edit` may change its text),
    or with --versus-raster render3d's rasterizer."""
    if a.versus_raster:
        run([a.render3d, "render", path, "-o", expected, "--renderer", "raster"] + common)
        return
    run([a.render3d, "export", path, "-o", pov] + common)
    if edit:
        with open(pov) as f:
            text = f.read()
        with open(pov, "w") as f:
            f.write(edit(text))
    # One ray through each pixel centre (-A), alpha for coverage (+UA), sRGB output pinned.
    run([a.povray, f"+I{pov}", f"+O{expected}", f"+W{w}", f"+H{h}", "-D", "-A", "+UA", "+FN",
         "File_Gamma=sRGB", "+WT2", "-GA"])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--render3d", required=True)
    ap.add_argument("--povray", default="povray")
    ap.add_argument("--scenes", required=True, help="scenes.json")
    ap.add_argument("--data", required=True, help="the shared data folder")
    ap.add_argument("--out", required=True, help="folder for actual/expected/diff images")
    ap.add_argument("--versus-raster", action="store_true",
                    help="compare the ray tracer with the rasterizer instead of render3d with POV-Ray")
    ap.add_argument("--raytrace", action="store_true", help="render3d's ray tracer against POV-Ray")
    ap.add_argument("scene")
    a = ap.parse_args()
    a.actual_args = ["--renderer", "raytrace"] if a.versus_raster or a.raytrace else []

    spec = json.load(open(a.scenes))
    scene = next((s for s in spec["scenes"] if s["name"] == a.scene), None)
    if scene is None:
        sys.exit(f"no scene named {a.scene}")
    here = os.path.dirname(os.path.abspath(a.scenes))
    path = scene["file"].replace("${DATA}", os.path.abspath(a.data))
    path = os.path.join(here, path)
    w, h = spec["size"]
    out = os.path.join(a.out, ("raster_" if a.versus_raster else "rt_" if a.raytrace else "") + a.scene)
    os.makedirs(out, exist_ok=True)
    actual, expected = os.path.join(out, "actual.png"), os.path.join(out, "expected.png")
    ids, pov, diff = os.path.join(out, "id.png"), os.path.join(out, "scene.pov"), os.path.join(out, "diff.png")
    # ${DATA} in the arguments too (-D data="${DATA}" for scenes that read the shared data).
    common = ["--imgsize", f"{w},{h}", "--background", "transparent"] + [
        s.replace("${DATA}", os.path.abspath(a.data)) for s in scene.get("args", [])]

    run([a.render3d, "render", path, "-o", actual, "--aov", f"id={ids}"] + common + a.actual_args)
    edit = None
    if "bicubic" in scene:
        # POV-Ray draws the surface from the Bezier control points itself (bicubic_patch)
        # instead of render3d's triangles: an independent evaluation of the patches.
        newell = os.path.join(here, scene["bicubic"].replace("${DATA}", os.path.abspath(a.data)))
        edit = lambda text: replace_mesh_with_patches(text, newell, scene.get("bicubic_steps", 4))
    render_expected(a, path, pov, expected, common, w, h, edit)

    cmd = [a.render3d, "diff", actual, expected, "--json", "--mask-edges", ids,
           "--edge-band", str(scene["edge_band"]), "--threshold", str(scene["threshold"]),
           "--allowed", str(scene["allowed"]), "--allowed-coverage", str(scene["allowed_coverage"]),
           "--diff-image", diff]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode not in (0, 1):
        sys.exit(f"render3d diff failed ({p.returncode}): {p.stderr}")
    result = json.loads(p.stdout)
    result["scene"] = a.scene
    shadows_ok = True
    if "shadows" in scene:
        a.width, a.height = w, h
        extra, shadows_ok = shadow_check(a, scene, common, path, out, actual, expected, ids)
        result.update(extra)
    with open(os.path.join(out, "result.json"), "w") as f:
        json.dump(result, f, indent=1)
    print(json.dumps(result))
    # The comparison must have looked at something: a blank render would "pass" trivially.
    if result["compared"] < 0.05 * w * h:
        sys.exit(f"{a.scene}: only {result['compared']} pixels compared; is the object in view?")
    if not result["pass"]:
        sys.exit(f"{a.scene}: over tolerance; see {out}/actual.png, expected.png, diff.png")
    if not shadows_ok:
        sys.exit(f"{a.scene}: shadowed areas differ; see {out}/actual.png, expected.png and the *_noshadow images")


if __name__ == "__main__":
    main()
