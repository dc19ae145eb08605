#!/usr/bin/env python3
"""The editor page in a real headless Chromium, driven through the DevTools protocol: load it,
click an object (selection, highlighted line, property panel), drag it (the source gains a
translate, the image is rendered again), orbit, the menus (Insert, View, File > Save), an error
marked at its line, and a screenshot for docs/editor.md.

Usage: page_test.py RENDER3D [--screenshot OUT.png]
Exit 77 (ctest: skipped) when no Chromium is installed, unless R3D_REQUIRE_EDITOR_TESTS=1
(set by .ci/test-all.sh): then a missing browser fails."""
import argparse
import json
import os
import shutil
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cdp  # noqa: E402
from editor_server import EditorServer  # noqa: E402

SCENE = """// A bracket with a hole, a ball and a post: click one, drag it.
difference() {
  cube([20, 12, 4]);
  translate([10, 6, -1]) cylinder(h = 6, r = 3, $fn = 32);
}
translate([32, 6, 5]) sphere(r = 5, $fn = 48);
cylinder(h = 14, r = 2.5, $fn = 32);
module peg() { cylinder(h = 6, r = 2, $fn = 16); }
translate([-12, 14, 0]) peg();
"""

failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what, flush=True)
    if not ok:
        failures.append(what)


class Page:
    def __init__(self, browser):
        self.b = browser

    def js(self, expr):
        return self.b.eval(expr)

    def idle(self):
        """Waits for the renders in flight and the image they give; the number of renders."""
        time.sleep(0.1)
        return self.js("r3dEditor.idle()")

    def state(self, expr):
        return self.js(f"(() => {{ const s = r3dEditor.state; return {expr}; }})()")

    def client_point(self, p):
        """Where world point p is on screen (CSS pixels of the page)."""
        return self.js(f"""(() => {{
          const f = r3dEditor.state.frame, [x, y] = project(f.camera, f.width, f.height, {json.dumps(p)});
          const r = document.getElementById('render').getBoundingClientRect();
          return [r.left + x * r.width / f.width, r.top + y * r.height / f.height];
        }})()""")

    def element_center(self, selector):
        return self.js(f"""(() => {{ const r = document.querySelector({json.dumps(selector)}).getBoundingClientRect();
          return [r.left + r.width / 2, r.top + r.height / 2]; }})()""")

    def click_menu(self, menu, item_selector):
        x, y = self.element_center(f'.menu[data-menu="{menu}"] .menu-title')
        self.b.click(x, y)
        visible = self.js(f"""getComputedStyle(document.querySelector('.menu[data-menu="{menu}"] .menu-items')).display""")
        x, y = self.element_center(f'.menu[data-menu="{menu}"] {item_selector}')
        self.b.click(x, y)
        return visible != "none"

    def source(self):
        return self.js("document.getElementById('source').value")

    def selected_lines(self):
        return self.js("[...document.querySelectorAll('#bands .sel')].map(d => +d.dataset.line)")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("render3d")
    ap.add_argument("--screenshot", help="where to write the screenshot for docs/editor.md")
    args = ap.parse_args()
    required = os.environ.get("R3D_REQUIRE_EDITOR_TESTS") == "1"
    chromium = cdp.find_chromium()
    if not chromium:
        print("chromium is not installed" + (" and R3D_REQUIRE_EDITOR_TESTS=1: failing" if required else ": skipped"))
        sys.exit(1 if required else 77)

    work = tempfile.mkdtemp(prefix="r3d-editor-page-")
    scene = os.path.join(work, "bracket.scad")
    with open(scene, "w") as f:
        f.write(SCENE)
    server = EditorServer(args.render3d, scene)
    browser = None
    status = None
    try:
        browser = cdp.Browser(server.url + "/", width=1280, height=720, chromium=chromium)
        run(Page(browser), server, scene, args.screenshot)
    finally:
        if browser:
            browser.close()
        status = server.stop()
        shutil.rmtree(work, ignore_errors=True)
    # Under the sanitizers (CI's second stage) a leak or an error report makes this non-zero.
    check(status == 0, f"Ctrl+C stops the server with status 0 (got {status})")
    print(f"{len(failures)} failure(s)" if failures else "all editor page checks passed")
    sys.exit(1 if failures else 0)


def wait_for(page, expr, timeout=30):
    deadline = time.time() + timeout
    while time.time() < deadline:
        if page.js(f"(() => {{ try {{ return !!({expr}); }} catch (e) {{ return false; }} }})()"):
            return True
        time.sleep(0.1)
    return False


def run(page, server, scene, screenshot):
    check(wait_for(page, "window.r3dEditor && r3dEditor.state.renders >= 1"), "the page loads and renders")
    page.idle()
    check(page.source() == SCENE, "the text pane holds the file")
    n = page.state("s.frame.statements.length")
    check(n == 4, f"four statements known ({n})")
    check(page.js("document.getElementById('render').naturalWidth") > 100, "the image is shown")
    errors = [e for e in page.b.events if e.get("method") == "Runtime.exceptionThrown"]
    check(not errors, f"no JavaScript errors while loading ({errors[:1]})")

    # Click the ball: the statement at line 6 is selected and highlighted.
    ball_centre = [32, 6, 5]
    x, y = page.client_point(ball_centre)
    page.b.click(x, y)
    page.idle()
    sel = page.state("s.selection")
    check(sel == SCENE.index("translate([32"), f"clicking the ball selects its statement (index {sel})")
    check(page.selected_lines() == [6], f"its line is highlighted ({page.selected_lines()})")
    inputs = page.js("[...document.querySelectorAll('#properties input')].map(i => i.title + '=' + i.value)")
    check("translate [0]=32" in inputs and "r=5" in inputs, f"the property panel shows its numbers ({inputs})")
    check(not page.js("document.getElementById('selection-box').hidden"), "a box marks the selection on the image")

    # Click the bracket: the whole difference() { ... } block (lines 2-5) is highlighted.
    x, y = page.client_point([3, 3, 4])
    page.b.click(x, y)
    page.idle()
    check(page.selected_lines() == [2, 3, 4, 5], f"clicking the bracket highlights lines 2-5 ({page.selected_lines()})")

    # Double click: the part under the mouse inside the statement, here the difference's cube
    # (line 3); a drag then moves that part only; Esc goes back out to the whole statement.
    page.b.double_click(x, y)
    page.idle()
    check(page.selected_lines() == [3], f"a double click on the bracket selects its cube, line 3 ({page.selected_lines()})")
    page.b.drag(x, y, x + 60, y, steps=6)
    page.idle()
    line3 = page.source().splitlines()[2]
    check(line3.startswith("  translate([") and line3.endswith("]) cube([20, 12, 4]);") and
          page.source().splitlines()[1] == "difference() {", f"dragging it moves the cube inside the difference ({line3!r})")
    check(page.state("s.frame.source") == page.source(), "and the moved part is rendered")
    page.b.key("Escape")
    check(page.selected_lines() == [2, 3, 4, 5], f"Esc selects the whole statement again ({page.selected_lines()})")
    page.b.key("z", modifiers=2)
    page.idle()
    check(page.source() == SCENE, "Ctrl+Z undoes the part's move")

    # A double click on a part a module makes selects it in the module's body, with a warning.
    x, y = page.client_point([-12, 14, 6])
    page.b.click(x, y)
    page.idle()
    check(page.selected_lines() == [9], f"a click on the peg selects its call, line 9 ({page.selected_lines()})")
    page.b.double_click(x, y)
    page.idle()
    status = page.js("document.getElementById('status').textContent")
    check(page.selected_lines() == [8] and "inside module peg" in status,
          f"a double click selects the cylinder in module peg, line 8 ({page.selected_lines()}, {status!r})")
    page.b.key("Escape")
    check(page.selected_lines() == [9], f"Esc goes back to the call that was clicked ({page.selected_lines()})")

    # Drag the post (cylinder at the origin) to the right: the source gains a translate.
    renders = page.idle()
    image_before = page.js("document.getElementById('render').src")
    x, y = page.client_point([0, 0, 14])
    page.js("r3dEditor.state.widths = []")
    # Halfway the mouse waits for the drag's own render, which a slow machine (the sanitizer
    # build) would otherwise never finish before the next move cancels it.
    b = page.b
    b.mouse("mouseMoved", x, y)
    b.mouse("mousePressed", x, y, buttons=1)
    time.sleep(0.3)  # the page asks the server what is under the mouse first
    for k in range(1, 11):
        b.mouse("mouseMoved", x + 12 * k, y, buttons=1)
        time.sleep(0.05)
        if k == 5:
            page.idle()
    b.mouse("mouseReleased", x + 120, y)
    page.idle()
    widths, full = page.state("s.widths"), page.state("s.displaySize[0]")
    check(widths and widths[-1] == full and any(abs(w - full / 2) <= 1 for w in widths[:-1]),
          f"while dragging the images are half size, then full ({widths}, pane {full})")
    src = page.source()
    moved = next((line for line in src.splitlines() if "cylinder(h = 14" in line), "")
    check(moved.startswith("translate([") and moved.endswith("cylinder(h = 14, r = 2.5, $fn = 32);"),
          f"dragging the post wrapped it in a translate ({moved!r})")
    try:
        vec = json.loads(moved[len("translate("):moved.index(")")])
    except ValueError:
        vec = [0, 0, 0]
    check(vec[0] > 2 and vec[2] == 0, f"moved along +x in the ground plane ({vec})")
    check(page.state("s.frame.source") == src, "the image was rendered from the edited text")
    check(page.idle() > renders and page.js("document.getElementById('render').src") != image_before,
          "and a new image is shown")
    bounds = page.state("s.frame.statements[2].bounds")
    check(abs(bounds["min"][0] - (vec[0] - 2.5)) < 1e-6, f"the post's bounds moved with it ({bounds['min']})")
    check(page.selected_lines() == [7], "the moved statement stays selected")

    # Drag it again: the existing translate is changed, not wrapped twice.
    x, y = page.client_point([vec[0], 0, 14])
    page.b.drag(x, y, x, y + 60, steps=6)
    page.idle()
    again = next((line for line in page.source().splitlines() if "cylinder(h = 14" in line), "")
    check(again.count("translate(") == 1 and again != moved, f"a second drag edits the same translate ({again!r})")

    # Undo (Edit menu) gives the first drag's text back.
    page.click_menu("edit", '[data-action="undo"]')
    page.idle()
    check(page.source() == src, "Edit > Undo restores the text before the second drag")

    # The property panel edits a number: the ball's radius.
    x, y = page.client_point(ball_centre)
    page.b.click(x, y)
    page.idle()
    page.js("""(() => { const i = [...document.querySelectorAll('#properties input')].find(i => i.title === 'r');
                       i.value = '7'; i.dispatchEvent(new Event('change')); })()""")
    page.idle()
    check("sphere(r = 7, $fn = 48)" in page.source(), "setting r in the property panel edits the text")
    ball = page.state("s.frame.statements[1].bounds")
    check(abs(ball["max"][2] - 12) < 0.05, f"and the ball is rendered bigger (top at {ball['max'][2]:.3f})")

    # The handle beside a number: dragged 2 pixels right, r goes up 2 grid steps; Ctrl+Z.
    hx, hy = page.element_center('#properties .scrub[data-call="1"][data-arg="0"]')
    page.b.drag(hx, hy, hx + 2, hy, steps=2)
    page.idle()
    check("sphere(r = 9, $fn = 48)" in page.source(), "dragging r's handle 2 pixels sets r = 9")
    page.b.key("z", modifiers=2)
    page.idle()
    check("sphere(r = 7, $fn = 48)" in page.source(), "Ctrl+Z: back to r = 7")

    # Arrow keys nudge the selection by one grid step (1 here: the scene is about 40 across).
    before_nudge = page.source()
    page.b.key("ArrowRight")
    page.b.key("PageUp")
    page.idle()
    check("translate([33, 6, 6]) sphere(r = 7" in page.source(), "ArrowRight and PageUp move the ball +x and +z by one step")
    page.b.key("z", modifiers=2)
    page.b.key("z", modifiers=2)
    page.idle()
    check(page.source() == before_nudge, "Ctrl+Z twice undoes both nudges")

    # Ctrl+drag turns an object about the vertical through its origin: the bracket (no
    # translate: the world origin) gets a rotate([0, 0, a]) in 5 degree steps.
    x, y = page.client_point([18, 10, 4])
    page.b.drag(x, y, x + 40, y + 60, steps=6, modifiers=2)
    page.idle()
    turned = page.source().splitlines()[1]
    angle = None
    if turned.startswith("rotate([0, 0, ") and turned.endswith("]) difference() {"):
        angle = float(turned[len("rotate([0, 0, "):-len("]) difference() {")])
    check(angle is not None and angle != 0 and angle % 5 == 0, f"Ctrl+drag turns the bracket ({turned!r})")
    check(page.state("s.frame.source") == page.source(), "and the turned bracket is rendered")
    page.b.key("z", modifiers=2)
    page.idle()
    check(page.source() == before_nudge, "Ctrl+Z undoes the turn")

    # Orbit: dragging the background turns the camera; the text stays.
    before = page.state("s.camera.eye")
    text = page.source()
    rect = page.js("(() => { const r = document.getElementById('render').getBoundingClientRect(); return [r.left, r.top]; })()")
    page.b.drag(rect[0] + 15, rect[1] + 15, rect[0] + 115, rect[1] + 45, steps=5)
    page.idle()
    after = page.state("s.camera.eye")
    check(after != before and page.source() == text, f"dragging the background orbits ({before} -> {after})")

    # Menus: Insert > Torus adds a statement after the selection and selects it.
    opened = page.click_menu("insert", 'button[data-insert^="torus"]')
    page.idle()
    torus = "torus(r1 = 8, r2 = 2);"
    check(opened, "the Insert menu drops down on click")
    check(torus in page.source(), "Insert > Torus adds a torus statement")
    check(page.state("s.frame.ok && s.frame.statements.length") == 5, "and it is rendered (five statements)")
    torus_line = page.source().splitlines().index(torus) + 1
    check(page.selected_lines() == [torus_line], f"the new statement is selected (line {torus_line})")

    # View > Top: a parallel top view.
    page.click_menu("view", '[data-projection="parallel"]')
    page.click_menu("view", '[data-view="top"]')
    page.idle()
    cam = page.state("s.camera")
    check(cam["projection"] == "parallel" and abs(cam["eye"][0] - cam["center"][0]) < 1e-6 and
          cam["eye"][2] > cam["center"][2], f"View > Parallel, Top: looking down ({cam['eye']})")
    # View > Wireframe: the shading asked for; a click inside an outline still selects.
    page.click_menu("view", '[data-shading="wireframe"]')
    page.idle()
    check(page.state("s.shading") == "wireframe" and
          page.js("document.querySelector('[data-shading=\"wireframe\"]').classList.contains('checked')"),
          "View > Wireframe is used and ticked")
    x, y = page.client_point([3, 3, 4])
    page.b.click(x, y)
    page.idle()
    check(page.selected_lines() == [2, 3, 4, 5], f"in wireframe a click selects the bracket ({page.selected_lines()})")
    page.click_menu("view", '[data-shading="phong"]')
    page.idle()

    # Select lists the statements that drew something; choosing one selects it.
    items = page.js("[...document.querySelectorAll('#select-items button')].map(b => b.textContent)")
    check(items == ["differenceline 2", "torusline 6", "translate sphereline 7", "translate cylinderline 8",
                    "translate pegline 10"], f"the Select menu lists the statements ({items})")
    page.click_menu("select", '#select-items button[data-line="6"]')
    page.idle()
    check(page.selected_lines() == [6], f"Select > torus selects line 6 ({page.selected_lines()})")

    # View > Axes ticks itself and is sent with the renders.
    page.click_menu("view", '[data-action="axes"]')
    page.idle()
    check(page.state("s.axes") and page.js("document.getElementById('axes-item').classList.contains('checked')"),
          "View > Axes is on and ticked")
    page.click_menu("view", '[data-action="axes"]')
    page.idle()

    # Help > Mouse and keys opens its dialog.
    page.click_menu("help", '[data-action="help"]')
    check(page.js("document.getElementById('help-dialog').open"), "Help > Mouse and keys opens the help")
    page.js("document.getElementById('help-dialog').close()")

    if screenshot:
        # The picture for docs/editor.md: the ball selected in an iso view.
        page.click_menu("view", '[data-projection="perspective"]')
        page.click_menu("view", '[data-view="iso"]')
        page.idle()
        x, y = page.client_point(ball_centre)
        page.b.click(x, y)
        page.idle()
        page.b.screenshot(screenshot)
        print(f"screenshot: {screenshot}")

    # File > Save writes the file.
    page.click_menu("file", '[data-action="save"]')
    wait_for(page, "!document.title.startsWith('●')", timeout=20)
    with open(scene) as f:
        on_disk = f.read()
    check(on_disk == page.source(), "File > Save writes the text to the file")
    check(not page.js("document.title").startswith("●"), "and the title no longer says unsaved")

    # Edit > Undo steps back over typing too: nudge, type, undo (the typing), undo (the nudge).
    x, y = page.client_point(ball_centre)
    page.b.click(x, y)
    page.idle()
    page.b.key("ArrowLeft")
    page.idle()
    nudged = page.source()
    page.js("""(() => { const t = document.getElementById('source'); t.value += '// typed\\n';
                       t.dispatchEvent(new Event('input')); })()""")
    wait_for(page, '!r3dEditor.state.typing', timeout=20)  # the pause after typing
    page.idle()
    typed = page.source()
    page.click_menu("edit", '[data-action="undo"]')
    page.idle()
    after_one = page.source()
    page.click_menu("edit", '[data-action="undo"]')
    page.idle()
    check(nudged != on_disk and typed == nudged + "// typed\n" and after_one == nudged and page.source() == on_disk,
          "Undo takes back the typing, then the nudge before it")
    page.click_menu("edit", '[data-action="redo"]')
    page.idle()
    check(page.source() == nudged, "Redo gives the nudge again")
    page.click_menu("edit", '[data-action="undo"]')
    page.idle()

    # Another program changes the file: the page (with nothing unsaved) follows it.
    outside = on_disk + "translate([0, -15, 0]) cube(3);\n"
    with open(scene, "w") as f:
        f.write(outside)
    check(wait_for(page, f"document.getElementById('source').value === {json.dumps(outside)}", timeout=10),
          "a change on disk is reloaded")
    page.idle()
    check(page.state("s.frame.source") == outside and page.state("s.frame.statements.length") == 6,
          "and rendered (six statements)")

    # An error: marked at its line in the gutter and the text, listed with file:line:col.
    page.js("""(() => { const t = document.getElementById('source');
                       t.value = t.value + 'cube(size = [1, 2, 3]) foo();\\nsphere(;\\n';
                       t.dispatchEvent(new Event('input')); })()""")
    wait_for(page, '!r3dEditor.state.typing', timeout=20)  # the pause after typing
    page.idle()
    bad_line = len(outside.splitlines()) + 2
    err = page.js("[...document.querySelectorAll('#diagnostics li.error')].map(l => l.textContent)")
    check(err and f":{bad_line}:" in err[0], f"the syntax error is listed at line {bad_line} ({err})")
    marked = page.js("[...document.querySelectorAll('#gutter div.err')].map(d => +d.textContent)")
    check(marked == [bad_line], f"the gutter marks line {bad_line} ({marked})")
    check(page.js("document.getElementById('render').classList.contains('stale')"), "the last good image is shown dimmed")
    inline = page.js(f"[...document.querySelectorAll('#bands .err')].map(d => [+d.dataset.line, d.textContent])")
    check(inline and inline[0][0] == bad_line and "expected" in inline[0][1], f"the message is shown at its line ({inline})")
    if screenshot:
        page.b.screenshot(screenshot.replace(".png", "-error.png"))
    # A camera() typed in the text wins over the view on screen, and so does a change to it.
    for eye in ([0, -80, 0], [80, 0, 10]):
        text = outside + f"camera(eye = {json.dumps(eye)}, center = [0, 0, 0]);\n"
        page.js(f"""(() => {{ const t = document.getElementById('source'); t.value = {json.dumps(text)};
                             t.dispatchEvent(new Event('input')); }})()""")
        wait_for(page, '!r3dEditor.state.typing', timeout=20)
        page.idle()
        got = page.state("s.camera.eye")
        check(page.state("s.frame.source") == text and all(abs(a - b) < 1e-9 for a, b in zip(got, eye)),
              f"camera(eye = {eye}) in the text is the view ({got})")

    errors = [e for e in page.b.events if e.get("method") == "Runtime.exceptionThrown"]
    check(not errors, f"no JavaScript errors ({[e['params']['exceptionDetails'].get('text') for e in errors[:2]]})")


if __name__ == "__main__":
    main()
