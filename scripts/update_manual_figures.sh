#!/usr/bin/env bash
# Regenerates the figures of the user manual (doc/Anisotropic_geodesic/fig/) from the demo:
#   bash scripts/update_manual_figures.sh
# The figures are the demo's own pictures, so the manual shows what the program computes.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
BUILD_DIR=${BUILD_DIR:-build}
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
cmake --build "$BUILD_DIR" --target anisotropic_geodesic -j "${JOBS:-2}"
"$BUILD_DIR/bin/anisotropic_geodesic" demo --out "$OUT" > /dev/null
FIG=doc/Anisotropic_geodesic/fig
mkdir -p "$FIG"
cp "$OUT/face/compare.png" "$FIG/face_compare.png"
cp "$OUT/compound_cylinder/compare.png" "$FIG/compound_cylinder_compare.png"
cp "$OUT/torus/compare.png" "$FIG/torus_compare.png"
cp "$OUT/sphere_over_the_pole/distance.png" "$FIG/sphere_pole.png"
cp "$OUT/segment_compound_cylinder/segments.png" "$FIG/segments_compound_cylinder.png"
cp "$OUT/segment_face/segments.png" "$FIG/segments_face.png"
cp "$OUT/match/scatter.png" "$FIG/match_scatter.png"
cp "$OUT/cactus/compare.png" "$FIG/mesh_cactus_compare.png"
cp "$OUT/segment_face_isotropic/segments.png" "$FIG/segments_face_isotropic.png"
cp "$OUT/segment_face_curvature/segments.png" "$FIG/segments_face_curvature.png"
cp "$OUT/segment_compound_cylinder_curvature/segments.png" "$FIG/segments_compound_cylinder_curvature.png"
cp "$OUT/segment_cactus_curvature/segments.png" "$FIG/segments_cactus_curvature.png"
cp "$OUT/match_partial/matched_1.png" "$FIG/match_partial.png"
for v in implicit_torus skull brain; do
  if [[ -f "$OUT/$v/compare.png" ]]; then cp "$OUT/$v/compare.png" "$FIG/${v}_compare.png"; fi
done
echo "update_manual_figures: wrote $(ls "$FIG" | wc -l) figures to $FIG"
