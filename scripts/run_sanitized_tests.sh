#!/usr/bin/env bash
# Builds the library tests of the readers and the solver with ASan + UBSan (-DAG_SANITIZE=ON,
# which adds float-cast-overflow) in build-asan/ and runs them, so that what fuzzing fixed stays
# fixed. Meant for CI after scripts/run_tests.sh (not yet wired into .ci/run: its time on 2 cores
# is still to be measured).
#   bash scripts/run_sanitized_tests.sh                 # the default selection
#   AG_SANITIZED_TESTS="test_readers test_mesh" bash scripts/run_sanitized_tests.sh
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
ROOT=$(pwd)
BUILD_DIR=${BUILD_DIR:-build-asan}
JOBS=${JOBS:-2}
TESTS=${AG_SANITIZED_TESTS:-test_readers test_volume test_grid_solver test_mesh}
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$ROOT}

cmake -S "$ROOT" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release -DAG_SANITIZE=ON \
  -DAG_BUILD_TESTS=ON -DAG_BUILD_EXAMPLES=OFF -DAG_BUILD_APPS=OFF -DAG_BUILD_BENCHMARKS=OFF -DAG_BUILD_DOC=OFF
# shellcheck disable=SC2086
cmake --build "$BUILD_DIR" -j "$JOBS" --target $TESTS

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:halt_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
status=0
for t in $TESTS; do
  exe=$(find "$BUILD_DIR" -type f -name "$t" -perm -u+x | head -n 1)
  [[ -n "$exe" ]] || { echo "run_sanitized_tests: $t was not built" >&2; status=1; continue; }
  echo "run_sanitized_tests: $t"
  # From its build folder, as CTest runs it (the tests write their scratch files there).
  (cd "$(dirname "$exe")" && "./$t" --gtest_brief=1) || status=1
done
exit $status
