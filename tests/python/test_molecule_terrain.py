"""molecule(), terrain() and heightfield() through load_scene: one object per element colour,
exact terrain extents, smooth normals in the scene, and errors located in the data files."""
import numpy as np
import pytest

import render3d as r3d
from conftest import DATA

CAFFEINE = DATA / "molecules" / "sdf" / "caffeine.sdf"
VOLCANO = DATA / "terrain" / "volcano.asc"


def linear(rgb):
    return tuple(r3d.srgb_to_linear(((rgb >> s) & 255) / 255) for s in (16, 8, 0))


def test_molecule_objects_carry_element_colours(scad):
    if not CAFFEINE.exists():
        pytest.skip(f"{CAFFEINE} not found (set R3D_TEST_DATA_DIR)")
    scene = r3d.load_scene(scad(f'molecule(file="{CAFFEINE}", style="space_filling");'))
    colours = sorted(tuple(round(c, 5) for c in o.material.color[:3]) for o in scene.objects)
    expected = sorted(tuple(round(c, 5) for c in linear(rgb)) for rgb in (0x909090, 0x3050F8, 0xFF0D0D, 0xE8E8E8))
    assert colours == expected
    # Space filling: 24 spheres, none merged (each sphere keeps all its triangles).
    one = r3d.load_scene(scad(f'molecule(file="{DATA / "molecules" / "sdf" / "methane.sdf"}", style="space_filling", hydrogens=false);'))
    per_sphere = sum(o.mesh.triangle_count for o in one.objects)
    assert sum(o.mesh.triangle_count for o in scene.objects) == 24 * per_sphere
    img = r3d.render(scene, imgsize=(160, 120))
    assert (np.asarray(img)[..., 3] > 0).sum() > 2000


def test_terrain_size_and_normals(scad):
    if not VOLCANO.exists():
        pytest.skip(f"{VOLCANO} not found (set R3D_TEST_DATA_DIR)")
    scene = r3d.load_scene(scad(f'terrain(file="{VOLCANO}", size=[61, 87, 20]);'))
    (obj,) = scene.objects
    assert scene.bounds() == ((0, 0, 0), (61, 87, 20))
    assert obj.mesh.has_normals
    n = np.asarray(obj.mesh.normals)
    assert np.allclose(np.linalg.norm(n, axis=1), 1)


def test_heightfield_plane(scad):
    scene = r3d.load_scene(scad("heightfield(function(x, y) 3 + x + y, x=[-1, 1], y=[-1, 1], steps=8);"))
    assert scene.bounds() == ((-1, -1, 0), (1, 1, 5))


def test_errors_point_into_the_data_file(scad, tmp_path):
    (tmp_path / "bad.xyz").write_text("1\n\nC 0 zero 0\n")
    with pytest.raises(r3d.EvalError) as info:
        r3d.load_scene(scad('molecule(file="bad.xyz");'))
    assert info.value.file.endswith("bad.xyz") and (info.value.line, info.value.column) == (3, 5)
    (tmp_path / "bad.csv").write_text("1,2\n3\n")
    with pytest.raises(r3d.EvalError) as info:
        r3d.load_scene(scad('terrain(file="bad.csv");'))
    assert info.value.file.endswith("bad.csv") and info.value.line == 2
