"""Bad input raises clear exceptions: ValueError for arrays and arguments, render3d.Error
subclasses with locations for library errors."""
import inspect

import numpy as np
import pytest

import render3d as r3d

V = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]]
F = [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]


@pytest.mark.parametrize("vertices,faces,match", [
    (np.zeros((4, 2)), F, r"vertices: expected shape \(N, 3\), got \(4, 2\)"),
    (np.zeros(12), F, r"vertices: expected shape \(N, 3\), got \(12,\)"),
    (np.zeros((2, 2, 3)), F, r"vertices: expected shape \(N, 3\), got \(2, 2, 3\)"),
    (V, [[0, 1]], r"faces: expected shape \(M, 3\), got \(1, 2\)"),
    (V, [[0, 1, 4]], r"faces: face 0 has vertex index 4, outside 0..3"),
    (V, [[0, 1, 2], [0, -1, 2]], r"faces: face 1 has vertex index -1, outside 0..3"),
    ([[0, 0, np.nan], [1, 0, 0], [0, 1, 0]], [[0, 1, 2]], r"vertices: row 0 is not finite"),
    ([[0, 0, 0], [1, 0, np.inf], [0, 1, 0]], [[0, 1, 2]], r"vertices: row 1 is not finite"),
    ([["a", "b", "c"]] * 3, [[0, 1, 2]], r"vertices: expected numbers, got dtype <U1"),
    (np.array([[0, 0, 0]] * 3, dtype=object), [[0, 1, 2]], r"vertices: expected numbers, got dtype object"),
    (np.ones((3, 3), dtype=bool), [[0, 1, 2]], r"vertices: expected numbers, got dtype bool"),
    (V, [["0", "1", "2"]], r"faces: expected numbers, got dtype <U1"),
    (V, [[0, 1, 2.5]], r"faces: expected integer vertex indices, got 2.5"),
    ([[0, 0, 0], [1, 0]], [[0, 1, 2]], r"vertices: cannot read as an array of numbers"),
])
def test_bad_mesh_arrays_raise_value_error(vertices, faces, match):
    with pytest.raises(ValueError, match=match):
        r3d.Mesh(vertices, faces)


def test_bad_normals():
    with pytest.raises(ValueError, match=r"normals: expected one per vertex \(4\), got 3"):
        r3d.Mesh(V, F, normals=np.ones((3, 3)))
    with pytest.raises(ValueError, match="normals: row 2 is not finite"):
        r3d.Mesh(V, F, normals=[[1, 0, 0], [1, 0, 0], [np.nan, 0, 0], [1, 0, 0]])


def test_value_errors_are_render3d_usage_errors():
    with pytest.raises(r3d.UsageError) as info:
        r3d.Mesh(np.zeros((4, 2)), F)
    assert isinstance(info.value, r3d.Error) and isinstance(info.value, ValueError)


@pytest.mark.parametrize("kwargs,match", [
    (dict(imgsize=(0, 10)), r"imgsize width: expected 1..65536, got 0"),
    (dict(imgsize=(10,)), r"imgsize: expected \(width, height\)"),
    (dict(imgsize=(10.5, 10)), r"imgsize width: expected an integer"),
    (dict(aa=0), r"aa: expected 1..16"),
    (dict(shading="toon"), r"shading: expected 'flat', 'gouraud', 'phong', 'wireframe' or 'hidden-line', got 'toon'"),
    (dict(aov="albedo"), r"aov: expected 'depth', 'id' or 'normal', got 'albedo'"),
    (dict(background="not a colour"), r"background: cannot read colour"),
    (dict(background=(1, 2)), r"background: expected a sequence of 3 numbers"),
    (dict(camera=(1, 2, 3)), r"camera: expected a Camera or"),
    (dict(view="sideways"), r"view: unknown view 'sideways'"),
    (dict(projection="fisheye"), r"projection: expected 'perspective' or 'parallel'"),
    (dict(fov=180), r"fov: expected degrees in \(0, 180\)"),
    (dict(threads=-1), r"threads: expected 0..65536"),
])
def test_bad_render_options(kwargs, match):
    scene = r3d.Scene()
    scene.add(r3d.Mesh(V, F))
    with pytest.raises(ValueError, match=match):
        r3d.render(scene, **kwargs)


def test_bad_plain_data():
    with pytest.raises(ValueError, match="eye: expected a sequence of 3 numbers"):
        r3d.Camera(eye=(1, 2))
    with pytest.raises(ValueError, match="eye and center must differ"):
        r3d.Camera(eye=(1, 1, 1), center=(1, 1, 1))
    with pytest.raises(ValueError, match="not both"):
        r3d.Light(direction=(0, 0, 1), position=(1, 2, 3))
    with pytest.raises(ValueError, match="shading"):
        r3d.Material(shading="cel")
    with pytest.raises(ValueError, match="expected finite numbers"):
        r3d.Material(color=(1, np.nan, 0))


def test_missing_file_is_io_error_with_file(tmp_path):
    missing = tmp_path / "nope.obj"
    for call in (r3d.load_scene, r3d.render_file, r3d.read_mesh, r3d.read_image):
        with pytest.raises(r3d.IoError) as info:
            call(missing)
        e = info.value
        assert e.file == str(missing), call
        assert (e.line, e.column) == (0, 0)
        assert "no such file" in str(e) and "no such file" in e.message
        assert isinstance(e, OSError) and isinstance(e, r3d.Error)


def test_unwritable_image_is_io_error(tmp_path):
    img = r3d.Image(2, 2)
    with pytest.raises(r3d.IoError, match="unsupported image format") as info:
        r3d.write_image(img, tmp_path / "x.bmpx")
    assert info.value.file == str(tmp_path / "x.bmpx")
    with pytest.raises(r3d.IoError):
        r3d.write_image(img, tmp_path / "no" / "such" / "dir" / "x.png")


def test_mesh_without_faces_is_geometry_error(tmp_path):
    path = tmp_path / "empty.off"
    path.write_text("OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n")
    with pytest.raises((r3d.GeometryError, r3d.IoError)):
        r3d.load_scene(path)


def test_geometry_error_points_at_the_python_line():
    line = inspect.currentframe().f_lineno + 2
    with pytest.raises(r3d.GeometryError) as info:
        r3d.polyhedron([(0, 0, 0), (1, 0, 0), (0, 1, 0)], [[0, 1, 7]])
    e = info.value
    assert "refers to point 7" in e.message
    assert (e.file, e.line) == (__file__, line)
    assert str(e).startswith(f"{__file__}:{line}: polyhedron: face 0 refers to point 7")


def test_csg_error_points_at_the_line_that_made_the_solid():
    line = inspect.currentframe().f_lineno + 1
    open_surface = r3d.Solid(r3d.Mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 2]]))
    with pytest.raises(r3d.GeometryError, match="not closed") as info:
        (open_surface - r3d.cube(0.5)).to_mesh()
    assert (info.value.file, info.value.line) == (__file__, line)


def test_error_classes():
    for cls in (r3d.ParseError, r3d.EvalError, r3d.GeometryError, r3d.IoError, r3d.UsageError):
        assert issubclass(cls, r3d.Error)
    assert issubclass(r3d.Error, Exception)
    e = r3d.ParseError("x")  # raisable from Python too, with the same attributes
    assert (e.file, e.line, e.column, tuple(e.notes)) == (None, 0, 0, ())
