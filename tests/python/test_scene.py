"""Scenes, plain data, render options and AOVs, CSG solids, compare."""
import numpy as np
import pytest

import render3d as r3d

CUBE = r3d.cube(2, center=True)


def cube_scene(**material):
    scene = r3d.Scene()
    scene.add(CUBE, material=r3d.Material(**material) if material else None)
    return scene


def test_plain_data_round_trips():
    cam = r3d.Camera(eye=(3, -3, 2), center=(0, 0, 0.5), up=(0, 0, 1), fov=30, projection="parallel")
    assert (cam.eye, cam.center, cam.fov, cam.projection) == ((3, -3, 2), (0, 0, 0.5), 30, "parallel")
    cam.fov = 50
    assert cam.fov == 50 and cam.distance == pytest.approx(np.linalg.norm([3, -3, 1.5]))
    assert r3d.Camera.from_values([1, 2, 3, 0, 0, 0]).eye == (1, 2, 3)
    light = r3d.Light(position=(1, 2, 3), color=(1, 0.5, 0.25), intensity=2, shadows=False)
    assert (light.kind, light.position, light.color, light.intensity, light.shadows) == \
        ("point", (1, 2, 3), (1, 0.5, 0.25), 2, False)
    assert r3d.Light(direction=(0, 1, 0)).kind == "directional"
    mat = r3d.Material(color=(1, 0.5, 0.25), alpha=0.5, ambient=0.2, shininess=8, shading="flat")
    assert mat.color == (1, 0.5, 0.25) and mat.alpha == 0.5 and mat.shading == "flat"
    assert mat.ambient == pytest.approx(0.2) and mat.shininess == 8
    assert r3d.Material(color="red").color == (1, 0, 0)
    assert r3d.Material(color=(0, 0, 1, 0.25)).alpha == 0.25


def test_scene_objects_camera_lights():
    scene = r3d.Scene()
    assert len(scene) == 0 and scene.camera is None and scene.lights == [] and scene.bounds() is None
    obj = scene.add(r3d.Mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 2]]), name="tri")
    assert obj.name == "tri" and obj.two_sided  # an open surface is drawn from both sides
    objs = scene.add(CUBE, material=r3d.Material(color=(0, 1, 0)), name="box")
    assert len(objs) == 1 and not objs[0].two_sided and objs[0].name == "box"
    assert [o.name for o in scene.objects] == ["tri", "box"]
    scene.objects[1].material = r3d.Material(color=(0, 0, 1))  # Object is a view: writes go to the scene
    assert scene.objects[1].material.color == (0, 0, 1)
    scene.camera = r3d.Camera(eye=(5, -5, 5))
    scene.lights = [r3d.Light(direction=(1, 0, 0))]
    assert scene.camera.eye == (5, -5, 5) and len(scene.lights) == 1
    assert scene.bounds() == ((-1, -1, -1), (1, 1, 1))


def test_lights_and_materials_change_the_render():
    base = r3d.render(cube_scene(), imgsize=(64, 48))
    red = r3d.render(cube_scene(color=(1, 0, 0)), imgsize=(64, 48))
    lit = cube_scene()
    lit.lights = [r3d.Light(direction=(0, 0, 1), intensity=0.5)]
    assert base != red and base != r3d.render(lit, imgsize=(64, 48))
    centre = np.asarray(red)[24, 32]
    assert centre[0] > 0.1 and centre[1] < 1e-3 and centre[2] < 1e-3  # red (plus a trace of white specular)


def test_background_and_camera_options():
    scene = cube_scene()
    img = np.asarray(r3d.render(scene, imgsize=(40, 30), background=(0.25, 0.5, 1.0)))
    assert img[0, 0].tolist() == [0.25, 0.5, 1.0, 1.0]
    default = np.asarray(r3d.render(scene, imgsize=(40, 30)))
    assert default[0, 0].tolist() == pytest.approx([1.0, 1.0, 0.7913, 1.0])  # OpenSCAD's #ffffe5, linear
    top = r3d.render(scene, imgsize=(40, 30), camera=r3d.Camera(eye=(0, 0, 10), up=(0, 1, 0)))
    assert top == r3d.render(scene, imgsize=(40, 30), camera=(0, 0, 10, 0, 0, 0, 0, 1, 0))
    assert r3d.render(scene, imgsize=(40, 30), threads=1) == r3d.render(scene, imgsize=(40, 30), threads=3)
    for s in ("flat", "gouraud", "phong", "wireframe", "hidden-line"):
        assert r3d.render(scene, imgsize=(20, 20), shading=s).shape == (20, 20, 4)
    # shadows= is accepted for every light, the default light included
    assert r3d.render(scene, imgsize=(20, 20), shadows=False).shape == (20, 20, 4)


def test_aovs():
    scene = cube_scene()
    depth = r3d.render(scene, imgsize=(40, 30), aov="depth")
    ids = r3d.render(scene, imgsize=(40, 30), aov="id")
    normal = r3d.render(scene, imgsize=(40, 30), aov="normal")
    assert depth.shape == (30, 40) and depth.dtype == np.float32
    assert ids.shape == (30, 40) and ids.dtype == np.float32
    assert normal.shape == (30, 40, 3) and normal.dtype == np.float32
    assert np.isinf(depth[0, 0]) and ids[0, 0] == 0 and normal[0, 0].tolist() == [0, 0, 0]
    assert ids[15, 20] == 1 and 0 < depth[15, 20] < np.inf
    assert np.linalg.norm(normal[15, 20]) == pytest.approx(1, abs=1e-5)
    both = r3d.render(scene, imgsize=(40, 30), aov=("depth", "id"))
    assert set(both) == {"color", "depth", "id"} and isinstance(both["color"], r3d.Image)
    assert np.array_equal(both["depth"], depth)


def test_csg_operators():
    a, b = r3d.cube(2, center=True), r3d.sphere(1.3, fn=32)
    for solid, name in ((a - b, "difference"), (a + b, "union"), (a * b, "intersection")):
        assert solid.name == name
        mesh = solid.to_mesh()
        assert mesh.triangle_count > 0 and mesh.topology()["closed"]
    lo, hi = (a * b).to_mesh().bounds()
    assert np.allclose(lo, -1) and np.allclose(hi, 1)  # the sphere pokes out of the cube: clipped
    assert np.allclose((a - b).to_mesh().bounds(), ((-1, -1, -1), (1, 1, 1)))
    assert r3d.union(a, b.translate((5, 0, 0))).to_mesh().bounds()[1][0] == pytest.approx(6.3, abs=0.05)
    moved = r3d.cube(1).translate((1, 2, 3)).rotate((0, 0, 90)).scale(2)
    assert np.allclose(moved.to_mesh().bounds(), ((-6, 2, 6), (-4, 4, 8)))
    assert np.allclose(r3d.cube(1).mirror((1, 0, 0)).to_mesh().bounds(), ((-1, 0, 0), (0, 1, 1)))
    cyl = r3d.cylinder(h=2, r1=1, r2=0.5, center=True, fn=12).to_mesh()
    assert np.allclose(cyl.bounds(), ((-1, -1, -1), (1, 1, 1)))  # 12 fragments: one every 30 degrees


def test_sphere_tessellation_follows_openscad():
    # OpenSCAD: $fn=8 sphere -> 8 fragments, 4 rings -> 32 vertices
    assert r3d.sphere(1, fn=8).to_mesh().vertex_count == 32
    # default $fa=12, $fs=2 at r=10 -> 30 fragments, 15 rings
    assert r3d.sphere(10).to_mesh().vertex_count == 30 * 15


def test_csg_colours_become_objects():
    solid = r3d.cube(2).color((1, 0, 0)) + r3d.cube(1).translate((3, 0, 0)).color("blue")
    parts = solid.parts()
    assert sorted(m.color for _, m in parts) == [(0, 0, 1), (1, 0, 0)]
    scene = r3d.Scene()
    objs = scene.add(solid)
    assert len(objs) == 2 and len(scene) == 2
    assert objs[0].source is not None and objs[0].source[0] == __file__


def test_polyhedron():
    pts = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
    faces = [[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]]  # OpenSCAD winding: clockwise from outside
    mesh = r3d.polyhedron(pts, faces).to_mesh()
    assert mesh.triangle_count == 4 and mesh.topology()["closed"]


def test_compare():
    scene = r3d.Scene()
    scene.add(r3d.sphere(1, fn=24))
    a = r3d.render(scene, imgsize=(60, 40))
    b = r3d.render(scene, imgsize=(60, 40), shading="flat")
    same = r3d.compare(a, a)
    assert same and same.passed and same.failed == 0 and same.pixels == 2400
    diff = r3d.compare(a, b)
    d = diff.to_dict()
    assert set(d) >= {"pixels", "compared", "failed", "coverage_mismatch", "masked", "mean_error", "rms_error",
                      "max_error", "psnr", "max_x", "max_y", "passed"}
    assert not diff.passed and d["failed"] > 0 and d["max_error"] > 2 / 255
    assert diff.diff.shape[:2] == (40, 60)
    assert r3d.compare(a, b, threshold=1.0).passed
    ids = r3d.render(scene, imgsize=(60, 40), aov="id")
    masked = r3d.compare(a, b, ids=ids)
    assert masked.masked > 0
    with pytest.raises(ValueError, match="differ in size"):
        r3d.compare(a, r3d.Image(10, 10))


def test_load_scene_warnings(tmp_path):
    # A degenerate face (a repeated vertex) is dropped, with a warning.
    path = tmp_path / "bad.off"
    path.write_text("OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 0 1\n3 0 1 3\n")
    with pytest.warns(r3d.SceneWarning, match="1 faces could not be used"):
        scene = r3d.load_scene(path)
    assert scene.objects[0].mesh.triangle_count == 2
    with pytest.warns(r3d.SceneWarning):
        r3d.render_file(path, imgsize=(8, 8))


def test_operators_with_other_types():
    assert (r3d.Image(2, 2) == 5) is False and r3d.Image(2, 2) != "x"
    with pytest.raises(TypeError):
        r3d.cube(1) + 1
