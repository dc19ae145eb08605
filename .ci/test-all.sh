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

# The Python module, built by pip through the same CMake project (bindings/python), into a
# venv that the `python` ctest entry uses; it must exist before build/ is configured.
python3 -m venv .venv
.venv/bin/pip install -q scikit-build-core pybind11 numpy pytest
CMAKE_BUILD_PARALLEL_LEVEL="$JOBS" .venv/bin/pip install -q ./bindings/python

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$JOBS"
ctest --test-dir build --output-on-failure -j "$JOBS"

cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Debug -DR3D_SANITIZE=ON
cmake --build build-asan -j "$JOBS"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure -j "$JOBS" -L "unit|cli"
