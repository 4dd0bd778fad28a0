#!/usr/bin/env bash
# Builds the command line and runs its demo (the built-in gallery of cases): per
# case a summary.json, the field for ParaView and a PNG picture, plus index.html.
#   bash scripts/run_demo.sh [OUTPUT_DIR]     (default: demo_output, relative to the repository)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
ROOT=$(pwd)
OUT=${1:-demo_output}
BUILD_DIR=${BUILD_DIR:-build}
JOBS=${JOBS:-2}
# ccache (used when installed): paths below the checkout are hashed relative to it, so that
# another clone of the repository reuses the cache.
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$ROOT}

bash scripts/install_dependencies.sh

cmake -S "$ROOT" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release -DAG_BUILD_APPS=ON
cmake --build "$BUILD_DIR" -j "$JOBS" --target anisotropic_geodesic

# The real data of the demo (skull, brain): downloaded once into data/cache/. A failure only
# skips those cases (the demo says so), it does not stop the demo.
bash scripts/fetch_data.sh || echo "run_demo: scripts/fetch_data.sh failed; the skull and brain cases will be skipped" >&2

mkdir -p "$OUT"
"$BUILD_DIR/bin/anisotropic_geodesic" demo --out "$OUT"

OUT_ABS=$(cd "$OUT" && pwd)
echo
echo "Demo results are in: $OUT_ABS"
if [[ -f "$OUT_ABS/index.html" ]]; then
  echo "Open $OUT_ABS/index.html in a browser to see the pictures."
fi
echo "Files (first 40):"
find "$OUT_ABS" -type f | sort | head -n 40 || true
