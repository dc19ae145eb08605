#!/usr/bin/env python3
"""Keeps the library's stages a true DAG (docs/pipeline.md): each module of lib/r3d includes
only the modules it lists below, and the lists have no cycle. Fails listing every include not
allowed, a cycle, a module missing from the table, docs/pipeline.md's table out of step, or
lib/CMakeLists.txt's R3D_MODULES not in an order the DAG allows.
    include_order.py SOURCE_DIR"""
import os
import re
import sys

# Module -> the modules its files may include directly (not transitively: an include of a
# module's module must be listed too).
MAY_INCLUDE = {
    "core": [],
    "math": [],
    "image": ["core"],
    "geometry": ["core", "math"],
    "raster": ["core"],
    "scene": ["core", "geometry", "image", "math"],
    "modeling": ["core", "geometry", "math"],
    "io": ["core", "geometry", "image", "math"],
    "shading": ["core", "geometry", "image", "math", "raster", "scene"],
    "raytrace": ["core", "geometry", "image", "math", "scene", "shading"],
    "csg": ["core", "geometry", "math", "modeling", "scene"],
    "text": ["core", "csg", "geometry"],
    "render": ["core", "geometry", "image", "raster", "raytrace", "scene", "shading"],
    "drawing": ["core", "csg", "image", "io", "raster", "scene", "text"],
    "export": ["core", "geometry", "io", "render"],
    "lang": ["core", "csg", "image", "io", "math", "modeling", "scene", "text"],
    "load": ["core", "csg", "io", "lang", "render", "scene"],
}

INCLUDE = re.compile(r'#include\s+["<]r3d/([a-z_]+)/')
# docs/pipeline.md's table rows: | `module` | what it holds | `a`, `b` |
DOC_ROW = re.compile(r"^\|\s*`([a-z_]+)`\s*\|.*\|\s*([^|]*)\|\s*$")


def cycle(graph):
    """A cycle of the graph as a list of modules, or None."""
    state = {}  # module -> 1 while on the path, 2 when done

    def visit(m, path):
        state[m] = 1
        for n in graph.get(m, []):
            if state.get(n) == 1:
                return path[path.index(n):] + [n]
            if n not in state:
                found = visit(n, path + [n])
                if found:
                    return found
        state[m] = 2
        return None

    for m in sorted(graph):
        if m not in state:
            found = visit(m, [m])
            if found:
                return found
    return None


def check_includes(source, bad):
    root = os.path.join(source, "lib", "r3d")
    for module in sorted(os.listdir(root)):
        if not os.path.isdir(os.path.join(root, module)):
            continue
        if module not in MAY_INCLUDE:
            bad.append(f"lib/r3d/{module}: a module missing from MAY_INCLUDE in tests/lint/include_order.py")
            continue
        for dirpath, _, files in os.walk(os.path.join(root, module)):
            for name in sorted(files):
                path = os.path.join(dirpath, name)
                with open(path, encoding="utf-8", errors="replace") as f:
                    for n, line in enumerate(f, 1):
                        m = INCLUDE.search(line)
                        if m and m.group(1) != module and m.group(1) not in MAY_INCLUDE[module]:
                            bad.append(f"{os.path.relpath(path, source)}:{n}: {module} includes {m.group(1)}, "
                                       f"not among the modules it may include ({', '.join(MAY_INCLUDE[module]) or 'none'})")
    for module in sorted(MAY_INCLUDE):
        if not os.path.isdir(os.path.join(root, module)):
            bad.append(f"tests/lint/include_order.py: module {module} has no folder lib/r3d/{module}")


def check_docs(source, bad):
    path = os.path.join(source, "docs", "pipeline.md")
    documented = {}
    with open(path, encoding="utf-8") as f:
        for line in f:
            m = DOC_ROW.match(line)
            if m and m.group(1) in MAY_INCLUDE:
                documented[m.group(1)] = sorted(re.findall(r"`([a-z_]+)`", m.group(2)))
    for module, allowed in sorted(MAY_INCLUDE.items()):
        if documented.get(module) != sorted(allowed):
            bad.append(f"docs/pipeline.md: the stages table says {module} may include "
                       f"{documented.get(module)}, tests/lint/include_order.py says {sorted(allowed)}")


def check_cmake_order(source, bad):
    with open(os.path.join(source, "lib", "CMakeLists.txt"), encoding="utf-8") as f:
        m = re.search(r"set\(R3D_MODULES ([a-z_ ]+)\)", f.read())
    order = m.group(1).split() if m else []
    if sorted(order) != sorted(MAY_INCLUDE):
        bad.append(f"lib/CMakeLists.txt: R3D_MODULES lists {order}, not the modules {sorted(MAY_INCLUDE)}")
        return
    for i, module in enumerate(order):
        for other in MAY_INCLUDE[module]:
            if other in order[i:]:
                bad.append(f"lib/CMakeLists.txt: R3D_MODULES lists {module} before {other}, which it includes")


def main():
    source = sys.argv[1] if len(sys.argv) > 1 else "."
    bad = []
    for module, allowed in sorted(MAY_INCLUDE.items()):
        for other in allowed:
            if other not in MAY_INCLUDE:
                bad.append(f"tests/lint/include_order.py: {module} may include {other}, which is no module")
    found = cycle(MAY_INCLUDE)
    if found:
        bad.append("tests/lint/include_order.py: the modules include each other in a cycle: " + " -> ".join(found))
    check_includes(source, bad)
    check_docs(source, bad)
    check_cmake_order(source, bad)
    print("\n".join(bad) if bad else f"include order ok ({len(MAY_INCLUDE)} modules, a DAG)")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
