#!/usr/bin/env python3
"""Seed corpora for the fuzz targets (docs/testing.md, Fuzzing):
    seed_corpus.py OUT_DIR [SHARED_DATA_DIR]
makes OUT_DIR/{parse,eval,mesh,csg}/ from the repository's scenes (every .scad/.r3d: tests/lang,
reference/, docs/examples, the library), OpenSCAD's examples in the shared data, and small mesh
files (each prefixed with the byte fuzz_mesh uses to pick the format), plus a few made here.
The inputs that once failed (tests/fuzz/regressions/) are added too."""
import hashlib
import os
import struct
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
FORMATS = [".stl", ".off", ".obj", ".ply"]  # the order of kExt in fuzz_bodies.cpp
MAX_SEED = 64 * 1024  # bigger seeds make every execution slower


def files_under(top, exts):
    for base, dirs, names in os.walk(top):
        dirs[:] = sorted(d for d in dirs if not d.startswith((".", "build")))  # no build trees, no venv
        for n in sorted(names):
            if os.path.splitext(n)[1].lower() in exts:
                path = os.path.join(base, n)
                if os.path.getsize(path) <= MAX_SEED:
                    yield path


def put(folder, data):
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, hashlib.sha1(data).hexdigest()), "wb") as f:
        f.write(data)


def made_meshes():
    tri = [(0, 0, 0), (1, 0, 0), (0, 1, 0)]
    stl = b"solid t\nfacet normal 0 0 1\nouter loop\n" + b"".join(
        b"vertex %d %d %d\n" % v for v in tri) + b"endloop\nendfacet\nendsolid t\n"
    binary = b"\0" * 80 + struct.pack("<I", 1) + struct.pack("<12f", 0, 0, 1, *[c for v in tri for c in v]) + b"\0\0"
    ply_ascii = (b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                 b"element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
    ply_binary = (b"ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                  b"property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n" +
                  struct.pack("<9f", *[c for v in tri for c in v]) + struct.pack("<B3i", 3, 0, 1, 2))
    obj = b"v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n"
    off = b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"
    return [(".stl", stl), (".stl", binary), (".ply", ply_ascii), (".ply", ply_binary), (".obj", obj), (".off", off)]


def csg_programs():
    """fuzz_csg's stack programs, shared with the unit tests (csg_programs.txt)."""
    for line in open(os.path.join(HERE, "csg_programs.txt")):
        if line.strip() and not line.startswith("#"):
            yield bytes(int(b) for b in line.split())


def main():
    out = sys.argv[1]
    data_dir = sys.argv[2] if len(sys.argv) > 2 else os.path.join(ROOT, "..", "shared", "data")
    scad_tops = [ROOT, os.path.join(data_dir, "openscad-examples")]
    for top in scad_tops:
        for path in files_under(top, {".scad", ".r3d"}):
            data = open(path, "rb").read()
            put(os.path.join(out, "parse"), data)
            put(os.path.join(out, "eval"), data)
    for top in (os.path.join(ROOT, "reference"), os.path.join(data_dir, "meshes")):
        for path in files_under(top, set(FORMATS)):
            put(os.path.join(out, "mesh"), bytes([FORMATS.index(os.path.splitext(path)[1].lower())]) +
                open(path, "rb").read())
    for ext, data in made_meshes():
        put(os.path.join(out, "mesh"), bytes([FORMATS.index(ext)]) + data)
    for program in csg_programs():
        put(os.path.join(out, "csg"), program)
    for target in ("parse", "eval", "mesh", "csg"):
        reg = os.path.join(HERE, "regressions", target)
        if os.path.isdir(reg):
            for n in sorted(os.listdir(reg)):
                put(os.path.join(out, target), open(os.path.join(reg, n), "rb").read())
    for target in ("parse", "eval", "mesh", "csg"):
        print(f"{target}: {len(os.listdir(os.path.join(out, target)))} seeds")


if __name__ == "__main__":
    main()
