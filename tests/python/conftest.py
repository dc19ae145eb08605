"""Shared fixtures of the Python tests: the module, the shared test meshes and the CLI."""
import os
import pathlib
import sys

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
DATA = pathlib.Path(os.environ.get("R3D_TEST_DATA_DIR", REPO.parent / "shared" / "data"))
SPOT = DATA / "meshes" / "spot" / "spot_triangulated.obj"
sys.path.insert(0, str(REPO / "tests"))  # pngfile, shared with the CLI and editor tests


def pytest_sessionstart(session):
    # Run under CTest without the module installed: report "skipped" (exit 77), not a failure.
    try:
        import render3d  # noqa: F401
    except ImportError as e:
        print(f"render3d is not installed in this Python ({e}); pip install ./bindings/python")
        pytest.exit("render3d not installed", returncode=77)


@pytest.fixture(scope="session")
def spot():
    if not SPOT.exists():
        pytest.skip(f"test mesh {SPOT} not found (set R3D_TEST_DATA_DIR)")
    return SPOT


@pytest.fixture
def scad(tmp_path):
    """write(text, name="scene.scad") -> the path of a scene file holding text."""
    def write(text, name="scene.scad"):
        path = tmp_path / name
        path.write_text(text)
        return path
    return write


def _find_cli():
    """$R3D_CLI (CTest passes the build's own), else the most recently built CLI in the tree."""
    if os.environ.get("R3D_CLI"):
        return pathlib.Path(os.environ["R3D_CLI"])
    found = [p for p in (REPO / "build" / "apps" / "render3d" / "render3d",
                         REPO / "build-dev" / "apps" / "render3d" / "render3d") if p.exists()]
    return max(found, key=lambda p: p.stat().st_mtime) if found else None


@pytest.fixture(scope="session")
def cli():
    path = _find_cli()
    if path is None or not path.exists():
        pytest.skip("no render3d CLI built (set R3D_CLI or build the render3d_cli target)")
    return path
