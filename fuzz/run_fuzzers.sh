#!/usr/bin/env bash
# Builds the libFuzzer harnesses fuzz/fuzz_*.cpp with Debian's clang (ASan + UBSan, including
# float-cast-overflow, every report fatal), replays the regression inputs of fuzz/regressions/,
# and fuzzes each harness for SECONDS from the seed corpora of make_seed_corpora.sh.
#   bash fuzz/run_fuzzers.sh [SECONDS] [HARNESS ...]     # default 5 s each, every harness
# Environment: FUZZ_BUILD_DIR (default build-fuzz), FUZZ_CXX (default clang++), FUZZ_JOBS
# (harnesses fuzzed at once, default 1). Exits 77 (CTest's "skipped") when clang or libFuzzer is
# missing, 1 when a harness finds a crash (the input is kept in FUZZ_BUILD_DIR/crashes/).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
ROOT=$(pwd)
SECONDS_EACH=${1:-5}
shift || true
HARNESSES=("$@")
if ((${#HARNESSES[@]} == 0)); then
  HARNESSES=(fuzz_mesh_reader fuzz_volume_reader fuzz_bspline_net fuzz_summary fuzz_arguments)
fi
OUT=${FUZZ_BUILD_DIR:-$ROOT/build-fuzz}
CXX=${FUZZ_CXX:-clang++}
mkdir -p "$OUT"

if ! command -v "$CXX" >/dev/null 2>&1; then
  echo "run_fuzzers: $CXX not found (Debian: clang); skipped" >&2
  exit 77
fi
SAN=(-fsanitize=fuzzer,address,undefined,float-cast-overflow -fno-sanitize-recover=all)
echo 'extern "C" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long) { return 0; }' > "$OUT/probe.cpp"
if ! "$CXX" "${SAN[@]}" "$OUT/probe.cpp" -o "$OUT/probe" >/dev/null 2>&1; then
  echo "run_fuzzers: $CXX cannot link libFuzzer with ASan + UBSan (Debian: libclang-rt-14-dev); skipped" >&2
  exit 77
fi
LAUNCHER=()
command -v ccache >/dev/null 2>&1 && LAUNCHER=(ccache) && export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$ROOT}

FLAGS=(-std=c++17 -O1 -g -fno-omit-frame-pointer "${SAN[@]}" -DCGAL_EIGEN3_ENABLED -DCGAL_USE_ZLIB=1
       -DCGAL_ANISOTROPIC_GEODESIC_USE_NIFTI=1 -I"$ROOT/include" -I"$ROOT/apps/anisotropic_geodesic"
       -isystem /usr/include/eigen3 -isystem /usr/include/nifti)
LIBS=(-lniftiio -lznz -lz -lgmp -lmpfr -lpthread)
sources_of() {
  case $1 in
    fuzz_summary) echo "$ROOT/fuzz/$1.cpp $ROOT/apps/anisotropic_geodesic/commands/match_summary.cpp $ROOT/apps/anisotropic_geodesic/output/output.cpp" ;;
    fuzz_arguments) echo "$ROOT/fuzz/$1.cpp $ROOT/apps/anisotropic_geodesic/commands/parse_arguments.cpp" ;;
    *) echo "$ROOT/fuzz/$1.cpp" ;;
  esac
}
for h in "${HARNESSES[@]}"; do
  echo "run_fuzzers: building $h"
  # shellcheck disable=SC2046
  "${LAUNCHER[@]}" "$CXX" "${FLAGS[@]}" $(sources_of "$h") "${LIBS[@]}" -o "$OUT/$h"
done

bash "$ROOT/fuzz/make_seed_corpora.sh" "$OUT/seeds" >/dev/null
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
status=0
mkdir -p "$OUT/crashes" "$OUT/logs"
run_one() {
  local h=$1
  local corpus="$OUT/corpus/$h"
  mkdir -p "$corpus"
  # Every regression input once: what fuzzing fixed stays fixed.
  if compgen -G "$ROOT/fuzz/regressions/$h/*" >/dev/null; then
    "$OUT/$h" -rss_limit_mb=2048 "$ROOT/fuzz/regressions/$h"/* >"$OUT/logs/$h.regressions.log" 2>&1 ||
      { echo "run_fuzzers: $h fails on a regression input (see $OUT/logs/$h.regressions.log)"; return 1; }
  fi
  "$OUT/$h" -max_total_time="$SECONDS_EACH" -timeout=10 -rss_limit_mb=2048 -max_len=4096 -print_final_stats=1 \
    -artifact_prefix="$OUT/crashes/$h-" "$corpus" "$OUT/seeds/$h" >"$OUT/logs/$h.log" 2>&1 ||
    { echo "run_fuzzers: $h found a crash (see $OUT/logs/$h.log and $OUT/crashes/)"; return 1; }
  local runs
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$OUT/logs/$h.log" | grep -o '[0-9]*$' || echo '?')
  echo "run_fuzzers: $h: $runs executions in ${SECONDS_EACH} s, no crash ($(find "$corpus" -type f | wc -l) inputs in the corpus)"
}
JOBS=${FUZZ_JOBS:-1}
pids=()
for h in "${HARNESSES[@]}"; do
  if ((JOBS > 1)); then
    run_one "$h" & pids+=($!)
    while (($(jobs -rp | wc -l) >= JOBS)); do sleep 1; done
  else
    run_one "$h" || status=1
  fi
done
for p in "${pids[@]}"; do wait "$p" || status=1; done
exit $status
