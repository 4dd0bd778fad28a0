#!/usr/bin/env bash
# Installs the Debian (bookworm) packages needed to build, test and document
# Anisotropic_geodesic. Idempotent: when everything is already installed it
# only runs dpkg-query and returns.
set -euo pipefail

PACKAGES=(
  cmake g++ ccache doxygen
  libcgal-dev libeigen3-dev libboost-dev libboost-program-options-dev libtbb-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  nlohmann-json3-dev cimg-dev libpng-dev zlib1g-dev libnifti-dev
)
# AG_WITH_FUZZ=1: also clang and its runtimes, for the libFuzzer harnesses of fuzz/
# (fuzz/run_fuzzers.sh, CTest's fuzz_smoke when configured with -DAG_FUZZ_SMOKE=ON).
if [[ "${AG_WITH_FUZZ:-0}" == 1 ]]; then
  PACKAGES+=(clang libclang-rt-14-dev)
fi

missing=()
for p in "${PACKAGES[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "installed" ]] || missing+=("$p")
done

if ((${#missing[@]} == 0)); then
  echo "install_dependencies: all ${#PACKAGES[@]} packages present."
  exit 0
fi

echo "install_dependencies: installing ${missing[*]}"
SUDO=()
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null 2>&1 || { echo "install_dependencies: need root or sudo" >&2; exit 1; }
  SUDO=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${SUDO[@]}" apt-get update -q
"${SUDO[@]}" env DEBIAN_FRONTEND=noninteractive \
  apt-get install -y -q --no-install-recommends "${missing[@]}"
echo "install_dependencies: done."
