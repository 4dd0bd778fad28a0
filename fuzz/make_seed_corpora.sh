#!/usr/bin/env bash
# Writes the seed corpora of the fuzz harnesses (fuzz/fuzz_*.cpp) into DIR/<harness>/: small valid
# files of every format each harness reads, and a few near misses, so that the fuzzer starts from
# inputs that pass the first checks. Each harness's first byte (where it has one) selects the
# format; the seeds here carry it.
#   bash fuzz/make_seed_corpora.sh DIR
set -euo pipefail
DIR=${1:?usage: make_seed_corpora.sh DIR}
rm -rf "$DIR"
mkdir -p "$DIR"/{fuzz_mesh_reader,fuzz_volume_reader,fuzz_bspline_net,fuzz_summary,fuzz_arguments}

# ---- meshes: selector byte 0 = OFF, 1 = OBJ, 2 = PLY
m="$DIR/fuzz_mesh_reader"
{ printf '\x00'; printf 'OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n'; } > "$m/tet_off"
{ printf '\x00'; printf 'COFF\n# comment\n3 1 3\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n3 0 1 2\n'; } > "$m/coff"
{ printf '\x01'; printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvn 0 0 1\nf 1/1/1 3//1 2\nf 1 2 4\nf 1 4 3\nf -3 -2 -1\n'; } > "$m/tet_obj"
{ printf '\x02'; printf 'ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n'; } > "$m/tet_ply"
{ printf '\x02'; printf 'ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n'
  printf '\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x80\x3f\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x80\x3f\x00\x00\x00\x00'
  printf '\x03\x00\x00\x00\x00\x01\x00\x00\x00\x02\x00\x00\x00'; } > "$m/tri_binary_ply"
{ printf '\x02'; printf 'ply\nformat binary_big_endian 1.0\nelement vertex 3\nproperty double x\nproperty double y\nproperty double z\nproperty uchar red\nelement face 1\nproperty list uchar uint vertex_index\nend_header\n'
  for p in '\x00\x00\x00\x00\x00\x00\x00\x00' '\x3f\xf0\x00\x00\x00\x00\x00\x00'; do :; done
  printf '\x00\x00\x00\x00\x00\x00\x00\x00%.0s' 1 2 3; printf '\x07'
  printf '\x3f\xf0\x00\x00\x00\x00\x00\x00'; printf '\x00\x00\x00\x00\x00\x00\x00\x00%.0s' 1 2; printf '\x07'
  printf '\x00\x00\x00\x00\x00\x00\x00\x00'; printf '\x3f\xf0\x00\x00\x00\x00\x00\x00'; printf '\x00\x00\x00\x00\x00\x00\x00\x00'; printf '\x07'
  printf '\x03\x00\x00\x00\x00\x00\x00\x00\x01\x00\x00\x00\x02'; } > "$m/tri_big_endian_ply"

# ---- volumes: selector byte 0 = .inr, 1 = .inr.gz, 2 = .nii, 3 = .nii.gz, 4 = Analyze
v="$DIR/fuzz_volume_reader"
inr_header() {  # XDIM YDIM ZDIM TYPE PIXSIZE
  local h
  h=$(printf '#INRIMAGE-4#{\nXDIM=%s\nYDIM=%s\nZDIM=%s\nVDIM=1\nTYPE=%s\nPIXSIZE=%s bits\nCPU=decm\nVX=1\nVY=1\nVZ=1\n' "$@")
  printf '%s\n' "$h"
  local pad=$((256 - ${#h} - 1 - 4))
  head -c "$pad" /dev/zero | tr '\0' '\n'
  printf '##}\n'
}
{ printf '\x00'; inr_header 2 2 2 'unsigned fixed' 8; printf '\x00\x10\x20\x30\x40\x50\x60\x70'; } > "$v/inr_u8"
{ printf '\x00'; inr_header 2 2 2 float 32; printf '\x00\x00\x80\x3f%.0s' 1 2 3 4 5 6 7 8; } > "$v/inr_float"
{ inr_header 3 2 2 'signed fixed' 16; head -c 24 /dev/zero; } | gzip -c > "$v/tmp.gz"
{ printf '\x01'; cat "$v/tmp.gz"; } > "$v/inr_gz"; rm "$v/tmp.gz"
nifti() {  # NX NY NZ DATATYPE BITPIX SLOPE_HEX  then data on stdout
  local nx=$1 ny=$2 nz=$3 dt=$4 bp=$5
  le16() { printf "\\x$(printf %02x $(($1 & 255)))\\x$(printf %02x $((($1 >> 8) & 255)))"; }
  printf '\x5c\x01\x00\x00'; head -c 36 /dev/zero                      # sizeof_hdr 348, to offset 40
  le16 3; le16 "$nx"; le16 "$ny"; le16 "$nz"; le16 1; le16 1; le16 1; le16 1   # dim[8]
  head -c 14 /dev/zero; le16 "$dt"; le16 "$bp"; head -c 2 /dev/zero    # to offset 76
  printf '\x00\x00\x80\x3f%.0s' 1 2 3 4 5 6 7 8                          # pixdim = 1
  printf '\x00\x00\xb0\x43'                                              # vox_offset 352
  printf '\x00\x00\x00\x00\x00\x00\x00\x00'                              # scl_slope, scl_inter
  head -c 224 /dev/zero; printf 'n+1\x00'; head -c 4 /dev/zero
}
{ printf '\x02'; nifti 2 2 2 2 8; printf '\x01\x02\x03\x04\x05\x06\x07\x08'; } > "$v/nii_u8"
{ printf '\x02'; nifti 2 2 3 16 32; head -c 48 /dev/zero; } > "$v/nii_float"
{ nifti 2 3 2 4 16; head -c 24 /dev/zero; } | gzip -c > "$v/tmp.gz"
{ printf '\x03'; cat "$v/tmp.gz"; } > "$v/nii_gz"; rm "$v/tmp.gz"
# Analyze: byte 1 * 4 = 348 / 4 = 87 -> the first 348 bytes are the .hdr, the rest the .img
{ printf '\x04\x57'; printf '\x5c\x01\x00\x00'; head -c 36 /dev/zero
  printf '\x04\x00\x02\x00\x02\x00\x02\x00\x01\x00\x00\x00\x00\x00\x00\x00'; head -c 14 /dev/zero
  printf '\x02\x00\x08\x00'; head -c 274 /dev/zero; printf '\x01\x02\x03\x04\x05\x06\x07\x08'; } > "$v/analyze_u8"

# ---- B-spline control nets
b="$DIR/fuzz_bspline_net"
{ printf 'bspline 3 4 4\n'; for j in 0 1 2 3; do for i in 0 1 2 3; do printf '%s %s %s\n' $i $j $(( (i * j) % 3 )); done; done; } > "$b/net_4x4"
{ printf '# periodic in u\nbspline 3 5 4 1 0\n'; for j in 0 1 2 3; do for i in 0 1 2 3 4; do printf '%s.5 %s -%s # point\n' $i $j $i; done; done; } > "$b/net_periodic"

# ---- summary.json of segment
s="$DIR/fuzz_summary"
seg() { printf '{"level":%s,"label":%s,"nodes":%s,"area":%s,"signature":{"eigenvalues":[%s],"mean":[0.1,0.2,0.3,0.4]}}' "$@"; }
{ printf '{"domain":{"spec":"torus"},"segmentation":{"levels":2},"segments":['
  seg 0 0 100 2.5 '4,3,2,1'; printf ','; seg 1 0 60 1.5 '3,2,1,0.5'; printf ','; seg 1 1 40 1 '1e-3,1e-4,0,0'; printf ']}'; } > "$s/two_levels"
{ printf '{"segmentation":{"levels":1},"segments":['; seg 0 3 5 0.5 '1,1,1,1'; printf ']}'; } > "$s/one_segment"

# ---- option values: selector byte % 11 picks the parser (see fuzz_arguments.cpp)
a="$DIR/fuzz_arguments"
printf '\x00-1.5e-3' > "$a/number"; printf '\x01''42' > "$a/count"; printf '\x02''1,2.5,-3' > "$a/numbers"
printf '\x03''101x51x7' > "$a/grid"; printf '\x04''0.5,-1' > "$a/point"; printf '\x05-1,1,0,2' > "$a/extent"
printf '\x06xy' > "$a/periodic"; printf '\x07''difference:p=1,delta_dc=0.1,mode=paper' > "$a/metric_text"
printf '\x08''constant:m11=2,m12=0.5,m22=1' > "$a/metric"; printf '\x09''512M' > "$a/memory"; printf '\x09''25%%' > "$a/memory_percent"
printf '\x0a''1,2,3' > "$a/point3"
echo "make_seed_corpora: $(find "$DIR" -type f | wc -l) seeds in $DIR"
