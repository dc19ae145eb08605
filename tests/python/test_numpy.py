"""numpy round trips: meshes in and out, images as zero-copy arrays and through files."""
import numpy as np
import pytest

import render3d as r3d

TETRA_V = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]]
TETRA_F = [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]  # counter-clockwise from outside


@pytest.mark.parametrize("vdtype", [np.float64, np.float32, np.int32, np.int64, np.uint8])
@pytest.mark.parametrize("fdtype", [np.int32, np.int64, np.uint16, np.uint32, np.float64])
def test_mesh_round_trip(vdtype, fdtype):
    v = np.array(TETRA_V, dtype=vdtype)
    f = np.array(TETRA_F, dtype=fdtype)
    mesh = r3d.Mesh(v, f)
    assert mesh.vertices.shape == (4, 3) and mesh.vertices.dtype == np.float64
    assert mesh.faces.shape == (4, 3) and mesh.faces.dtype == np.uint32
    assert np.array_equal(mesh.vertices, v.astype(np.float64))
    assert np.array_equal(mesh.faces, f.astype(np.uint32))
    assert mesh.normals is None and not mesh.has_normals
    assert (mesh.vertex_count, mesh.triangle_count, len(mesh)) == (4, 4, 4)


def test_mesh_from_lists_and_non_contiguous_arrays():
    big = np.zeros((4, 6))
    big[:, ::2] = TETRA_V
    mesh = r3d.Mesh(big[:, ::2], np.array(TETRA_F).T.copy().T)  # strided input is fine
    assert np.array_equal(mesh.vertices, np.array(TETRA_V, dtype=float))
    assert r3d.Mesh(TETRA_V, TETRA_F).topology() == {"closed": True, "boundary_edges": 0, "rejected_faces": 0}


def test_mesh_arrays_are_read_only_views():
    mesh = r3d.Mesh(TETRA_V, TETRA_F)
    v = mesh.vertices
    assert not v.flags.writeable and not mesh.faces.flags.writeable
    with pytest.raises(ValueError):
        v[0, 0] = 5
    assert np.shares_memory(v, mesh.vertices)  # zero-copy: both views of the same buffer
    del mesh
    assert v[1, 0] == 1.0  # the view keeps the mesh alive


def test_mesh_normals_round_trip():
    n = np.array(TETRA_V, dtype=float) - 0.25
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    mesh = r3d.Mesh(TETRA_V, TETRA_F, normals=n.astype(np.float32))
    assert mesh.has_normals
    assert np.allclose(mesh.normals, n, atol=1e-7)
    smooth = r3d.Mesh(TETRA_V, TETRA_F).with_vertex_normals(180)
    assert smooth.normals.shape == (4, 3)
    assert np.allclose(np.linalg.norm(smooth.normals, axis=1), 1)


def test_mesh_bounds_transform_and_files(tmp_path):
    mesh = r3d.Mesh(TETRA_V, TETRA_F)
    assert mesh.bounds() == ((0, 0, 0), (1, 1, 1))
    moved = mesh.transformed([[2, 0, 0, 1], [0, 1, 0, 2], [0, 0, 1, 3], [0, 0, 0, 1]])
    assert moved.bounds() == ((1, 2, 3), (3, 3, 4))
    for ext in ("off", "ply", "obj", "stl"):
        path = tmp_path / f"t.{ext}"
        r3d.write_mesh(mesh, path)
        back = r3d.read_mesh(path)
        assert back.triangle_count == 4
        assert np.allclose(np.sort(back.vertices[back.faces].reshape(-1, 3), axis=0),
                           np.sort(mesh.vertices[mesh.faces].reshape(-1, 3), axis=0), atol=1e-6)


def test_scene_mesh_is_shared_read_only(spot):
    scene = r3d.load_scene(spot)
    mesh = scene.objects[0].mesh
    # 2930 vertices in the file, split where the texture coordinates have seams.
    assert mesh.vertices.shape == (3225, 3) and mesh.faces.shape == (5856, 3)
    assert mesh.uvs.shape == (3225, 2)
    assert int(mesh.faces.max()) < mesh.vertex_count


def test_image_is_a_zero_copy_float32_view():
    img = r3d.Image(5, 3)
    a = np.asarray(img)
    assert a.shape == (3, 5, 4) and a.dtype == np.float32 and img.shape == (3, 5, 4)
    a[1, 2] = (0.5, 0.25, 0.125, 1.0)
    b = np.asarray(img)
    assert np.shares_memory(a, b)
    assert tuple(b[1, 2]) == (0.5, 0.25, 0.125, 1.0)
    assert (img.width, img.height, img.channels) == (5, 3, 4)


def test_render_array_is_linear_premultiplied(spot):
    img = r3d.render_file(spot, imgsize=(64, 48), background="transparent")
    a = np.asarray(img)
    assert a.shape == (48, 64, 4) and a.dtype == np.float32
    assert a[0, 0].tolist() == [0, 0, 0, 0]           # transparent background
    assert (a[..., :3] <= a[..., 3:] + 1e-6).all()     # premultiplied: colour <= alpha
    assert np.asarray(img).base is not None            # a view, not a copy


def test_image_numpy_file_round_trip_exr(tmp_path):
    rng = np.random.default_rng(1)
    arr = rng.random((20, 30, 4), dtype=np.float32)
    arr[..., :3] *= arr[..., 3:]
    img = r3d.Image(arr)
    assert np.array_equal(np.asarray(img), arr)
    assert not np.shares_memory(np.asarray(img), arr)  # Image(array) copies
    r3d.write_image(img, tmp_path / "x.exr")
    back = r3d.read_image(tmp_path / "x.exr")
    assert back == img and np.array_equal(np.asarray(back), arr)


def test_image_numpy_file_round_trip_png(tmp_path, spot):
    img = r3d.render_file(spot, imgsize=(40, 30), background="transparent", aa=2)
    r3d.write_image(img, str(tmp_path / "x.png"))
    back = r3d.read_image(tmp_path / "x.png")
    assert back.shape == img.shape
    assert np.array_equal(back.to_uint8(), img.to_uint8())  # 8-bit codes survive exactly
    assert np.abs(np.asarray(back) - np.asarray(img)).max() < 0.01


def test_image_from_arrays_of_other_shapes():
    assert r3d.Image(np.zeros((4, 5), np.float32)).shape == (4, 5, 1)
    assert r3d.Image(np.ones((4, 5, 3))).shape == (4, 5, 3)  # float64 converted
    with pytest.raises(ValueError, match="channels"):
        r3d.Image(np.zeros((4, 5, 6), np.float32))
    with pytest.raises(ValueError, match="float"):
        r3d.Image(np.zeros((4, 5, 4), np.uint8))


def test_to_uint8_matches_srgb_encoding():
    arr = np.zeros((1, 3, 4), np.float32)
    arr[0, 0] = (0.0, 0.5, 1.0, 1.0)
    arr[0, 1] = (0.25, 0.25, 0.25, 0.5)   # premultiplied 0.5 grey at half opacity
    img = r3d.Image(arr)
    u = img.to_uint8()
    assert u.dtype == np.uint8 and u.shape == (1, 3, 4)
    assert u[0, 0].tolist() == [0, round(r3d.linear_to_srgb(0.5) * 255), 255, 255]
    assert u[0, 1].tolist() == [u[0, 0, 1]] * 3 + [128]   # straight alpha
    assert u[0, 2].tolist() == [0, 0, 0, 0]
