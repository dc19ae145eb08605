#!/usr/bin/env python3
"""`render3d edit`'s HTTP API, from outside: start the server on a free port, GET the source,
POST sources to render (PNG, ids, objects with their source places, diagnostics), save.
Usage: api_test.py RENDER3D"""
import os
import shutil
import subprocess
import sys
import tempfile
import threading
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import pngfile  # noqa: E402
from editor_server import EditorServer  # noqa: E402

SCENE = """// three objects, one per statement
cube([10, 10, 10]);
translate([20, 0, 0]) sphere(r = 5);
color("red") cylinder(h = 10, r = 3, $fn = 24);
"""

failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def png_gray16(data):
    """The samples of a 16-bit grey PNG (the ids image), row by row."""
    w, h, depth, ctype = pngfile.header(data)
    assert depth == 16 and ctype == 0, (depth, ctype)
    rows, _ = pngfile.rows(data)
    return [[line[2 * x] << 8 | line[2 * x + 1] for x in range(w)] for line in rows]


def png_rgb(data, x, y):
    """The 8-bit RGB of pixel (x, y) of an RGB(A) PNG."""
    rows, bpp = pngfile.rows(data)
    return tuple(rows[y][x * bpp:x * bpp + 3])


def main():
    render3d = sys.argv[1]
    work = tempfile.mkdtemp(prefix="r3d-editor-api-")
    scene = os.path.join(work, "scene.scad")
    with open(scene, "w") as f:
        f.write(SCENE)
    server = EditorServer(render3d, scene)
    try:
        run(server, scene, work)
    finally:
        status = server.stop()
    check(status == 0, f"Ctrl+C stops the server with status 0 (got {status})")
    leftovers = [n for n in os.listdir(work) if n != "scene.scad"]
    check(not leftovers, f"nothing but the scene left in its folder ({leftovers})")

    # A scene that does not exist yet: empty text, saving creates it.
    fresh = os.path.join(work, "new.scad")
    server = EditorServer(render3d, fresh)
    try:
        src = server.get("/api/source")
        check(src["exists"] is False and src["source"] == "", f"a missing scene opens empty ({src})")
        status, r = server.post("/api/render", {"source": "", "imgsize": "64,48"})
        check(status == 200 and r["ok"] and r["statements"] == [], "an empty text renders (nothing in it)")
        status, r = server.post("/api/save", {"source": "cube(1);\n"})
        check(r.get("ok") and open(fresh).read() == "cube(1);\n", "saving creates the file")
        # The port is taken: a second editor there says so and exits 1.
        second = subprocess.run([render3d, "edit", scene, "--port", str(server.port)], capture_output=True, text=True,
                                timeout=30)
        check(second.returncode == 1 and "--port" in second.stderr, f"a port in use: exit 1 and a hint ({second.stderr.strip()})")
    finally:
        server.stop()
    # --max-steps: a smaller bound stops a smaller loop.
    server = EditorServer(render3d, scene, extra=["--max-steps", "1000"])
    try:
        status, r = server.post("/api/render", {"source": "x = [for (i = [0:5000]) i];", "imgsize": "32,32"})
        d = r["diagnostics"][0] if r["diagnostics"] else {}
        check(not r["ok"] and "1000 steps" in d.get("message", ""), f"--max-steps 1000 stops a 5000-element list ({d.get('message')})")
    finally:
        server.stop()
    usage = subprocess.run([render3d, "edit"], capture_output=True, text=True, timeout=30)
    check(usage.returncode == 2, f"edit without a scene is a usage error, exit 2 ({usage.returncode})")
    folder = subprocess.run([render3d, "edit", work], capture_output=True, text=True, timeout=30)
    check(folder.returncode == 3 and "folder" in folder.stderr, f"edit of a folder: exit 3 ({folder.stderr.strip()})")
    shutil.rmtree(work, ignore_errors=True)
    print(f"{len(failures)} failure(s)" if failures else "all editor API checks passed")
    sys.exit(1 if failures else 0)


def run(server, scene, work):
    # The page and its scripts.
    status, page, ctype = server.request("/")
    check(status == 200 and b"<nav id=\"menubar\"" in page and ctype.startswith("text/html"), "GET / serves the page")
    for name, kind in (("editor.js", "javascript"), ("source_model.js", "javascript"), ("editor.css", "css")):
        status, body, ctype = server.request("/" + name)
        check(status == 200 and len(body) > 500 and kind in ctype, f"GET /{name} ({ctype})")
    check(server.request("/nothing.js")[0] == 404, "an unknown file is 404")

    # Only 127.0.0.1/localhost by name (DNS rebinding), no cross-site or non-JSON posts.
    check(server.request("/api/source", headers={"Host": "evil.example:80"})[0] == 403, "a foreign Host header is refused")
    check(server.request("/api/save", {"source": "x"}, headers={"Origin": "http://evil.example"})[0] == 403,
          "a post from another origin is refused")
    check(server.request("/api/save", {"source": "x"}, headers={"Content-Type": "text/plain"})[0] == 403,
          "a non-JSON post (a plain HTML form could send it) is refused")
    check(open(scene).read() == SCENE, "the refused posts left the file alone")

    src = server.get("/api/source")
    check(src["source"] == SCENE and src["file"] == scene and src["exists"], "GET /api/source gives the file")

    # Render: PNG, ids, statements with their places.
    status, frame = server.post("/api/render", {"source": SCENE, "imgsize": "320,240", "view": "top",
                                                "projection": "parallel"})
    check(status == 200 and frame["ok"], f"POST /api/render ok ({frame.get('diagnostics')})")
    check((frame["width"], frame["height"]) == (320, 240), "the image has the asked size")
    places = [(s["line"], s["column"], s["name"]) for s in frame["statements"]]
    check(places == [(2, 1, "cube"), (3, 1, "translate"), (4, 1, "color")],
          f"statements: one per top-level statement, at its line and column ({places})")
    check(all(s["in_main"] for s in frame["statements"]), "statements are marked as in the scene file")
    cube = frame["statements"][0]["bounds"]
    check(cube["min"] == [0, 0, 0] and cube["max"] == [10, 10, 10], f"the cube's bounds ({cube})")
    check(len(frame["objects"]) == 3 and [o["statement"] for o in frame["objects"]] == [0, 1, 2],
          "objects: one per statement, id -> statement")
    cam = frame["camera"]
    check(cam["projection"] == "parallel" and abs(cam["eye"][2] - cam["center"][2]) > 0 and
          abs(cam["eye"][0] - cam["center"][0]) < 1e-9, f"the top view looks down ({cam})")

    status, png, ctype = server.request(frame["image"])
    info = pngfile.header(png)
    check(status == 200 and ctype == "image/png" and info and info[:2] == (320, 240), f"the image is a 320x240 PNG ({info})")
    status, ids_png, _ = server.request("/api/ids.png")
    ids = png_gray16(ids_png)
    check(len(ids) == 240 and len(ids[0]) == 320, "the id image is 320x240, 16-bit")
    seen = sorted({v for row in ids for v in row})
    check(seen == [0, 1, 2, 3], f"ids: background and the three objects ({seen})")

    # Pick: the pixel where the top view shows each object's centre.
    def pixel_of(p):
        # Parallel top view: x right, y up on screen; height world units over 240 pixels.
        s = 240 / cam["height"]
        return int(160 + (p[0] - cam["center"][0]) * s), int(120 - (p[1] - cam["center"][1]) * s)

    for k, centre in enumerate(([5, 5, 10], [20, 0, 5], [0, 0, 10])):
        x, y = pixel_of(centre)
        hit = server.get(f"/api/pick?x={x}&y={y}")
        check(hit["statement"] == k and ids[y][x] == k + 1, f"pick at {x},{y} finds statement {k} ({hit})")
        if k == 0:
            # Looking down from the eye: the cube's top face at z = 10.
            want = cam["eye"][2] - 10
            check(abs(hit["depth"] - want) < 1e-3 * abs(want) + 1e-3, f"depth at the cube's top {hit['depth']} (want {want})")
    # The selected statement is drawn tinted blue (the default colour is yellow).
    x, y = pixel_of([5, 5, 10])
    r, g, b = png_rgb(png, x, y)
    check(r > b, f"the cube is yellow without a highlight ({r},{g},{b})")
    status, fh = server.post("/api/render", {"source": SCENE, "imgsize": "320,240", "view": "top", "projection": "parallel",
                                             "highlight": {"line": 2, "column": 1}})
    png_h = server.request(fh["image"])[1]
    r, g, b = png_rgb(png_h, x, y)
    check(b > r, f"highlight {{line 2, column 1}} tints the cube blue ({r},{g},{b})")
    x2, y2 = pixel_of([20, 0, 5])
    check(png_rgb(png_h, x2, y2) == png_rgb(png, x2, y2), "and leaves the sphere as it was")
    check(frame["evaluated"] and not fh["evaluated"], "a render of the same text does not evaluate it again")

    # deep: the primitive under the pixel inside the statement, where its call is.
    x, y = pixel_of([20, 0, 5])
    part = server.get(f"/api/pick?x={x}&y={y}&deep=1").get("part") or {}
    check(part.get("name") == "sphere" and (part.get("line"), part.get("column")) == (3, 23) and part.get("in_main"),
          f"a deep pick on the sphere gives its call at 3:23 ({part})")
    b = part.get("bounds", {"min": [0] * 3, "max": [0] * 3})
    check(abs(b["min"][0] - 15) < 0.2 and abs(b["max"][0] - 25) < 0.2, f"with its world bounds ({b})")
    # Wireframe draws no ids itself; clicks inside an outline still find the object.
    status, fw = server.post("/api/render", {"source": SCENE, "imgsize": "320,240", "view": "top", "projection": "parallel",
                                             "shading": "wireframe"})
    wire_ids = png_gray16(server.request("/api/ids.png")[1])
    check(sorted({v for row in wire_ids for v in row}) == [0, 1, 2, 3] and wire_ids == ids,
          "in wireframe the ids are those of the filled view")
    # "axes": the coordinate axes drawn over the scene.
    status, fa = server.post("/api/render", {"source": SCENE, "imgsize": "320,240", "view": "top", "projection": "parallel",
                                             "axes": True})
    check(fa["ok"] and server.request(fa["image"])[1] != png, "axes: true draws the axes (the image changes)")
    status, fw = server.post("/api/render", {"source": SCENE, "imgsize": "320,240", "view": "top", "projection": "parallel",
                                             "shading": "wireframe"})
    listing = server.get("/api/objects")
    check(listing["statements"] == fw["statements"] and listing["objects"] == fw["objects"] and
          listing["version"] == fw["version"], "GET /api/objects lists the last render's statements and objects")
    hit = server.get("/api/pick?x=2&y=2")
    check(hit["id"] == 0 and hit["statement"] == -1 and hit["depth"] is None, f"pick on the background ({hit})")

    # A camera given as eye,center,up is used as it is.
    status, f2 = server.post("/api/render", {"source": SCENE, "imgsize": "200,150", "camera": "30,-40,50,5,5,5,0,0,1"})
    check(f2["ok"] and f2["camera"]["eye"] == [30, -40, 50] and f2["camera"]["center"] == [5, 5, 5],
          "an explicit camera is kept")
    check(f2["version"] == fw["version"] + 1, "each render has a new version")

    # An error: file:line:col as JSON, at its line; the last good image stays.
    bad = SCENE.replace("sphere(r = 5);", "sphere(r = 5);\nfoo(3);")
    status, f3 = server.post("/api/render", {"source": bad, "imgsize": "200,150"})
    d = f3["diagnostics"][0] if f3["diagnostics"] else {}
    check(not f3["ok"] and d.get("severity") == "error" and d.get("line") == 4 and d.get("column") == 1 and
          d.get("in_main") and "foo" in d.get("message", ""), f"an unknown module is an error at 4:1 ({d})")
    check(f3["version"] == f2["version"] and server.request("/api/image.png")[1] == server.request(f2["image"])[1],
          "after an error the last good image stays")
    status, f4 = server.post("/api/render", {"source": "cube(1);\nx = 1;\nx = 2;\n", "imgsize": "100,100"})
    d = f4["diagnostics"][0] if f4["diagnostics"] else {}
    check(not f4["ok"] and d.get("line") == 3, f"a second assignment is an error at its line ({d})")
    status, f5 = server.post("/api/render", {"source": "cube(1", "imgsize": "100,100"})
    d = f5["diagnostics"][0] if f5["diagnostics"] else {}
    check(not f5["ok"] and d.get("line") == 1 and d.get("column", 0) >= 1, f"a syntax error has a place ({d})")
    t0 = time.time()
    status, f6 = server.post("/api/render", {"source": "x = [for (i = [0:9999]) for (j = [0:99999]) i * j];",
                                             "imgsize": "100,100"})
    spent = time.time() - t0
    d = f6["diagnostics"][0] if f6["diagnostics"] else {}
    check(status == 200 and not f6["ok"] and d.get("line") == 1 and spent < 60,
          f"a billion-element list ends in an error at its line after {spent:.1f} s, not a hang ({d.get('message')})")

    # Bad requests are 400 with a message.
    status, r = server.post("/api/render", {"source": SCENE, "imgsize": "0,10"})
    check(status == 400 and not r["ok"] and "imgsize" in r["error"], f"a bad imgsize is a 400 ({r.get('error')})")
    # Each field is read into the render options as itself, not as a CLI option's text.
    status, r = server.post("/api/render", {"source": SCENE, "imgsize": "40,30", "view": "sideways"})
    check(status == 400 and r["error"].startswith("view: unknown view 'sideways'") and "'bottom'" in r["error"],
          f"a bad view is a 400 naming the field and the views ({r.get('error')})")
    status, r = server.post("/api/render", {"source": SCENE, "imgsize": "40,30", "shading": "toon"})
    check(status == 400 and r["error"].startswith("shading: expected 'flat'"),
          f"a bad shading is a 400 naming the field and the shadings ({r.get('error')})")
    status, r = server.post("/api/render", {"nosource": 1})
    check(status == 400, "a render without source is a 400")

    # Several requests at once (a page renders while another asks what is under the mouse):
    # each answer is whole and the server lives on.
    results = []

    def worker(k):
        for i in range(6):
            src = SCENE.replace("sphere(r = 5)", f"sphere(r = {4 + (k + i) % 3})")
            st, r = server.post("/api/render", {"source": src, "imgsize": "160,120"})
            hit = server.get(f"/api/pick?x={40 + i}&y=60&deep={i % 2}")
            ids = server.request("/api/ids.png")[1]
            # A newer render (another thread's) cancels the one in progress: then it says so.
            done = r["ok"] or r.get("cancelled") is True
            results.append(st == 200 and done and "statement" in hit and (pngfile.header(ids) is not None))

    threads = [threading.Thread(target=worker, args=(k,)) for k in range(3)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    check(len(results) == 18 and all(results), f"18 renders, picks and id images from 3 threads at once ({results.count(True)} good)")

    # Save: atomic, the file holds the new text.
    new = SCENE + "sphere(2);\n"
    status, r = server.post("/api/save", {"source": new})
    check(status == 200 and r["ok"] and r["bytes"] == len(new.encode()), f"POST /api/save ({r})")
    check(open(scene).read() == new, "the file holds the saved text")
    check(server.get("/api/source")["source"] == new, "GET /api/source reads the saved file")
    os.chmod(work, 0o500)
    try:
        status, r = server.post("/api/save", {"source": "cube(2);"})
        if os.geteuid() != 0:  # root writes anyway
            check(status == 500 and not r["ok"] and open(scene).read() == new, "a failed save says so and keeps the file")
    finally:
        os.chmod(work, 0o700)


if __name__ == "__main__":
    main()
