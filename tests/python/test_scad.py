"""Scenes in the language (.scad): load_scene and render_file go through the library's
load_scene_file, with -D style defines, $t, echo, warnings and located errors."""
import numpy as np
import pytest

import render3d as r3d

SCENE = """\
size = 10;
label = "box";
echo(label, size);
material(color=[0.2, 0.4, 0.9], shading="flat")
  difference() { cube(size, center=true); sphere(r=size*0.65, $fn=32); }
camera(eye=[30, -30, 20], center=[0, 0, 0], fov=40);
light(direction=[1, -1, 2], intensity=0.8);
"""


def test_scene_file_becomes_a_scene(scad, capsys):
    scene = r3d.load_scene(scad(SCENE))
    assert capsys.readouterr().out == 'ECHO: "box", 10\n'  # echo=None prints
    assert scene.camera.eye == (30, -30, 20) and scene.camera.fov == 40
    assert len(scene.lights) == 1 and scene.lights[0].intensity == pytest.approx(0.8)
    (obj,) = scene.objects
    # colour values in the language are sRGB, as OpenSCAD's color(); Material.color is linear
    assert obj.material.color == pytest.approx(tuple(r3d.srgb_to_linear(c) for c in (0.2, 0.4, 0.9)), rel=1e-5)
    assert obj.material.shading == "flat"
    assert scene.bounds() == ((-5, -5, -5), (5, 5, 5))
    assert obj.source[0].endswith("scene.scad") and obj.source[1] > 0


def test_defines_t_and_echo(scad):
    path = scad(SCENE + "echo(t=$t);\n")
    lines = []
    small = r3d.load_scene(path, defines={"size": 4, "label": 'say "hi"'}, t=0.5, echo=lines.append)
    assert small.bounds() == ((-2, -2, -2), (2, 2, 2))
    assert lines[0].startswith('ECHO: "say ') and lines[0].endswith('hi\"", 4') and lines[1] == "ECHO: t = 0.5"
    assert r3d.load_scene(path, defines=["size=2*3"], echo=False).bounds() == ((-3, -3, -3), (3, 3, 3))
    lines.clear()
    r3d.load_scene(path, defines={"size": [1, 2][1], "label": None}, echo=lines.append)
    assert lines[0] == "ECHO: undef, 2"
    with pytest.raises(ValueError, match="name=value"):
        r3d.load_scene(path, defines=["size"])


def test_render_file_of_a_scene_equals_render_of_load_scene(scad):
    path = scad(SCENE)
    a = r3d.render_file(path, imgsize=(80, 60), defines={"size": 6}, echo=False)
    b = r3d.render(r3d.load_scene(path, defines={"size": 6}, echo=False), imgsize=(80, 60))
    assert a == b


def test_parse_error_has_location(scad):
    path = scad("cube(1)\nx = ;\n", "bad.scad")
    with pytest.raises(r3d.ParseError) as info:
        r3d.load_scene(path)
    e = info.value
    assert (e.file, e.line, e.column) == (str(path), 2, 3)
    assert str(e).startswith(f"{path}:2:3: ")


def test_eval_error_has_location_and_trace(scad):
    path = scad("module a() { b(); }\nmodule b() { nope(); }\na();\n", "chain.scad")
    with pytest.raises(r3d.EvalError, match="unknown module 'nope'") as info:
        r3d.render_file(path, imgsize=(10, 10))
    e = info.value
    assert (e.file, e.line, e.column) == (str(path), 2, 14)
    assert list(e.notes) == [f"in module 'b' instantiated at {path}:1:14", f"in module 'a' instantiated at {path}:3:1"]
    assert str(e).splitlines()[1:] == ["note: " + n for n in e.notes]


def test_scene_warnings(scad):
    with pytest.warns(r3d.SceneWarning, match="cube\\(\\) has no parameter 'foo'"):
        r3d.load_scene(scad("cube(1, foo=2);\n"))


def test_scene_warning_has_location_and_trace(scad):
    path = scad("module m() cube(1, foo=2);\nm();\n", "warn.scad")
    with pytest.warns(r3d.SceneWarning) as record:
        r3d.load_scene(path)
    [w] = [r.message for r in record]
    assert (w.message, w.severity, w.file, w.line, w.column) == (
        "cube() has no parameter 'foo'", "warning", str(path), 1, 20)
    assert list(w.notes) == [f"in module 'm' instantiated at {path}:2:1"]
    assert str(w).splitlines() == [f"{path}:1:20: warning: cube() has no parameter 'foo'"] + \
        ["note: " + n for n in w.notes]


def test_missing_scene_file(tmp_path):
    with pytest.raises(r3d.IoError) as info:
        r3d.load_scene(tmp_path / "missing.scad")
    assert info.value.file == str(tmp_path / "missing.scad")


def test_scad_render_equals_cli(tmp_path, scad, cli):
    import subprocess
    path = scad(SCENE)
    out = tmp_path / "cli.exr"
    proc = subprocess.run([str(cli), str(path), "-o", str(out), "--imgsize", "120,90", "-D", "size=7", "--aa", "2"],
                          capture_output=True, text=True, timeout=120)
    if proc.returncode == 1 and "unknown scene format" in proc.stderr:
        pytest.skip("this CLI predates .scad scenes")
    assert proc.returncode == 0, proc.stderr
    img = r3d.render_file(path, imgsize=(120, 90), defines={"size": 7}, aa=2, echo=False)
    assert np.array_equal(np.asarray(img), np.asarray(r3d.read_image(out)))
