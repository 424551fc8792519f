#!/usr/bin/env bash
# One fuzz harness for a fixed time: run_fuzz.sh HARNESS SECONDS CORPUS SEEDS. New inputs go to
# CORPUS (kept between runs); a finding leaves its input in CORPUS/../findings and fails, unless
# PROPLOAD_FUZZ_EXTRA holds libFuzzer options that say otherwise (-fork=1 -ignore_crashes=1).
set -euo pipefail
harness=$1 seconds=$2 corpus=$3 seeds=$4
findings="$(dirname "$corpus")/findings"
mkdir -p "$corpus" "$findings"
export PROPLOAD_FUZZ_DIR=${PROPLOAD_FUZZ_DIR:-$(dirname "$seeds")/polars}
ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1} "$harness" -max_total_time="$seconds" -timeout=10 \
  -rss_limit_mb=3072 -max_len=65536 -artifact_prefix="$findings/" -print_final_stats=1 \
  ${PROPLOAD_FUZZ_EXTRA:-} "$corpus" "$seeds"
