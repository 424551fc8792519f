#!/usr/bin/env bash
# Hostile input files and values, made here from the descriptions in issue 13: each must end in
# exit 2 with a message naming the file or option, and without a crash.
# Usage: hostile_inputs.sh PROPLOAD SOURCE_DIR WORK_DIR TEST
set -euo pipefail
propload=$1 src=$2 work=$3 test=$4
mkdir -p "$work"
cd "$work" || exit 1
bad="$src/tests/data/bad"
navy="$src/cases/navy5868-9/case.xml"
thesis="$src/cases/thesis_listing31/case.xml"
expect() { bash "$src/tests/cli/expect.sh" "$@"; }

# A grid over the given J, pitch_deg and alpha_deg, beta_deg axes (XML fragments).
grid() {
  printf '<TableGrid name="hostile">\n<Axis name="J">%s</Axis>\n<Axis name="pitch_deg">%s</Axis>\n' "$1" "$2"
  printf '<Axis name="alpha_deg">%s</Axis>\n<Axis name="beta_deg">%s</Axis>\n</TableGrid>\n' "$3" "$4"
}
generate() { expect 2 "$1" -- "$propload" generate --case "$thesis" --grid "$2" -o "$work/never.h5" --quiet; }

case "$test" in
entity_expansion)
  # 200 KB that reference one 60 KB entity 50 000 times: 3 GB once expanded.
  /usr/bin/python3 - <<'PY'
ent = "x" * 60000
refs = "&e;" * 50000
with open("bomb.xml", "w") as f:
    f.write('<?xml version="1.0"?>\n<!DOCTYPE Propeller [\n<!ENTITY e "%s">\n]>\n' % ent)
    f.write('<Propeller name="%s"/>\n' % refs)
PY
  expect 2 "bomb.xml:3: entity declarations are not allowed in a case file" -- \
    "$propload" eval --case bomb.xml --J 0.5 --pitch-deg 20
  printf '<!DOCTYPE TableGrid [\n<!ENTITY e "0.5">\n]>\n<TableGrid>&e;</TableGrid>\n' >entity.grid.xml
  generate "entity.grid.xml:2: entity declarations are not allowed in a grid file" entity.grid.xml
  # 100 000 nested elements (a recursive tree would overflow the stack): refused at level 257.
  /usr/bin/python3 -c "print('<Propeller>' + '<a>' * 100000 + '</a>' * 100000 + '</Propeller>')" >deep.xml
  expect 2 "deep.xml:1: elements nested deeper than 256" -- "$propload" eval --case deep.xml --J 0.5 --pitch-deg 20
  # An empty element refused at its start: expat still reports its end, which must not close its parent.
  /usr/bin/python3 -c "print('<Propeller>' + '<a>' * 255 + '<a/>' + '</a>' * 255 + '</Propeller>')" >deep_empty.xml
  expect 2 "deep_empty.xml:1: elements nested deeper than 256" -- "$propload" eval --case deep_empty.xml --J 0.5 --pitch-deg 20
  ;;
dev_zero)
  # /dev/zero read as every kind of input: refused without reading it to the end.
  expect 2 "/dev/zero: case file larger than 16 MiB" -- "$propload" eval --case /dev/zero --J 0.5 --pitch-deg 20
  generate "/dev/zero: grid file larger than 16 MiB" /dev/zero
  expect 2 "/dev/zero: polar file larger than 16 MiB" -- "$propload" polar extend /dev/zero "$work/never.polar"
  expect 2 "/dev/zero: not a regular file" -- "$propload" lookup --table /dev/zero --case "$navy" --J 0.5 --pitch-deg 20
  expect 2 "/dev/zero: (not a regular file|cannot open as HDF5)" -- "$propload" inspect /dev/zero --check
  expect 2 "/dev/zero: not a regular file" -- "$propload" export /dev/zero "$work/never.bin"
  ;;
grid_row_count_wrap)
  # Four axes of 65536 points: 2^64 points, which wrapped to 0 in the row count.
  grid '<Range start="0" stop="19.9997" step="0.00030517578125"/>' \
       '<Range start="0" stop="65535" step="1"/>' \
       '<Range start="-90" stop="89.99" step="0.00274658203125"/>' \
       '<Range start="-90" stop="89.99" step="0.00274658203125"/>' >wrap.grid.xml
  (( $(stat -c %s wrap.grid.xml) < 600 )) || { echo "the grid file is not small"; exit 1; }
  generate "wrap.grid.xml:1: the grid has more than 10000000 points in one table" wrap.grid.xml
  ;;
grid_too_many_points)
  # 10^12 points: exit 2 naming the limit, not std::bad_alloc.
  grid '<Range start="0" stop="9.999" step="0.001"/>' '<Range start="0" stop="9999" step="1"/>' \
       '<Range start="-90" stop="89.99" step="0.018"/>' '<Values>0</Values>' >huge.grid.xml
  generate "huge.grid.xml:1: the grid has more than 10000000 points in one table" huge.grid.xml
  grid '<Range start="0" stop="1" step="1e-7"/>' '<Values>0</Values>' '<Values>0</Values>' \
       '<Values>0</Values>' >long.grid.xml
  generate "long.grid.xml:2: axis 'J': range too long" long.grid.xml
  ;;
grid_beyond_the_model)
  # J up to 1e300 stored inf as "converged"; a subnormal axis spacing; a tolerance of 1e-300.
  grid '<Values>0.5 1e300</Values>' '<Values>20</Values>' '<Values>0</Values>' '<Values>0</Values>' >far.grid.xml
  generate "far.grid.xml:1: axis 'J': advance ratios must not exceed 20" far.grid.xml
  grid '<Values>0.5</Values>' '<Values>20 20.0000000000001</Values>' '<Values>0</Values>' '<Values>0</Values>' >narrow.grid.xml
  generate "narrow.grid.xml:1: axis 'pitch_deg': cell 0 is too narrow" narrow.grid.xml
  sed 's#</TableGrid>#<Options tolerance="1e-300"/></TableGrid>#' far.grid.xml >tol.grid.xml
  generate "tol.grid.xml:6: tolerance must lie in .1e-7, 0.1." tol.grid.xml
  sed 's#</TableGrid>#<Axis name="freq"><Values>0 1e7</Values></Axis><Options tables="unsteady"/></TableGrid>#' \
    "$bad/grid_nan.xml" | sed 's/0 nan/0/' >freq.grid.xml
  generate "freq.grid.xml:1: axis 'freq': frequencies .f/n. must not exceed 100" freq.grid.xml
  ;;
values_beyond_the_model)
  # eval --J 1e154 read past the polar spline; 1e308 gave -inf "converged"; --freq 1e308 NaN.
  expect 2 "--J must not exceed 20" -- "$propload" eval --case "$navy" --J 1e154 --beta75-deg 25
  expect 2 "--J must not exceed 20" -- "$propload" eval --case "$navy" --J 1e308 --beta75-deg 25 --json
  expect 2 "--freq .f/n. must not exceed 100" -- "$propload" unsteady --case "$navy" --J 0.8 \
    --beta75-deg 25 --freq 1e308 --wrt alpha
  expect 2 "--freq .f/n. must not exceed 100" -- "$propload" unsteady --case "$navy" --J 0.8 \
    --beta75-deg 25 --freq 0:1e10:1e9 --wrt alpha
  expect 2 "--tol must lie in .1e-7, 0.1." -- "$propload" eval --case "$navy" --J 0.6 --beta75-deg 25 --tol 1e-300
  sed 's/tipRadius="1.0"/tipRadius="1e300"/' "$bad/good.xml" >tip.xml
  cp "$bad/good_polar.polar" .
  expect 2 "tip.xml:2: tipRadius must not exceed 50 .metres." -- "$propload" eval --case tip.xml --J 0.5 --pitch-deg 20
  ;;
small_defects)
  # polar extend --cd-max 0 / --aspect-ratio 0 silently used the default; negative cD accepted;
  # a 10 MB token was echoed whole in the message.
  expect 2 "--cd-max must be positive" -- "$propload" polar extend "$bad/good_polar.polar" out.polar --cd-max 0
  expect 2 "--aspect-ratio must be positive" -- "$propload" polar extend "$bad/good_polar.polar" out.polar --aspect-ratio 0
  [[ ! -e out.polar ]] || { echo "a polar was written"; exit 1; }
  printf '# alpha_deg cL cD\n-10 -0.8 0.02\n-5 -0.3 0.01\n0 0.2 0.008\n5 0.7 -0.01\n10 1.1 0.02\n' >negative.polar
  expect 2 "negative.polar:5: cD must not be negative" -- "$propload" polar extend negative.polar out.polar
  /usr/bin/python3 -c "print('0 0 ' + '1' * 10000000 + 'x')" >long_token.polar
  out=$("$propload" polar extend long_token.polar out.polar 2>&1) && { echo "a 10 MB token was accepted"; exit 1; }
  (( ${#out} < 1000 )) || { echo "the message is ${#out} characters long"; exit 1; }
  grep -q "(10000001 characters)" <<<"$out" || { echo "no excerpt in: $out"; exit 1; }
  ;;
report_geometry)
  # A NACA-report blade table (0.2 R to 0.975 R, hub 0.15 R): extended with a warning naming the
  # span given; --strict-geometry (every command) and geometrySpan="strict" refuse it.
  cp "$bad/good_polar.polar" .
  sed -e 's/hubRadius="0.2"/hubRadius="0.15" radialCoordinate="rOverR"/' \
      -e 's/^      0.0 /      0.2 /' -e 's/^      1.0 /      0.975 /' "$bad/good.xml" >report.xml
  expect 0 "warning: report.xml:3: ChordTable covers r/R 0.2 to 0.975 only: extended linearly" -- \
    "$propload" eval --case report.xml --J 0.5 --pitch-deg 20
  expect 2 "report.xml:3: ChordTable: the table must span the blade" -- \
    "$propload" eval --case report.xml --J 0.5 --pitch-deg 20 --strict-geometry
  grid '<Values>0.5</Values>' '<Values>20</Values>' '<Values>0</Values>' '<Values>0</Values>' >one.grid.xml
  expect 2 "report.xml:3: ChordTable: the table must span the blade" -- \
    "$propload" generate --case report.xml --grid one.grid.xml -o "$work/never.h5" --strict-geometry
  sed 's/radialCoordinate="rOverR"/radialCoordinate="rOverR" geometrySpan="strict"/' report.xml >strict.xml
  expect 2 "strict.xml:3: ChordTable: the table must span the blade" -- \
    "$propload" eval --case strict.xml --J 0.5 --pitch-deg 20
  ;;
*)
  echo "unknown test $test"; exit 1
  ;;
esac
