#!/usr/bin/env bash
# Seed corpora of the fuzz harnesses from the test data: make_seeds.sh PROPLOAD SOURCE_DIR OUT.
set -euo pipefail
propload=$1 src=$2 out=$3
for kind in case_file grid_spec polar_file rt_binary hdf5_table lookup polars; do mkdir -p "$out/$kind"; done
# The polars the case files name, beside the files the harnesses write (PROPLOAD_FUZZ_DIR).
cp "$src"/cases/*/*.polar "$src"/tests/data/bad/*.polar "$out/polars/"
for f in "$src"/cases/*/case.xml "$src"/tests/data/bad/*.xml; do
  cp "$f" "$out/case_file/$(basename "$(dirname "$f")")_$(basename "$f")"
done
for f in "$src"/tables/*.grid.xml "$src"/tests/data/bad/grid_*.xml; do cp "$f" "$out/grid_spec/"; done
for f in "$src"/cases/*/*.polar "$src"/tests/data/bad/*.polar; do
  cp "$f" "$out/polar_file/$(basename "$(dirname "$f")")_$(basename "$f")"
done
"$propload" generate --case "$src/cases/thesis_listing31/case.xml" \
  --grid "$src/tables/thesis_listing31_small.grid.xml" -o "$out/hdf5_table/small.h5" --quiet
"$propload" export "$out/hdf5_table/small.h5" "$out/rt_binary/small.bin" 2>/dev/null
"$propload" generate --case "$src/cases/thesis_listing31/case.xml" \
  --grid "$src/tests/data/cross_flow_small.grid.xml" -o "$out/hdf5_table/cross_flow.h5" --quiet \
  --error-points 0
"$propload" export "$out/hdf5_table/cross_flow.h5" "$out/rt_binary/cross_flow.bin" 2>/dev/null
head -c 256 /dev/urandom >"$out/lookup/random"
printf '\0\0\0\0\0\0\xf8\x7f%.0s' 1 2 3 4 >"$out/lookup/nan"
