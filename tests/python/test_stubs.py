"""The .pyi stubs cover the compiled module: every public name and class member is typed."""
import ast
import pathlib

import render3d
import render3d._render3d as ext

STUB = pathlib.Path(render3d.__file__).with_name("_render3d.pyi")


def stub_names():
    tree = ast.parse(STUB.read_text())
    top, members = set(), {}
    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            top.add(node.name)
            members[node.name] = {n.name if isinstance(n, ast.FunctionDef) else n.target.id
                                  for n in node.body if isinstance(n, (ast.FunctionDef, ast.AnnAssign))}
        elif isinstance(node, ast.FunctionDef):
            top.add(node.name)
        elif isinstance(node, ast.AnnAssign):
            top.add(node.target.id)
        elif isinstance(node, ast.Assign):
            top.update(t.id for t in node.targets)
    return {n for n in top if not n.startswith("_") or n == "__version__"}, members  # _Alias: stub-only


def public(names):
    return {n for n in names if not n.startswith("_") or n in ("__version__", "_repr_png_")}


def test_stubs_are_installed_with_the_package():
    assert STUB.exists() and STUB.with_name("py.typed").exists()


def test_every_name_has_a_stub():
    top, members = stub_names()
    assert public(dir(ext)) == top
    assert set(render3d.__all__) == top
    for name, cls in vars(ext).items():
        if isinstance(cls, type) and not issubclass(cls, BaseException):
            missing = public(dir(cls)) - public(dir(object)) - members[name]
            assert not missing, f"{name}: {missing}"
