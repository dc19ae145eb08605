"""renderer="raytrace" from Python: the CLI's bytes, the rasterizer's values where both apply,
Material(reflect=, ior=) and Light(size=, samples=) checked as the language checks them."""
import numpy as np
import pytest

import render3d as r3d


def lit_quad(material):
    scene = r3d.Scene()
    scene.add(r3d.Mesh(np.array([[-5, -5, 0], [5, -5, 0], [5, 5, 0], [-5, 5, 0]], float),
                       np.array([[0, 1, 2], [0, 2, 3]])), material=material)
    scene.lights = [r3d.Light(direction=(0.5, 0, 0.8660254), shadows=False)]
    return scene


CAMERA = r3d.Camera(eye=(0, 0, 5), center=(0, 0, 0), up=(0, 1, 0))


def test_raytrace_matches_raster_on_a_lit_quad():
    scene = lit_quad(r3d.Material(color=(1, 1, 1), ambient=0, diffuse=1, specular=0))
    a = np.asarray(r3d.render(scene, imgsize=(16, 12), camera=CAMERA))
    b = np.asarray(r3d.render(scene, imgsize=(16, 12), camera=CAMERA, renderer="raytrace"))
    assert np.allclose(a[..., :3], 0.8660254, atol=1e-5)  # N.L for a light 30 degrees off the normal
    assert np.allclose(b, a, atol=1e-5)


def test_mirror_shows_reflect_times_the_background():
    scene = lit_quad(r3d.Material(color=(0, 0, 0), ambient=0, diffuse=0, specular=0, reflect=0.25))
    img = np.asarray(r3d.render(scene, imgsize=(8, 8), camera=CAMERA, renderer="raytrace",
                                background=(1.0, 0.5, 0.25)))
    assert np.allclose(img[4, 4, :3], 0.25 * np.array([1.0, 0.5, 0.25]), atol=1e-5)
    flat = np.asarray(r3d.render(scene, imgsize=(8, 8), camera=CAMERA, background=(1.0, 0.5, 0.25)))
    assert np.allclose(flat[4, 4, :3], 0, atol=1e-6)  # the rasterizer draws no reflection


def test_same_array_for_any_thread_count():
    scene = lit_quad(r3d.Material(reflect=0.3))
    scene.add(r3d.sphere(1), material=r3d.Material(alpha=0.2, ior=1.5))
    scene.lights = [r3d.Light(position=(2, -3, 6), size=1.0, samples=5)]
    cam = r3d.Camera(eye=(4, -5, 4), center=(0, 0, 0.5))
    runs = [np.asarray(r3d.render(scene, imgsize=(40, 30), camera=cam, renderer="raytrace", ao=4, threads=t))
            for t in (1, 2, 3)]
    assert all(np.array_equal(runs[0], r) for r in runs[1:])


def test_bad_values_raise():
    with pytest.raises(r3d.Error, match="ior"):
        r3d.Material(ior=0)
    with pytest.raises(r3d.Error, match="reflect"):
        r3d.Material(reflect=1.5)
    with pytest.raises(r3d.Error, match="samples"):
        r3d.Light(position=(0, 0, 1), size=1, samples=10 ** 6)
    with pytest.raises(r3d.Error, match="position"):
        r3d.Light(direction=(0, 0, 1), size=1)
    scene = lit_quad(r3d.Material())
    with pytest.raises(r3d.Error, match="renderer"):
        r3d.render(scene, imgsize=(8, 8), renderer="pathtracer")
    with pytest.raises(r3d.Error, match="max_depth"):
        r3d.render(scene, imgsize=(8, 8), renderer="raytrace", max_depth=10 ** 6)
