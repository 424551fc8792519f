#!/usr/bin/env bash
# A hostile copy of a good table (damage_table.py) is refused by the runtime's loader (through
# `propload inspect --check` and `propload lookup`) with exit 2 and the expected message, and
# `propload inspect` without --check does not crash on it.
# Usage: hostile_tables.sh PROPLOAD SOURCE_DIR GOOD_TABLE WORK_DIR DEFECT REGEX
set -uo pipefail
propload=$1 src=$2 good=$3 work=$4 defect=$5 regex=$6
mkdir -p "$work"
bad="$work/$defect.h5"
/usr/bin/python3 "$src/tests/hostile/damage_table.py" "$good" "$bad" "$defect" || exit 1
fail() { echo "FAIL: $defect: $*"; exit 1; }
out=$("$propload" inspect "$bad" --check 2>&1); rc=$?
[[ $rc -eq 2 ]] || fail "inspect --check: exit $rc, expected 2: $out"
grep -Eq -- "$regex" <<<"$out" || fail "inspect --check: no /$regex/ in: $out"
grep -q -- "$bad" <<<"$out" || fail "inspect --check: the message does not name the file: $out"
out=$("$propload" lookup --table "$bad" --case "$src/cases/thesis_listing31/case.xml" --J 0.9 \
  --pitch-deg 25 2>&1); rc=$?
[[ $rc -eq 2 ]] || fail "lookup: exit $rc, expected 2: $out"
"$propload" inspect "$bad" >/dev/null 2>&1; rc=$?
[[ $rc -eq 0 || $rc -eq 2 ]] || fail "inspect: exit $rc (a crash?)"
echo "PASS: $defect"
