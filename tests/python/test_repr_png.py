"""Image, Scene and Solid show themselves in Jupyter: _repr_png_ returns PNG file bytes."""
import pngfile
import render3d as r3d


def png_size(data):
    """(width, height, bit depth, colour type) of a whole PNG file's bytes."""
    assert isinstance(data, bytes)
    kinds = [kind for kind, _ in pngfile.chunks(data)]
    assert kinds[0] == b"IHDR" and kinds[-1] == b"IEND"
    return pngfile.header(data)


def test_image_repr_png(spot):
    img = r3d.render_file(spot, imgsize=(123, 45))
    assert png_size(img._repr_png_()) == (123, 45, 8, 6)  # 8-bit RGBA


def test_image_repr_png_is_what_write_image_writes(tmp_path, spot):
    img = r3d.render_file(spot, imgsize=(40, 30))
    r3d.write_image(img, tmp_path / "x.png")
    assert img._repr_png_() == (tmp_path / "x.png").read_bytes()


def test_scene_repr_png(spot):
    scene = r3d.load_scene(spot)
    assert png_size(scene._repr_png_())[:2] == (480, 360)


def test_solid_repr_png():
    assert png_size((r3d.cube(2, center=True) - r3d.sphere(1.3, fn=16))._repr_png_())[:2] == (480, 360)
