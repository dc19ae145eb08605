"""Shadows and stereo through the Python module, against the CLI's own output."""
import subprocess

import numpy as np
import pytest
import render3d as r3d

SCENE = """
camera(eye=[7, -9, 6], center=[0, 0, 0.8], fov=40);
light(direction=[-1, -0.6, 2.2]);
$fn = 32;
translate([-5, -5, -0.5]) cube([10, 10, 0.5]);
translate([0, 0, 1.8]) sphere(1.2);
"""


@pytest.fixture()
def scene_file(tmp_path):
    p = tmp_path / "ball.scad"
    p.write_text(SCENE)
    return p


def test_shadows_follow_the_lights_and_the_switch(scene_file):
    default = np.asarray(r3d.render_file(scene_file, imgsize=(64, 48)))
    on = np.asarray(r3d.render_file(scene_file, imgsize=(64, 48), shadows=True))
    off = np.asarray(r3d.render_file(scene_file, imgsize=(64, 48), shadows=False))
    assert np.array_equal(default, on)  # a scene's light() casts shadows by default
    assert not np.array_equal(on, off)
    assert (on[..., :3] <= off[..., :3] + 1e-7).all()  # shadows only ever darken
    assert (off[..., :3] - on[..., :3]).max() > 0.2


def test_stereo_matches_the_cli(scene_file, tmp_path, cli):
    sbs = r3d.render_file(scene_file, imgsize=(64, 48), stereo="side-by-side", eye_separation=0.5)
    assert sbs.shape == (48, 128, 4)
    ana = r3d.render_file(scene_file, imgsize=(64, 48), stereo="anaglyph")
    assert ana.shape == (48, 64, 4)
    a = np.asarray(ana)
    assert np.array_equal(a[..., 1], a[..., 2])
    out = tmp_path / "cli.exr"
    subprocess.run([str(cli), str(scene_file), "-o", str(out), "--imgsize", "64,48", "--stereo", "anaglyph"],
                   check=True, capture_output=True, timeout=120)
    assert np.array_equal(np.asarray(r3d.read_image(out)), a)
    with pytest.raises(r3d.Error):
        r3d.render_file(scene_file, imgsize=(64, 48), stereo="3d")
    with pytest.raises(r3d.Error):
        r3d.render_file(scene_file, imgsize=(64, 48), eye_separation=1.0)


def test_vanishing_camera_matches_the_scene_language(tmp_path):
    scad = tmp_path / "box.scad"
    scad.write_text("camera(eye=[1, -1.2, 0.9], vanishing=[30, -30, 25]);\ncube([4, 3, 5]);\n")
    from_file = np.asarray(r3d.render_file(scad, imgsize=(80, 60)))
    cam = r3d.Camera(eye=(1, -1.2, 0.9), vanishing=(30, -30, 25))
    assert cam.vanishing == (30, -30, 25)
    scene = r3d.load_scene(scad)
    from_camera = np.asarray(r3d.render(scene, imgsize=(80, 60), camera=cam))
    assert np.array_equal(from_file, from_camera)
    plain = np.asarray(r3d.render(scene, imgsize=(80, 60), camera=r3d.Camera(eye=(1, -1.2, 0.9))))
    assert not np.array_equal(from_file, plain)


def test_axes_keyword_and_statement(tmp_path):
    scad = tmp_path / "cube.scad"
    scad.write_text("cube(2);\n")
    plain = np.asarray(r3d.render_file(scad, imgsize=(80, 60)))
    axes = np.asarray(r3d.render_file(scad, imgsize=(80, 60), axes=True))
    assert not np.array_equal(plain, axes)
    red = (axes[..., 0] == 1) & (axes[..., 1] == 0) & (axes[..., 2] == 0)
    assert red.sum() > 10
    scad2 = tmp_path / "cube_axes.scad"
    scad2.write_text("cube(2);\naxes(3);\n")
    assert (np.asarray(r3d.render_file(scad2, imgsize=(80, 60)))[..., 2] == 1).sum() > 10


def test_material_alpha_shows_what_is_behind(tmp_path, cli):
    # A see-through square (Material alpha 0.4) over an opaque one, lit straight on: POV-Ray's
    # transmit weights, 0.4 * front + 0.6 * back, the same path as the language's alpha.
    def square(z):
        return r3d.Mesh([[-5, -5, z], [5, -5, z], [5, 5, z], [-5, 5, z]], [[0, 1, 2], [0, 2, 3]])

    def lambert(color, alpha=None):
        return r3d.Material(color=color, alpha=alpha, ambient=0, diffuse=1, specular=0)

    scene = r3d.Scene()
    scene.add(square(0), material=lambert((0.2, 0.5, 0.7)))
    scene.add(square(1), material=lambert((0.8, 0.4, 0.2), alpha=0.4))
    scene.lights = [r3d.Light(direction=(0, 0, 1), shadows=False)]
    cam = r3d.Camera(eye=(0, 0, 10), up=(0, 1, 0), projection="parallel")
    img = np.asarray(r3d.render(scene, imgsize=(8, 8), camera=cam, threads=1))
    assert img[4, 4, :3] == pytest.approx([0.4 * f + 0.6 * b for f, b in zip((0.8, 0.4, 0.2), (0.2, 0.5, 0.7))], abs=1e-6)
    assert np.array_equal(img, np.asarray(r3d.render(scene, imgsize=(8, 8), camera=cam, threads=3)))
    # A see-through cube before a sphere, from a file: the sphere shows through, as in the CLI.
    scad = tmp_path / "glass.scad"
    scad.write_text("camera(eye=[0, -10, 0], center=[0, 0, 0], fov=30);\nlight(direction=[0, -1, 0.3]);\n"
                    "color(\"red\") translate([0, 3, 0]) sphere(1.5, $fn=48);\ncolor(\"white\", 0.4) cube(2, center=true);\n")
    glass = np.asarray(r3d.render_file(scad, imgsize=(64, 48), background=(0, 0, 0)))
    centre = glass[24, 32]
    assert centre[0] > centre[1] + 0.1  # red behind the white cube
    out = tmp_path / "cli.exr"
    subprocess.run([str(cli), str(scad), "-o", str(out), "--imgsize", "64,48", "--background", "black"],
                   check=True, capture_output=True, timeout=120)
    assert np.array_equal(np.asarray(r3d.read_image(out)), glass)


def test_material_texture_from_an_array_and_a_file(tmp_path, cli):
    # A 2 x 2 array texture (linear values, row 0 the top) on a unit square with uvs, clamped:
    # each corner pixel of a top view shows its texel; the same texture placed by the planar
    # mapping (no uvs) gives the same pixels; and a file texture matches the CLI's --texture.
    texels = np.array([[[0.9, 0.1, 0.1], [0.1, 0.9, 0.1]], [[0.1, 0.1, 0.9], [0.9, 0.9, 0.1]]], dtype=np.float32)
    corners = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]
    square = r3d.Mesh(corners, [[0, 1, 2], [0, 2, 3]], uvs=[[0, 0], [1, 0], [1, 1], [0, 1]])
    assert square.uvs.shape == (4, 2)
    cam = r3d.Camera(eye=(0.5, 0.5, 10), center=(0.5, 0.5, 0), up=(0, 1, 0), projection="parallel", view_height=1)

    def top_view(mesh, texture):
        scene = r3d.Scene()
        scene.add(mesh, material=r3d.Material(texture=texture, ambient=0, diffuse=1, specular=0))
        scene.lights = [r3d.Light(direction=(0, 0, 1), shadows=False)]
        return np.asarray(r3d.render(scene, imgsize=(8, 8), camera=cam, threads=1))

    uv = top_view(square, r3d.Texture(texels, wrap="clamp"))
    for (y, x), (row, col) in {(0, 0): (0, 0), (0, 7): (0, 1), (7, 0): (1, 0), (7, 7): (1, 1)}.items():
        assert uv[y, x, :3] == pytest.approx(texels[row, col], abs=1e-5)
    plain = r3d.Mesh(corners, [[0, 1, 2], [0, 2, 3]])
    planar = top_view(plain, r3d.Texture(texels, mapping="planar", wrap="clamp"))
    assert np.allclose(planar, uv, atol=1e-5)
    assert r3d.Material(texture=r3d.Texture.checker(size=2)).texture.mapping == "planar"
    with pytest.raises(r3d.IoError):
        r3d.Texture(tmp_path / "missing.png")
    with pytest.raises(ValueError):
        r3d.Texture(texels, mapping="conical")
    # A file texture on an OBJ's vt, as the CLI draws it with --texture.
    obj = tmp_path / "square.obj"
    obj.write_text("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3 4/4\n")
    png = tmp_path / "t.png"
    r3d.write_image(r3d.Image(np.dstack([texels, np.ones((2, 2, 1), np.float32)])), png)
    scene = r3d.load_scene(obj)
    scene.objects[0].material = r3d.Material(texture=png)
    mine = np.asarray(r3d.render(scene, imgsize=(32, 24), threads=1))
    out = tmp_path / "cli.exr"
    subprocess.run([str(cli), str(obj), "-o", str(out), "--imgsize", "32,24", "--texture", str(png)],
                   check=True, capture_output=True, timeout=120)
    assert np.array_equal(np.asarray(r3d.read_image(out)), mine)


def test_texture_filter_in_both_renderers():
    # filter: the default looks over each sample's footprint; 'closest' picks one texel, so a
    # 2 x 2 texture magnified on a square shows hard texel edges, 'bilinear' ramps between them.
    texels = np.array([[[1, 0, 0], [0, 1, 0]], [[0, 0, 1], [1, 1, 0]]], dtype=np.float32)
    square = r3d.Mesh([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], [[0, 1, 2], [0, 2, 3]],
                      uvs=[[0, 0], [1, 0], [1, 1], [0, 1]])
    cam = r3d.Camera(eye=(0.5, 0.5, 10), center=(0.5, 0.5, 0), up=(0, 1, 0), projection="parallel", view_height=1)
    assert r3d.Texture(texels).filter == "anisotropic"

    def top_view(texture, **kw):
        scene = r3d.Scene()
        scene.add(square, material=r3d.Material(texture=texture, ambient=0, diffuse=1, specular=0))
        scene.lights = [r3d.Light(direction=(0, 0, 1), shadows=False)]
        return np.asarray(r3d.render(scene, imgsize=(16, 16), camera=cam, threads=1, **kw))

    closest = top_view(r3d.Texture(texels, wrap="clamp", filter="closest"))
    bilinear = top_view(r3d.Texture(texels, wrap="clamp", filter="bilinear"))
    # Closest: the top-left quarter is all texel (0, 0); bilinear blends towards (0, 1) near the middle.
    assert np.allclose(closest[:8, :8, :3], texels[0, 0], atol=1e-5)
    assert bilinear[4, 7, 1] > 0.05 and closest[4, 7, 1] < 1e-5
    with pytest.raises(ValueError, match="filter"):
        r3d.Texture(texels, filter="fuzzy")
    # The ray tracer looks up the same texels with the same footprints (its ray differentials
    # are the next samples' rays), so it draws the same picture.
    for filt in ("closest", "bilinear", "anisotropic"):
        texture = r3d.Texture(texels, wrap="clamp", filter=filt)
        assert np.allclose(top_view(texture, renderer="raytrace"), top_view(texture), atol=1e-4), filt
