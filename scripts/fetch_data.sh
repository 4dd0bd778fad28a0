#!/usr/bin/env bash
# Downloads and caches the real data sets used by the tests and the demo, from Debian packages,
# WITHOUT installing them: `apt-get download` fetches the .deb files into data/cache/debs/ and
# `dpkg-deb -x` unpacks them under data/cache/ (gitignored).
#
#   bash scripts/fetch_data.sh          # from anywhere; idempotent (skips what is present)
#   AG_DATA_CACHE=/some/dir bash scripts/fetch_data.sh
#
# Result (also printed at the end):
#   data/cache/images/skull_2.9.inr      CGAL demo data (libcgal-demo), iso-value 2.9
#   data/cache/images/liver.inr.gz       CGAL demo data
#   data/cache/meshes/*.off              a few CGAL demo meshes (cactus, elephant, bunny00, ...)
#   data/cache/templates/ch2bet.nii.gz   MNI "colin27" brain, skull stripped (mricron-data)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
ROOT=$(pwd)
CACHE=${AG_DATA_CACHE:-$ROOT/data/cache}
DEBS=$CACHE/debs
mkdir -p "$CACHE/images" "$CACHE/meshes" "$CACHE/templates" "$DEBS"

CGAL_IMAGES=(skull_2.9.inr liver.inr.gz)
CGAL_MESHES=(cactus.off elephant.off bunny00.off mushroom.off eight.off sphere.off)
MRICRON_TEMPLATES=(ch2bet.nii.gz)

have_all() { # dir files...
  local dir=$1; shift
  local f
  for f in "$@"; do [[ -s "$dir/$f" ]] || return 1; done
  return 0
}

# The .deb of package $1 in $DEBS (downloaded once).
fetch_deb() {
  local pkg=$1 deb
  deb=$(ls "$DEBS/${pkg}"_*.deb 2>/dev/null | head -n 1 || true)
  if [[ -n "$deb" ]]; then
    echo "$deb"
    return 0
  fi
  command -v apt-get >/dev/null 2>&1 || { echo "fetch_data: apt-get not found (Debian needed)" >&2; return 1; }
  # A fresh container has no package lists: refresh them once (root only; apt-get download itself
  # needs no root).
  if ! apt-cache show "$pkg" >/dev/null 2>&1; then
    if [[ $(id -u) -eq 0 ]]; then
      echo "fetch_data: no package list for $pkg, running apt-get update" >&2
      apt-get update -q >&2
    elif command -v sudo >/dev/null 2>&1; then
      sudo apt-get update -q >&2
    fi
  fi
  # apt-get download writes into the working directory; as root it warns that the _apt user cannot
  # write there (harmless: the download then runs unsandboxed).
  (cd "$DEBS" && apt-get download -q "$pkg" >&2)
  deb=$(ls "$DEBS/${pkg}"_*.deb 2>/dev/null | head -n 1 || true)
  [[ -n "$deb" ]] || { echo "fetch_data: apt-get download $pkg produced no .deb in $DEBS" >&2; return 1; }
  echo "$deb"
}

# ---------------------------------------------------------------- libcgal-demo
if have_all "$CACHE/images" "${CGAL_IMAGES[@]}" && have_all "$CACHE/meshes" "${CGAL_MESHES[@]}"; then
  echo "fetch_data: CGAL demo data present."
else
  deb=$(fetch_deb libcgal-demo)
  tmp=$(mktemp -d "$CACHE/tmp.XXXXXX")
  trap 'rm -rf "$tmp"' EXIT
  dpkg-deb -x "$deb" "$tmp/deb"
  # The data archive is shipped as documentation of libcgal-dev (usr/share/doc/libcgal-dev/data.tar.gz
  # in 5.5.1); search for it rather than hard-coding the folder.
  tarball=$(find "$tmp/deb" -name data.tar.gz -print | head -n 1)
  [[ -n "$tarball" ]] || { echo "fetch_data: no data.tar.gz inside $deb" >&2; exit 1; }
  members=()
  for f in "${CGAL_IMAGES[@]}"; do members+=("data/images/$f"); done
  for f in "${CGAL_MESHES[@]}"; do members+=("data/meshes/$f"); done
  tar -xzf "$tarball" -C "$tmp" "${members[@]}"
  for f in "${CGAL_IMAGES[@]}"; do mv -f "$tmp/data/images/$f" "$CACHE/images/$f"; done
  for f in "${CGAL_MESHES[@]}"; do mv -f "$tmp/data/meshes/$f" "$CACHE/meshes/$f"; done
  rm -rf "$tmp"
  trap - EXIT
  echo "fetch_data: extracted CGAL demo data from $(basename "$deb")."
fi

# ---------------------------------------------------------------- mricron-data
if have_all "$CACHE/templates" "${MRICRON_TEMPLATES[@]}"; then
  echo "fetch_data: mricron templates present."
else
  deb=$(fetch_deb mricron-data)
  tmp=$(mktemp -d "$CACHE/tmp.XXXXXX")
  trap 'rm -rf "$tmp"' EXIT
  dpkg-deb -x "$deb" "$tmp/deb"
  for f in "${MRICRON_TEMPLATES[@]}"; do
    src=$(find "$tmp/deb" -path "*/templates/$f" -print | head -n 1)
    [[ -n "$src" ]] || { echo "fetch_data: no templates/$f inside $deb" >&2; exit 1; }
    mv -f "$src" "$CACHE/templates/$f"
  done
  rm -rf "$tmp"
  trap - EXIT
  echo "fetch_data: extracted mricron templates from $(basename "$deb")."
fi

echo "fetch_data: data in $CACHE (use -DAG_REAL_DATA_DIR=$CACHE; this is the default)"
for f in "${CGAL_IMAGES[@]}"; do echo "  $CACHE/images/$f"; done
for f in "${CGAL_MESHES[@]}"; do echo "  $CACHE/meshes/$f"; done
for f in "${MRICRON_TEMPLATES[@]}"; do echo "  $CACHE/templates/$f"; done
