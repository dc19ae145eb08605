#!/usr/bin/env bash
# Builds render3d and runs every test: the Python module (pytest), the Release build (unit,
# CLI, install, gallery, live POV-Ray and OpenSCAD references), then the unit and CLI tests
# again under AddressSanitizer + UBSan.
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

# The Python module, built by pip through the same CMake project (bindings/python), into a
# venv that the `python` ctest entry uses; it must exist before build/ is configured.
stage "Python module"
python3 -m venv .venv
.venv/bin/pip install -q scikit-build-core pybind11 numpy pytest
CMAKE_BUILD_PARALLEL_LEVEL="$JOBS" .venv/bin/pip install -q ./bindings/python

stage "Release build"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$JOBS"
stage "Release tests"
ctest --test-dir build --output-on-failure -j "$JOBS"

# AddressSanitizer + UBSan and fuzzing from one clang build (docs/testing.md): every file is
# also instrumented for libFuzzer (coverage only; the tests and the CLI link no fuzzer), so the
# library is compiled once for both. The unit, CLI and editor tests (the editor's server, driven
# by the API test and by headless Chromium) run under the sanitizers, then the
# four fuzz targets 20 s each from the seed corpus; a crash, hang, leak or out-of-memory fails
# the run. lsan.supp: fontconfig keeps 288 bytes for the process's lifetime (its bug, not ours).
stage "sanitizer build"
CC=clang-14 CXX=clang++-14 cmake -S . -B build-san -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DR3D_FUZZ=ON \
  -DR3D_BUILD_BENCHMARKS=OFF
cmake --build build-san -j "$JOBS" --target fuzz_all r3d_unit_tests render3d_cli
stage "sanitizer tests"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  LSAN_OPTIONS=suppressions=$PWD/tests/sanitizers/lsan.supp ctest --test-dir build-san --output-on-failure -j "$JOBS" -L "unit|cli|editor"
stage "fuzz (20 s a target)"
tests/fuzz/run.sh build-san 20
stage "done"
