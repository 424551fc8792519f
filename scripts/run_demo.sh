#!/usr/bin/env bash
# The README's main command: installs what is missing, builds, generates the bundled reference
# table (tables/thesis_listing31.grid.xml, the thesis Listing 3.1 propeller) and prints a few
# table lookups next to direct evaluation of the model. Idempotent; uses sudo only when not root.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
PROPLOAD_MPI=${PROPLOAD_MPI:-0} "$root/scripts/setup.sh"
"$root/scripts/build.sh" "$root/build"
propload="$root/build/generator/propload"
case_file="$root/cases/thesis_listing31/case.xml"
table="$root/build/tables/thesis_listing31.h5"
mkdir -p "$root/build/tables"

grid="$root/tables/thesis_listing31.grid.xml"
# Regenerated when missing, damaged, or made from another version of the grid.
grid_sha256=$(sha256sum "$grid" | cut -d' ' -f1)
if ! "$propload" inspect "$table" --check --json 2>/dev/null | grep -q "\"grid_sha256\": \"$grid_sha256\""; then
  echo "== generating the bundled table $table"
  "$propload" generate --case "$case_file" --grid "$grid" -o "$table"
fi
"$propload" inspect "$table"

echo "== table lookups (runtime) next to direct evaluation (model)"
"$propload" lookup --table "$table" --case "$case_file" --J 0.9 --pitch-deg 25 --alpha-deg 0
"$propload" lookup --table "$table" --case "$case_file" --J 1.1 --pitch-deg 30 --alpha-deg 7 --beta-deg 2
"$propload" lookup --table "$table" --case "$case_file" --J 1.5 --pitch-deg 40 --alpha-deg 15 --beta-deg -4
echo "== every inflow direction: a push-over with sideslip, and a steep climb"
"$propload" lookup --table "$table" --case "$case_file" --J 0.8 --pitch-deg 25 --alpha-deg -20 --beta-deg 35
"$propload" lookup --table "$table" --case "$case_file" --J 0.6 --pitch-deg 20 --alpha-deg 60

echo "== the runtime in a 1 kHz simulation loop (runtime/examples/pitching_manoeuvre.c), every 0.1 s"
"$root/build/runtime/pitching_manoeuvre" "$table" 25 | head -8
