#!/usr/bin/env bash
# compare_digests.sh DIGEST DIGEST_BASELINE TABLE...: the two builds' digests of every entry
# point's lookups (lookup_digest.cpp) must be equal.
set -euo pipefail
shipped=$1 baseline=$2
shift 2
a=$("$shipped" "$@")
b=$("$baseline" "$@")
echo "$a"
if [[ "$a" != "$b" ]]; then
  echo "the baseline x86-64 build differs:"
  diff <(echo "$a") <(echo "$b") || true
  exit 1
fi
echo "equal bit for bit to the baseline x86-64 build"
