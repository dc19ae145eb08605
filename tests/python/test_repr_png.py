"""Image, Scene and Solid show themselves in Jupyter: _repr_png_ returns PNG file bytes."""
import struct
import zlib

import render3d as r3d


def png_size(data):
    assert isinstance(data, bytes)
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    length, kind = struct.unpack(">I4s", data[8:16])
    assert (length, kind) == (13, b"IHDR")
    width, height, depth, colour = struct.unpack(">IIBB", data[16:26])
    assert struct.unpack(">I", data[29:33])[0] == zlib.crc32(data[12:29])  # the IHDR CRC
    assert data[-8:-4] == b"IEND"
    return width, height, depth, colour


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
