#!/usr/bin/env bash
# The binary wheel, built and tried as a user without any -dev package would (issue 16):
#  1. pip builds bindings/python (scikit-build-core from the venv, in build-wheel/; with the Release build
#     done first, ccache hands it that build's objects), and auditwheel repair puts into the
#     wheel every shared library the module needs beyond the manylinux policy, except
#     OpenImageIO's ~250 (the JPEG/TIFF/EXR plugin uses the system's OpenImageIO 2.4 when it
#     is there; PNG never needs it);
#  2. a bare Debian 12 root made with debootstrap (python3 and python3-venv, no -dev packages,
#     no fonts) gets a venv, the wheel is installed into it (numpy from a folder, so the
#     timing is the install's, not the network's), and it renders tests/wheel/scene.scad;
#  3. its PNG must equal, byte for byte, what the CLI of the Release build writes.
# Needs root (chroot) and the network (debootstrap, pip). Usage: tests/wheel/run.sh [BUILD [--root-only]]
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD=${1:-build}
PY=${PYTHON:-$PWD/.venv/bin/python}
WORK=$PWD/$BUILD/wheel-test
ROOT=$WORK/debian12
export CCACHE_DIR="${CCACHE_DIR:-$HOME/.cache/ccache}" CCACHE_BASEDIR="$PWD"
# The compiler the Release build found (CMake's default, c++), not pip's choice (g++): ccache
# keys on the compiler's name, and only then hands over the Release build's objects.
export CC=cc CXX=c++
# auditwheel runs patchelf, which pip put beside the venv's python.
export PATH="$(dirname "$PY"):$PATH"
export CMAKE_BUILD_PARALLEL_LEVEL="${CMAKE_BUILD_PARALLEL_LEVEL:-$(nproc)}"
[ "$(id -u)" -eq 0 ] || { echo "tests/wheel/run.sh: needs root for chroot" >&2; exit 1; }
mkdir -p "$WORK"

# The bare root, made once (--root-only makes it alone, so that .ci/test-all.sh can download
# it while the Release build runs).
make_root() {
  [ -e "$ROOT.done" ] && return
  echo "-- debootstrap: a minimal Debian 12 with python3 and python3-venv"
  rm -rf "$ROOT"
  debootstrap --variant=minbase --include=python3,python3-venv bookworm "$ROOT" http://deb.debian.org/debian >"$WORK/debootstrap.log"
  touch "$ROOT.done"  # a root cut off halfway is made again
}
if [ "${2:-}" = "--root-only" ]; then make_root; exit; fi

echo "-- building the wheel"
rm -rf "$WORK/raw" "$WORK/dist" "$WORK/unpacked"
# --no-build-isolation: the venv's scikit-build-core, and Debian's pybind11 as in the Release
# build (an isolated build's pybind11 lives in a new temporary folder each time: no cache hit).
"$PY" -m pip wheel -q --no-deps --no-build-isolation -w "$WORK/raw" ./bindings/python
# The plugins' big libraries stay out of the wheel (OpenImageIO; Embree and TBB for the ray
# tracer): each plugin loads where the system has them, and says so where it does not.
"$PY" -m auditwheel repair -w "$WORK/dist" \
  --exclude libOpenImageIO.so.2.4 --exclude libOpenImageIO_Util.so.2.4 \
  --exclude libembree3.so.3 --exclude libtbb.so.12 "$WORK"/raw/render3d-*.whl
WHEEL=$(ls "$WORK"/dist/render3d-*.whl)
# The manylinux policy counts GLib as part of every system, so auditwheel leaves it out; a
# minimal Debian has none, and HarfBuzz (text()) needs it. It goes beside the grafted
# HarfBuzz, whose RUNPATH is $ORIGIN; GLib's own dependencies (libpcre2, libc) are in every
# Debian root.
"$PY" -m wheel unpack -d "$WORK/unpacked" "$WHEEL"
LIBS=$(ls -d "$WORK"/unpacked/render3d-*/render3d.libs)
cp -L "$(ldconfig -p | awk '/libglib-2.0.so.0 .*x86-64/ {print $NF; exit}')" "$LIBS/"
rm "$WHEEL"
"$PY" -m wheel pack -d "$WORK/dist" "$WORK"/unpacked/render3d-*
rm -rf "$WORK/unpacked"
WHEEL=$(ls "$WORK"/dist/render3d-*.whl)
echo "-- wheel: $(basename "$WHEEL"), $(du -k "$WHEEL" | cut -f1) KiB"
"$PY" -m zipfile -l "$WHEEL" | awk 'NR > 1 && $1 ~ /\.so/ {print "   ", $1}'

make_root
if chroot "$ROOT" dpkg-query -W -f '${Package}\n' | grep -- '-dev$'; then
  echo "the root has -dev packages" >&2; exit 1
fi

rm -rf "$ROOT/test" && mkdir -p "$ROOT/test/wheels"
"$PY" -m pip download -q --only-binary=:all: --python-version 3.11 -d "$ROOT/test/wheels" numpy
cp "$WHEEL" "$ROOT/test/wheels/"
cp tests/wheel/scene.scad tests/wheel/render_in_root.py "$ROOT/test/"
chroot "$ROOT" /usr/bin/env -i PATH=/usr/bin:/bin /usr/bin/python3 -m venv /test/venv
start=$(date +%s%N)
chroot "$ROOT" /usr/bin/env -i PATH=/usr/bin:/bin HOME=/test /test/venv/bin/pip install -q --no-index --find-links /test/wheels "/test/wheels/$(basename "$WHEEL")"
echo "-- installed in $(( ($(date +%s%N) - start) / 1000000 )) ms"
chroot "$ROOT" /usr/bin/env -i PATH=/usr/bin:/bin HOME=/test /test/venv/bin/python /test/render_in_root.py /test/scene.scad /test/wheel.png 2>"$WORK/stderr"
# Nothing on stderr: no library (fontconfig without /etc/fonts, say) may talk to the user.
if [ -s "$WORK/stderr" ]; then cat "$WORK/stderr" >&2; echo "the wheel wrote to stderr" >&2; exit 1; fi

"$BUILD/apps/render3d/render3d" render tests/wheel/scene.scad -o "$WORK/cli.png" --imgsize 320,240 --aa 2
cmp "$ROOT/test/wheel.png" "$WORK/cli.png"
echo "-- the wheel's PNG equals the CLI's"
