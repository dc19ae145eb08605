#!/usr/bin/env bash
# Builds render3d and runs every test: the Release build (unit, CLI, the Python module under
# pytest, install, gallery, live POV-Ray and OpenSCAD references), then the unit, CLI and
# editor tests again under AddressSanitizer + UBSan.
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=$(nproc)
export CCACHE_DIR="${CCACHE_DIR:-$HOME/.cache/ccache}"
# Paths relative to the checkout, so that another clone of the same sources hits the cache.
export CCACHE_BASEDIR="$PWD"
# The editor's browser and node tests must run here, not be skipped (tests/editor).
export R3D_REQUIRE_EDITOR_TESTS=1
# Each stage's start time, so that a CI log shows where the minutes go.
stage() { echo "== $1 (at ${SECONDS} s)"; }

# The venv the `python` ctest entry runs (numpy, pytest); it must exist before build/ is
# configured. The module itself is built by the Release build (R3D_BUILD_PYTHON), so the
# library is compiled once for the CLI, the tests and the module; the tests import it from
# build/python/ (bindings/python/tests.cmake).
stage "Python venv"
python3 -m venv .venv
# dask[distributed]: render3d.batch's tests run a LocalCluster (tests/python/test_batch.py).
.venv/bin/pip install -q numpy pytest scikit-build-core auditwheel patchelf wheel "dask[distributed]"

# The wheel test's bare Debian 12 root (tests/wheel/run.sh) is downloaded meanwhile: the
# network's time, not the CPU's.
mkdir -p build
tests/wheel/run.sh build --root-only > build/wheel-root.log 2>&1 &
ROOT_PID=$!

stage "Release build"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DR3D_REQUIRE_REFERENCE=ON -DR3D_BUILD_PYTHON=ON \
  -DPython_EXECUTABLE="$PWD/.venv/bin/python"
cmake --build build -j "$JOBS"
stage "Release tests"
ctest --test-dir build --output-on-failure -j "$JOBS"
# The binary wheel (pip + auditwheel), installed and run in a bare Debian 12 root; after the
# Release build, whose objects it takes from ccache.
stage "wheel"
wait "$ROOT_PID" || cat build/wheel-root.log  # run.sh makes the root again if this failed
tests/wheel/run.sh build

# AddressSanitizer + UBSan and fuzzing from one clang build (docs/testing.md): every file is
# also instrumented for libFuzzer (coverage only; the tests and the CLI link no fuzzer), so the
# library is compiled once for both. The unit, CLI and editor tests (the editor's server, driven
# by the API test and by headless Chromium) run under the sanitizers, then the
# four fuzz targets 20 s each from the seed corpus; a crash, hang, leak or out-of-memory fails
# the run. lsan.supp: fontconfig keeps 288 bytes for the process's lifetime (its bug, not ours).
stage "sanitizer build"
# Line tables are all the sanitizers' reports need (file:line in every frame); full debug
# information for CGAL's templates made the CGAL files the slowest part of the whole run.
CC=clang-14 CXX=clang++-14 cmake -S . -B build-san -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DR3D_FUZZ=ON \
  -DR3D_BUILD_BENCHMARKS=OFF "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -gline-tables-only -DNDEBUG"
cmake --build build-san -j "$JOBS" --target fuzz_all r3d_unit_tests render3d_cli
stage "sanitizer tests"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  LSAN_OPTIONS=suppressions=$PWD/tests/sanitizers/lsan.supp ctest --test-dir build-san --output-on-failure -j "$JOBS" -L "unit|cli|editor"
stage "fuzz (20 s a target)"
tests/fuzz/run.sh build-san 20
stage "done"
