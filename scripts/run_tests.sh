#!/usr/bin/env bash
# Builds everything (library checks, tests, examples, command line, benchmarks,
# documentation check) in build/ and runs the whole CTest suite.
#   bash scripts/run_tests.sh            # from anywhere
#   BUILD_DIR=build-asan AG_CMAKE_ARGS="-DAG_SANITIZE=ON" bash scripts/run_tests.sh
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
ROOT=$(pwd)
BUILD_DIR=${BUILD_DIR:-build}
JOBS=${JOBS:-2}
# ccache (used when installed): paths below the checkout are hashed relative to it, so that
# another clone of the repository reuses the cache.
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$ROOT}

bash scripts/install_dependencies.sh
# Real data (CGAL's skull, mricron's brain) for test_volume and the demo, cached in data/cache/.
# Without network the real-data tests fail and say so; the rest still runs.
bash scripts/fetch_data.sh || echo "run_tests: scripts/fetch_data.sh failed; the real-data tests will fail" >&2

# shellcheck disable=SC2086
cmake -S "$ROOT" -B "$BUILD_DIR" \
  -DCMAKE_BUILD_TYPE=Release \
  -DAG_BUILD_TESTS=ON \
  -DAG_BUILD_EXAMPLES=ON \
  -DAG_BUILD_APPS=ON \
  -DAG_BUILD_BENCHMARKS=ON \
  ${AG_CMAKE_ARGS:-}

cmake --build "$BUILD_DIR" -j "$JOBS"

ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$JOBS" --timeout 600 --no-tests=error
