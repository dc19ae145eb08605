"""The module renders exactly what the CLI renders: same input, same options, same pixels."""
import subprocess

import numpy as np
import pytest

import render3d as r3d

# (CLI arguments, the same options as keywords)
CASES = [
    (["--imgsize", "160,120"], dict(imgsize=(160, 120))),
    (["--imgsize", "200,150", "--shading", "flat", "--aa", "2"],
     dict(imgsize=(200, 150), shading="flat", aa=2)),
    (["--imgsize", "120,160", "--shading", "gouraud", "--background", "transparent",
      "--camera", "2,-3,1.5,0,0,0.2"],
     dict(imgsize=(120, 160), shading="gouraud", background="transparent", camera=(2, -3, 1.5, 0, 0, 0.2))),
    (["--imgsize", "150,100", "--view", "front", "--projection", "parallel", "--background", "0.2,0.3,0.4"],
     dict(imgsize=(150, 100), view="front", projection="parallel", background=(0.2, 0.3, 0.4))),
    (["--imgsize", "128,96", "--shading", "wireframe", "--threads", "1"],
     dict(imgsize=(128, 96), shading="wireframe", threads=1)),
]


def run_cli(cli, *args):
    subprocess.run([str(cli), *map(str, args)], check=True, capture_output=True, timeout=120)


@pytest.mark.parametrize("args,kwargs", CASES, ids=[" ".join(c[0]) for c in CASES])
def test_render_file_equals_cli_exr(tmp_path, cli, spot, args, kwargs):
    out = tmp_path / "cli.exr"
    run_cli(cli, spot, "-o", out, *args)
    expected = np.asarray(r3d.read_image(out))
    actual = np.asarray(r3d.render_file(spot, **kwargs))
    assert actual.shape == expected.shape
    assert np.array_equal(actual, expected), f"max difference {np.abs(actual - expected).max()}"


@pytest.mark.parametrize("args,kwargs", CASES[:3], ids=[" ".join(c[0]) for c in CASES[:3]])
def test_to_uint8_equals_cli_png(tmp_path, cli, spot, args, kwargs):
    out = tmp_path / "cli.png"
    run_cli(cli, spot, "-o", out, *args)
    # The PNG's 8-bit codes, read without colour conversion.
    codes = np.asarray(r3d.read_data_image(out)).astype(np.uint8)
    img = r3d.render_file(spot, **kwargs)
    assert np.array_equal(img.to_uint8(), codes)


def test_scene_render_equals_cli(tmp_path, cli, spot):
    """load_scene + render (the two-step path) equals the CLI too."""
    out = tmp_path / "cli.exr"
    run_cli(cli, spot, "-o", out, "--imgsize", "96,72", "--aa", "3")
    scene = r3d.load_scene(spot)
    assert np.array_equal(np.asarray(r3d.render(scene, imgsize=(96, 72), aa=3)), np.asarray(r3d.read_image(out)))


def test_aovs_equal_cli(tmp_path, cli, spot):
    depth, ids, normal = tmp_path / "depth.exr", tmp_path / "id.png", tmp_path / "normal.exr"
    run_cli(cli, spot, "-o", tmp_path / "c.png", "--imgsize", "80,60", "--aov", f"depth={depth},id={ids},normal={normal}")
    got = r3d.render_file(spot, imgsize=(80, 60), aov=["depth", "id", "normal"])
    assert np.array_equal(got["depth"], np.asarray(r3d.read_data_image(depth))[:, :, 0])
    assert np.array_equal(got["id"], np.asarray(r3d.read_data_image(ids))[:, :, 0])
    assert np.array_equal(got["normal"], np.asarray(r3d.read_data_image(normal)))


def test_compare_equals_cli_diff(tmp_path, cli, spot):
    a, b = tmp_path / "a.png", tmp_path / "b.png"
    run_cli(cli, spot, "-o", a, "--imgsize", "100,80")
    run_cli(cli, spot, "-o", b, "--imgsize", "100,80", "--shading", "flat")
    proc = subprocess.run([str(cli), "diff", str(a), str(b), "--json"], capture_output=True, text=True)
    result = r3d.compare(r3d.read_image(a), r3d.read_image(b))
    assert proc.stdout.strip() == result.json()
    assert (proc.returncode == 0) == result.passed == bool(result)
