#!/usr/bin/env bash
# The README's test command: installs what is missing (with the MPI packages), builds propload
# with MPI for the 2-rank test, builds the release tree and runs the whole suite with ctest, then
# builds and runs it again with AddressSanitizer and UndefinedBehaviorSanitizer.
# Idempotent; uses sudo only when not root. PROPLOAD_SKIP_SANITIZE=1 skips the sanitizer pass,
# PROPLOAD_MPI=0 the MPI build and its test. When clang is installed, the fuzz harnesses
# (tests/fuzz) run for PROPLOAD_FUZZ_SECONDS (10) each; PROPLOAD_SKIP_FUZZ=1 skips them.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
export PROPLOAD_MPI=${PROPLOAD_MPI:-1}
"$root/scripts/setup.sh"

mpi_args=()
if [[ "$PROPLOAD_MPI" == "1" ]]; then
  echo "== MPI build of propload (parallel HDF5)"
  cmake -S "$root" -B "$root/build-mpi" -DCMAKE_BUILD_TYPE=Release -DPROPLOAD_MPI=ON -DPROPLOAD_BUILD_TESTS=OFF >/dev/null
  cmake --build "$root/build-mpi" -j"$(nproc)" --target propload
  mpi_args=(-DPROPLOAD_MPI_EXECUTABLE="$root/build-mpi/generator/propload")
fi

echo "== release build and tests"
"$root/scripts/build.sh" "$root/build" "${mpi_args[@]}"
ctest --test-dir "$root/build" --output-on-failure -j"$(nproc)"

if [[ "${PROPLOAD_SKIP_SANITIZE:-0}" != "1" ]]; then
  echo "== sanitizer build (ASan + UBSan) and tests"
  "$root/scripts/build.sh" "$root/build-sanitize" -DPROPLOAD_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo "${mpi_args[@]}"
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --test-dir "$root/build-sanitize" --output-on-failure -j"$(nproc)"
fi

clang_cxx=$(command -v clang++ || command -v clang++-14 || true)
clang_c=$(command -v clang || command -v clang-14 || true)
if [[ "${PROPLOAD_SKIP_FUZZ:-0}" != "1" && -n "$clang_cxx" && -n "$clang_c" ]]; then
  echo "== fuzz harnesses (libFuzzer, ${PROPLOAD_FUZZ_SECONDS:-10} s each)"
  cmake -S "$root" -B "$root/build-fuzz" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER="$clang_cxx" \
    -DCMAKE_C_COMPILER="$clang_c" -DPROPLOAD_FUZZ=ON -DPROPLOAD_BUILD_TESTS=OFF -DPROPLOAD_WERROR=OFF \
    -DPROPLOAD_FUZZ_SECONDS="${PROPLOAD_FUZZ_SECONDS:-10}" >/dev/null
  cmake --build "$root/build-fuzz" -j"$(nproc)" --target propload fuzz_case_file fuzz_grid_spec \
    fuzz_polar_file fuzz_rt_binary fuzz_hdf5_table fuzz_lookup
  ctest --test-dir "$root/build-fuzz" -L fuzz --output-on-failure
fi
