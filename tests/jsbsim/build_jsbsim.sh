#!/bin/bash
# Builds the JSBSim program from a source checkout into a cache outside the clone, once per
# source location; later runs reuse it (cmake rebuilds only what changed). Prints the path of the
# JSBSim executable on stdout; build output goes to stderr.
# Usage: build_jsbsim.sh JSBSIM_SOURCE_DIR
# Exit 77 (ctest's skip code) when the source is absent.
set -euo pipefail
source_dir=${1-}
if [[ -z "$source_dir" ]]; then
  echo "SKIP: no JSBSim source given (-DPROPLOAD_JSBSIM_SOURCE is empty)" >&2
  exit 77
fi
if [[ ! -f "$source_dir/CMakeLists.txt" || ! -d "$source_dir/src" ]]; then
  echo "SKIP: no JSBSim source at '$source_dir' (set -DPROPLOAD_JSBSIM_SOURCE=DIR to a JSBSim checkout)" >&2
  exit 77
fi
source_dir=$(realpath "$source_dir")
key=$(printf '%s' "$source_dir" | sha256sum | cut -c1-12)
build_dir="${XDG_CACHE_HOME:-$HOME/.cache}/propload/jsbsim-$key"
mkdir -p "$build_dir"
exec 9>"$build_dir.lock"
flock 9
if [[ ! -f "$build_dir/CMakeCache.txt" ]]; then
  cmake -S "$source_dir" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DBUILD_PYTHON_MODULE=OFF \
    -DBUILD_DOCS=OFF >&2
fi
nice cmake --build "$build_dir" --target JSBSim -j"${PROPLOAD_JSBSIM_JOBS:-2}" >&2
program=$(find "$build_dir" -type f -name JSBSim -perm -u+x | head -n1)
if [[ -z "$program" ]]; then
  echo "error: the JSBSim build in '$build_dir' produced no JSBSim program" >&2
  exit 1
fi
echo "$program"
