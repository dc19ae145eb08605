#!/usr/bin/env bash
# Runs each fuzz target for SECONDS (default 20) from a fresh seed corpus:
#     tests/fuzz/run.sh BUILD_DIR [SECONDS] [extra libFuzzer flags...]
# BUILD_DIR was configured with -DR3D_FUZZ=ON (docs/testing.md). A crash, hang (-timeout),
# leak or out-of-memory stops the run with a non-zero status; the input is left in
# BUILD_DIR/fuzz-artifacts/ (copy it into tests/fuzz/regressions/<target>/ once fixed).
set -euo pipefail
build=$(cd "$1" && pwd)
seconds=${2:-20}
shift $(( $# >= 2 ? 2 : 1 ))
here=$(cd "$(dirname "$0")" && pwd)
corpus="$build/fuzz-corpus"
artifacts="$build/fuzz-artifacts"
mkdir -p "$artifacts"
python3 "$here/seed_corpus.py" "$corpus" ${R3D_TEST_DATA_DIR:+"$R3D_TEST_DATA_DIR"}
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:${ASAN_OPTIONS:-}"
export LSAN_OPTIONS="suppressions=$here/../sanitizers/lsan.supp:${LSAN_OPTIONS:-}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:${UBSAN_OPTIONS:-}"
for target in parse eval mesh csg; do
  echo "== fuzz_$target, $seconds s"
  # -timeout: one input taking over 10 s is a hang; -rss_limit_mb: 2 GB is out of memory;
  # -seed: the same mutations on every run, so a CI failure replays (later flags override it).
  "$build/tests/fuzz/fuzz_$target" "$corpus/$target" -seed=1 -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 -artifact_prefix="$artifacts/$target-" "$@"
done
