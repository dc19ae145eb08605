"""The quick start in docs/python.md runs as written: its ```python blocks, in order, in one
namespace, in an empty folder."""
import pathlib
import re

from conftest import REPO

DOC = REPO / "docs" / "python.md"


def python_blocks(text):
    return re.findall(r"^```python\n(.*?)^```", text, flags=re.S | re.M)


def test_quick_start_runs(tmp_path, monkeypatch, capsys):
    blocks = python_blocks(DOC.read_text())
    assert len(blocks) >= 5
    monkeypatch.chdir(tmp_path)
    namespace = {"__name__": "__quickstart__"}
    for i, block in enumerate(blocks):
        exec(compile(block, f"{DOC}:block{i + 1}", "exec"), namespace)
    for name in ("out.png", "out.exr", "scene.png", "diff.png", "tetra.stl"):
        assert (tmp_path / name).stat().st_size > 0, name
    out = capsys.readouterr().out
    assert "faces: face 0 has vertex index 9, outside 0..3" in out
    assert "missing.scad" in out
