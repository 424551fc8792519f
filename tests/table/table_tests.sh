#!/usr/bin/env bash
# Tests of `propload generate`, `inspect` and `export` on real files.
# Usage: table_tests.sh PROPLOAD SOURCE_DIR WORK_DIR TEST
set -euo pipefail
propload=$1 src=$2 work=$3 test=$4
mkdir -p "$work"
cd "$work"
thesis="$src/cases/thesis_listing31/case.xml"
small="$src/tables/thesis_listing31_small.grid.xml"
long="$src/tables/thesis_listing31_resume.grid.xml"
python=/usr/bin/python3

fail() { echo "FAIL: $*"; exit 1; }

case "$test" in
threads)
  # 1 thread and 2 threads give identical datasets.
  "$propload" generate --case "$thesis" --grid "$small" -o one.h5 --threads 1 --quiet
  "$propload" generate --case "$thesis" --grid "$small" -o two.h5 --threads 2 --quiet
  for d in /steady/coefficients /steady/status /unsteady/d_alpha /unsteady/d_beta /unsteady/status; do
    h5diff one.h5 two.h5 "$d" || fail "$d differs between 1 and 2 threads"
  done
  ;;
resume)
  # SIGKILL in the middle, --resume, and the datasets equal an uninterrupted run's.
  "$propload" generate --case "$thesis" --grid "$long" -o full.h5 --threads 2 --quiet
  rm -f killed.h5
  "$propload" generate --case "$thesis" --grid "$long" -o killed.h5 --threads 2 --quiet &
  pid=$!
  sleep 0.3
  kill -9 "$pid" 2>/dev/null || fail "the run ended before it could be killed: make the grid longer"
  wait "$pid" 2>/dev/null || true
  if "$propload" inspect killed.h5 --check >check.txt 2>&1; then fail "an interrupted table passed --check"; fi
  grep -q "incomplete table" check.txt || { cat check.txt; fail "no 'incomplete table' message"; }
  "$propload" inspect killed.h5 --json | grep -q '"complete": 0' || fail "complete is not 0 after the kill"
  "$propload" generate --case "$thesis" --grid "$long" -o killed.h5 --threads 2 --resume >resume.txt 2>&1 || { cat resume.txt; fail "resume failed"; }
  cat resume.txt
  grep -Eq "^killed.h5: [0-9]+ of 300 rows" resume.txt || fail "resume reported no row count"
  if grep -Eq "^killed.h5: 300 of 300 rows" resume.txt; then fail "resume recomputed every row"; fi
  "$propload" inspect killed.h5 --check >/dev/null || fail "the resumed table is not valid"
  h5diff full.h5 killed.h5 /steady/coefficients || fail "resumed coefficients differ"
  h5diff full.h5 killed.h5 /steady/status || fail "resumed status differs"
  ;;
resume_v2)
  # Format 2: a complete table at the output path survives a SIGKILL of its regeneration, the
  # model evaluations made before the kill are kept in OUT.progress, and --resume takes them back
  # and gives the datasets of an uninterrupted run.
  v2="$src/tests/data/cross_flow_resume.grid.xml"
  "$propload" generate --case "$thesis" --grid "$v2" -o full.h5 --threads 2 --quiet --error-points 200
  rm -f killed.h5.progress
  cp full.h5 killed.h5
  # Killed in the unsteady placement, after the steady table's evaluations: the log holds both
  # kinds of record.
  "$propload" generate --case "$thesis" --grid "$v2" -o killed.h5 --threads 2 --error-points 200 2>phases.txt &
  pid=$!
  for _ in $(seq 600); do
    grep -q "placing the unsteady breakpoints" phases.txt && break
    sleep 0.05
  done
  grep -q "placing the unsteady breakpoints" phases.txt || fail "the unsteady placement never started"
  sleep 0.5
  kill -9 "$pid" 2>/dev/null || fail "the run ended before it could be killed: make the grid longer"
  wait "$pid" 2>/dev/null || true
  [[ -s killed.h5.progress ]] || fail "no progress log after the kill"
  "$propload" inspect killed.h5 --check >/dev/null || fail "the killed run damaged the complete table at its output path"
  "$propload" generate --case "$thesis" --grid "$v2" -o killed.h5 --threads 2 --error-points 200 --resume >resume.txt 2>&1 || { cat resume.txt; fail "resume failed"; }
  cat resume.txt
  grep -Eq "[1-9][0-9]* model evaluations taken from killed.h5.progress" resume.txt || fail "resume took nothing from the progress log"
  [[ ! -e killed.h5.progress ]] || fail "the progress log is left after the table was written"
  for d in /steady/J_axial /steady/pitch /steady/J_cross /steady/coefficients /steady/status /unsteady/J_axial /unsteady/pitch /unsteady/J_cross /unsteady/d_alpha /unsteady/d_beta /unsteady/status; do
    h5diff full.h5 killed.h5 "$d" || fail "resumed $d differs"
  done
  ;;
damage)
  # A flipped byte in a chunk and a truncated file are detected; a foreign HDF5 file is refused.
  "$propload" generate --case "$thesis" --grid "$small" -o good.h5 --quiet
  "$propload" inspect good.h5 --check >/dev/null || fail "a good table failed --check"
  cp good.h5 flipped.h5
  $python - <<'PY'
import h5py
with h5py.File('flipped.h5', 'r') as f:
    info = f['/steady/coefficients'].id.get_chunk_info(0)
offset = info.byte_offset + 20
with open('flipped.h5', 'r+b') as f:
    f.seek(offset)
    b = f.read(1)
    f.seek(offset)
    f.write(bytes([b[0] ^ 0xFF]))
PY
  set +e
  "$propload" inspect flipped.h5 --check >out.txt 2>&1; rc=$?
  set -e
  [[ $rc -eq 2 ]] || { cat out.txt; fail "flipped byte: exit $rc, expected 2"; }
  grep -q "checksum" out.txt || { cat out.txt; fail "flipped byte: no checksum message"; }
  head -c $(( $(stat -c %s good.h5) / 2 )) good.h5 > truncated.h5
  set +e
  "$propload" inspect truncated.h5 --check >out.txt 2>&1; rc=$?
  set -e
  [[ $rc -eq 2 ]] || { cat out.txt; fail "truncated: exit $rc, expected 2"; }
  $python -c "import h5py; h5py.File('foreign.h5','w').create_dataset('x', data=[1.0])"
  set +e
  "$propload" inspect foreign.h5 --check >out.txt 2>&1; rc=$?
  set -e
  [[ $rc -eq 2 ]] || { cat out.txt; fail "foreign: exit $rc, expected 2"; }
  grep -q "not a propload table" out.txt || { cat out.txt; fail "foreign: no message"; }
  ;;
file_size_limit)
  # A file size limit (ulimit -f, as a full disk): exit 2 with the reason and the file named, no
  # crash, no half-made file; over a complete table, that table is left as it was.
  set +e
  (ulimit -f 64; "$propload" generate --case "$thesis" --grid "$long" -o limited.h5 --quiet) >out.txt 2>&1; rc=$?
  set -e
  [[ $rc -eq 2 ]] || { cat out.txt; fail "file size limit: exit $rc, expected 2"; }
  grep -q "limited.h5: cannot create the table: .*File too large" out.txt || { cat out.txt; fail "file size limit: no clear message"; }
  [[ ! -e limited.h5 ]] || fail "file size limit: a half-made file is left"
  "$propload" generate --case "$thesis" --grid "$long" -o complete.h5 --quiet
  cp complete.h5 before.h5
  set +e
  (ulimit -f 16; "$propload" generate --case "$thesis" --grid "$small" -o complete.h5 --quiet) >out.txt 2>&1; rc=$?
  set -e
  [[ $rc -eq 2 ]] || { cat out.txt; fail "file size limit over a table: exit $rc, expected 2"; }
  grep -q "complete.h5 is left as it was" out.txt || { cat out.txt; fail "no word on the table at the output path"; }
  cmp complete.h5 before.h5 || fail "the complete table was changed by a failed regeneration"
  [[ ! -e complete.h5.partial ]] || fail "a .partial file is left"
  "$propload" inspect complete.h5 --check >/dev/null || fail "the complete table no longer passes --check"
  # A failed export leaves no stale .partial file.
  set +e
  (ulimit -f 1; "$propload" export complete.h5 complete.bin) >out.txt 2>&1; rc=$?
  set -e
  [[ $rc -eq 2 ]] || { cat out.txt; fail "export past the file size limit: exit $rc, expected 2"; }
  grep -q "complete.bin: cannot write" out.txt || { cat out.txt; fail "export: no message"; }
  [[ ! -e complete.bin.partial && ! -e complete.bin ]] || fail "export: a stale file is left"
  # Format 2: the table file is written last; a limit hit there leaves no table, keeps the
  # progress log, and --resume without the limit finishes from it.
  v2="$src/tests/data/cross_flow_small.grid.xml"
  rm -f limited2.h5 limited2.h5.progress
  set +e
  (ulimit -f 48; "$propload" generate --case "$thesis" --grid "$v2" -o limited2.h5 --quiet --error-points 0) >out.txt 2>&1; rc=$?
  set -e
  [[ $rc -eq 2 ]] || { cat out.txt; fail "format 2, file size limit: exit $rc, expected 2"; }
  grep -q "File too large" out.txt || { cat out.txt; fail "format 2, file size limit: no clear message"; }
  grep -q "rerun with --resume" out.txt || { cat out.txt; fail "format 2: no word on --resume"; }
  [[ ! -e limited2.h5 && ! -e limited2.h5.partial ]] || fail "format 2: a half-made table is left"
  [[ -s limited2.h5.progress ]] || fail "format 2: the progress log is lost"
  "$propload" generate --case "$thesis" --grid "$v2" -o limited2.h5 --error-points 0 --resume >out.txt 2>&1 || { cat out.txt; fail "format 2: resume after the limit failed"; }
  grep -Eq "[1-9][0-9]* model evaluations taken from" out.txt || { cat out.txt; fail "format 2: nothing taken from the progress log"; }
  "$propload" inspect limited2.h5 --check >/dev/null || fail "format 2: the resumed table is not valid"
  # A successful regeneration replaces it.
  "$propload" generate --case "$thesis" --grid "$small" -o complete.h5 --quiet
  "$propload" inspect complete.h5 --json | grep -q '"axis_J_size": 3' || fail "the regenerated table did not replace the old one"
  ;;
user_block)
  # A table behind a user block (h5jam) of a table without a digest (propload 0.1's kind) is read;
  # a table whose digest block h5jam replaced is refused, since its digest cannot be checked.
  "$propload" generate --case "$thesis" --grid "$small" -o plain.h5 --quiet
  $python -c "import h5py; f = h5py.File('plain.h5', 'r+'); del f.attrs['file_digest']"
  { printf 'a user block of another program\n'; head -c 600 /dev/zero; } >block.txt
  h5jam -i plain.h5 -u block.txt -o jammed.h5 --clobber >/dev/null
  head -c 32 jammed.h5 | grep -q "another program" || fail "h5jam wrote no user block"
  [[ "$(head -c 1028 jammed.h5 | tail -c 4)" == $'\x89HDF' ]] || fail "the HDF5 signature is not at 1024"
  "$propload" inspect jammed.h5 --check >out.txt 2>&1 || { cat out.txt; fail "a table behind a user block was refused"; }
  "$propload" lookup --table jammed.h5 --case "$thesis" --J 0.9 --pitch-deg 25 >/dev/null || fail "lookup behind a user block"
  # A table as propload 0.1 wrote it (no user block, no digest), copied object by object.
  $python - <<'PY'
import h5py
with h5py.File('plain.h5', 'r') as f, h5py.File('old.h5', 'w') as g:
    for name in f:
        f.copy(name, g)
    for key, value in f.attrs.items():
        g.attrs[key] = value
PY
  [[ "$(head -c 4 old.h5)" == $'\x89HDF' ]] || fail "the copy has a user block"
  "$propload" inspect old.h5 --check >out.txt 2>&1 || { cat out.txt; fail "a table of propload 0.1 was refused"; }
  "$propload" generate --case "$thesis" --grid "$small" -o digest.h5 --quiet
  h5jam -i digest.h5 -u block.txt -o jammed_digest.h5 --clobber >/dev/null
  set +e
  "$propload" inspect jammed_digest.h5 --check >out.txt 2>&1; rc=$?
  set -e
  [[ $rc -eq 2 ]] && grep -q "digest" out.txt || { cat out.txt; fail "a table without its digest block passed"; }
  ;;
replace_killed)
  # SIGKILL while regenerating over a complete table: the table at the output path is unharmed.
  "$propload" generate --case "$thesis" --grid "$small" -o table.h5 --quiet
  cp table.h5 before.h5
  "$propload" generate --case "$thesis" --grid "$long" -o table.h5 --threads 2 --quiet &
  pid=$!
  sleep 0.3
  kill -9 "$pid" 2>/dev/null || fail "the run ended before it could be killed: make the grid longer"
  wait "$pid" 2>/dev/null || true
  cmp table.h5 before.h5 || fail "a killed regeneration changed the complete table"
  "$propload" inspect table.h5 --check >/dev/null || fail "the table no longer passes --check"
  ;;
mpi)
  # mpirun -np 2 (the MPI build, given as PROPLOAD_MPI_EXECUTABLE) gives the threaded run's datasets.
  mpi_propload=${PROPLOAD_MPI_EXECUTABLE:?}
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
  "$propload" generate --case "$thesis" --grid "$small" -o threads.h5 --threads 2 --quiet
  mpirun -np 2 "$mpi_propload" generate --case "$thesis" --grid "$small" -o ranks.h5 --quiet
  "$propload" inspect ranks.h5 --check >/dev/null || fail "the MPI table is not valid"
  for d in /steady/coefficients /steady/status /unsteady/d_alpha /unsteady/d_beta /unsteady/status; do
    h5diff threads.h5 ranks.h5 "$d" || fail "$d differs between threads and 2 MPI ranks"
  done
  # Format 2, with the breakpoint placement: the ranks share every evaluation and place the same
  # breakpoints as threads do.
  v2="$src/tests/data/cross_flow_resume.grid.xml"
  "$propload" generate --case "$thesis" --grid "$v2" -o threads2.h5 --threads 2 --quiet --error-points 100
  mpirun -np 2 "$mpi_propload" generate --case "$thesis" --grid "$v2" -o ranks2.h5 --quiet --error-points 100
  "$propload" inspect ranks2.h5 --check >/dev/null || fail "the MPI table of format 2 is not valid"
  [[ ! -e ranks2.h5.progress ]] || fail "the MPI run left its progress log"
  for d in /steady/J_axial /steady/pitch /steady/J_cross /steady/coefficients /steady/status /unsteady/J_axial /unsteady/pitch /unsteady/J_cross /unsteady/d_alpha /unsteady/d_beta /unsteady/status; do
    h5diff threads2.h5 ranks2.h5 "$d" || fail "format 2: $d differs between threads and 2 MPI ranks"
  done
  ;;
h5py)
  # h5py reads the file, its dimension scales and its complex data; node values equal
  # `propload eval` and `propload unsteady` at the same points (same tolerance).
  "$propload" generate --case "$thesis" --grid "$small" -o nodes.h5 --quiet
  $python "$src/tests/table/check_nodes.py" "$propload" "$thesis" nodes.h5
  ;;
*)
  fail "unknown test $test"
  ;;
esac
echo "PASS: $test"
