#!/usr/bin/env bash
# Tests of `propload polar xfoil` against Debian's xfoil (skipped, exit 77, when xfoil is
# missing). No X display is used: DISPLAY is unset to prove it. Usage: xfoil_tests.sh PROPLOAD SOURCE_DIR WORK_DIR TEST
set -euo pipefail
propload=$1 src=$2 work=$3 test=$4
mkdir -p "$work"
cd "$work"
fail() { echo "FAIL: $*"; exit 1; }
unset DISPLAY
if [[ "$test" != missing_xfoil ]] && ! command -v xfoil >/dev/null; then
  echo "xfoil not installed: skipped"
  exit 77
fi
case "$test" in
lift_slope)
  # NACA 0012 at Re 1e6: the linear lift slope lies within 10 % of the thin-airfoil 2 pi per rad.
  "$propload" polar xfoil --naca 0012 --re 1e6 --alpha -4:4:1 -o n0012.polar
  /usr/bin/python3 - <<'PY'
import math
rows = [list(map(float, l.split())) for l in open("n0012.polar") if l.strip() and not l.startswith("#")]
a = [math.radians(r[0]) for r in rows]
cl = [r[1] for r in rows]
n = len(a)
ma, mc = sum(a) / n, sum(cl) / n
slope = sum((x - ma) * (y - mc) for x, y in zip(a, cl)) / sum((x - ma) ** 2 for x in a)
print("lift slope %.3f per rad, %.1f %% of 2 pi" % (slope, 100 * slope / (2 * math.pi)))
assert abs(slope / (2 * math.pi) - 1) < 0.10, slope
PY
  ;;
regenerate)
  # The committed cases/nr640_3blade/clarky_re5e4_xfoil.polar, made again: the same numbers.
  "$propload" polar xfoil --coords "$src/validation/airfoil_polars/xfoil699_generated_here/clarky_coordinates_used.dat" \
    --re 5e4 --alpha -12:20:0.5 -o again.polar
  /usr/bin/python3 - "$src/cases/nr640_3blade/clarky_re5e4_xfoil.polar" <<'PY'
import sys
read = lambda p: [tuple(map(float, l.split())) for l in open(p) if l.strip() and not l.startswith("#")]
committed, again = read(sys.argv[1]), read("again.polar")
assert [r[0] for r in committed] == [r[0] for r in again], "different angles converged"
worst = max(max(abs(a[1] - b[1]), abs(a[2] - b[2]) / max(b[2], 1e-3)) for a, b in zip(committed, again))
print("largest difference: %.2e" % worst)
assert worst < 1e-3, worst
PY
  ;;
no_convergence)
  # A shape XFOIL cannot converge (a flat plate of zero thickness, folded): a message, exit 2.
  /usr/bin/python3 -c "
import math
pts = [(1 - 0.5 * (1 - math.cos(math.pi * i / 40)), 0.3 * math.sin(7 * math.pi * i / 40)) for i in range(41)]
pts += [(x, -y) for x, y in reversed(pts[:-1])]
open('bad.dat', 'w').write('wavy\n' + ''.join('%f %f\n' % p for p in pts))"
  set +e
  "$propload" polar xfoil --coords bad.dat --re 1e6 --alpha 0:6:1 --iter 20 -o bad.polar >out.txt 2>&1; rc=$?
  set -e
  cat out.txt | head -5
  [[ $rc -eq 2 ]] || fail "exit $rc, expected 2"
  grep -q "converged at" out.txt || fail "no convergence message"
  [[ ! -e bad.polar ]] || fail "a polar was written"
  ;;
missing_xfoil)
  set +e
  PATH=/nonexistent "$propload" polar xfoil --naca 0012 --re 1e6 --alpha -4:4:1 -o x.polar >out.txt 2>&1; rc=$?
  set -e
  [[ $rc -eq 2 ]] || fail "exit $rc, expected 2"
  grep -q "install the Debian package xfoil" out.txt || { cat out.txt; fail "no package hint"; }
  ;;
bad_coordinates)
  printf 'name\n1.0 0.0\n0.5 abc\n' > unreadable.dat
  set +e
  "$propload" polar xfoil --coords unreadable.dat --re 1e6 --alpha -4:4:1 -o x.polar >out.txt 2>&1; rc=$?
  set -e
  [[ $rc -eq 2 ]] || fail "exit $rc, expected 2"
  grep -q "unreadable.dat:3: coordinates (x y): 'abc' is not a finite number" out.txt || { cat out.txt; fail "no located message"; }
  set +e
  "$propload" polar xfoil --coords nothere.dat --re 1e6 --alpha -4:4:1 -o x.polar >out.txt 2>&1; rc=$?
  set -e
  [[ $rc -eq 2 ]] && grep -q "cannot open airfoil coordinates" out.txt || fail "missing file accepted"
  ;;
*) fail "unknown test $test" ;;
esac
echo "PASS: $test"
