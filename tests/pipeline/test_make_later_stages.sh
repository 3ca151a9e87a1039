#!/usr/bin/env bash
# A tiny pipeline end to end (pipelines/contact-conduction.mk: mesh -> heat -> its error, and
# the SPH run -> its error, then the table of both), in a scratch folder on a copy of the case
# files, then one stage's parameters changed at a time. Checks, from the outputs' modification
# times (to the nanosecond) and make's own output:
#   1. the first run (make with no goal: all) makes every output, and make then counts everything
#      as up to date;
#   2. a changed heat.ini (dt 0.05 -> 0.1) re-runs the heat stage and what follows from it (its
#      error, the table), not the mesh and not the SPH run; the new heat.h5 records dt = 0.1;
#   3. a changed mesh.ini re-runs the mesh and the heat stage, not the SPH run;
#   4. a changed sph.ini re-runs the SPH run and the table only;
#   5. a sweep that was interrupted (one point's run and row missing, as make leaves a point it
#      interrupted, and no table yet) makes that point alone, the others are kept;
#   6. a point added to the sweep's list is run alone and joins the table.
source "$(dirname "$0")/pipeline_test_lib.sh"
out=$work/out
pipeline() { make --no-print-directory -f "$top/pipelines/contact-conduction.mk" BIN="$bin" CASE="$work/case" OUT="$out" "$@"; }
files=(mesh.h5 heat.h5 heat.row.csv sph.h5 sph.row.csv errors.csv)
declare -A before
record() { for f in "${files[@]}"; do before[$f]=$(stamp "$out/$f"); done; }
# expect "remade..." -- "kept...": each remade file has a new time, each kept one its old time.
expect() {
  local kept=0 f
  for f in "$@"; do
    if [ "$f" = "--" ]; then kept=1; continue; fi
    if [ $kept = 0 ]; then [ "$(stamp "$out/$f")" != "${before[$f]}" ] || fail "$what: $f was not remade"
    else [ "$(stamp "$out/$f")" = "${before[$f]}" ] || fail "$what: $f was remade"; fi
  done
}
mkdir -p "$work/case"
cp "$top"/cases/contact-conduction/*.ini "$work/case/"
# Coarser than the case: seconds, not more.
sed -i 's/^dp = .*/dp = 0.001/' "$work/case/sph.ini"
sed -i 's/^element-size = .*/element-size = 0.001/' "$work/case/mesh.ini"

# 1. Everything, then nothing.
what="first run"
pipeline > "$work/1.log" 2>&1 || { cat "$work/1.log"; fail "the first run (the default goal) failed"; }
for f in "${files[@]}"; do [ -s "$out/$f" ] || fail "first run: no $f"; done
[ "$(grep -c '' "$out/errors.csv")" = 3 ] || fail "errors.csv does not hold a header and two rows"
pipeline -q "$out/errors.csv" || fail "make counts the finished pipeline as out of date"
record

# 2. The heat stage's parameters.
what="heat.ini changed"
sed -i 's/^dt = .*/dt = 0.1/' "$work/case/heat.ini"
pipeline all > "$work/2.log" 2>&1 || { cat "$work/2.log"; fail "$what: make failed"; }
expect heat.h5 heat.row.csv errors.csv -- mesh.h5 sph.h5 sph.row.csv
grep -q "solidus-heat --quiet --config $work/case/heat.ini" "$work/2.log" || fail "$what: make's output shows no heat run"
! grep -q "solidus-mesh\|solidus-sph" "$work/2.log" || { cat "$work/2.log"; fail "$what: make ran the mesh or the SPH stage"; }
/usr/bin/python3 -c "import h5py, sys; sys.exit(0 if 'dt=0.1\n' in h5py.File(sys.argv[1]).attrs['config'] else 1)" \
  "$out/heat.h5" || fail "$what: heat.h5 does not record dt = 0.1"
grep -q "^FEM,0.001,nan,0.1," "$out/errors.csv" || fail "$what: errors.csv has no FEM row at dt 0.1"
record

# 3. The mesh's parameters.
what="mesh.ini changed"
sed -i 's/^element-size = .*/element-size = 0.002/' "$work/case/mesh.ini"
pipeline all > "$work/3.log" 2>&1 || { cat "$work/3.log"; fail "$what: make failed"; }
expect mesh.h5 heat.h5 heat.row.csv errors.csv -- sph.h5 sph.row.csv
! grep -q "solidus-sph" "$work/3.log" || fail "$what: make ran the SPH stage"
record

# 4. The SPH run's parameters.
what="sph.ini changed"
sed -i 's/^thermal-dt-factor = .*/thermal-dt-factor = 0.2/' "$work/case/sph.ini"
pipeline all > "$work/4.log" 2>&1 || { cat "$work/4.log"; fail "$what: make failed"; }
expect sph.h5 sph.row.csv errors.csv -- mesh.h5 heat.h5 heat.row.csv
! grep -q "solidus-mesh\|solidus-heat" "$work/4.log" || fail "$what: make ran the mesh or the heat stage"

# 5. A sweep of four points, one of them lost as an interrupt leaves it.
what="interrupted sweep"
sweep() { pipeline SPH_DPS="0.001" SPH_CS="0.1 0.2" SPH_HS= FEM_SIZES="0.002" FEM_DTS="0.2 0.1" "$@"; }
sweep -j2 sweep > "$work/5.log" 2>&1 || { cat "$work/5.log"; fail "$what: the sweep failed"; }
[ "$(grep -c '' "$out/sweep/table.csv")" = 5 ] || fail "$what: the table does not hold a header and four rows"
kept=$(stamp "$out/sweep/sph-dp0.001-C0.1.h5")
rm -f "$out/sweep/fem-e0.002-dt0.1.h5" "$out/sweep/fem-e0.002-dt0.1.row.csv" "$out/sweep/table.csv"
sweep -j2 sweep > "$work/5b.log" 2>&1 || { cat "$work/5b.log"; fail "$what: the continued sweep failed"; }
[ "$(grep -c 'solidus-heat\|solidus-sph\|solidus-mesh' "$work/5b.log")" = 1 ] || { cat "$work/5b.log"; fail "$what: not exactly one run"; }
grep -q -- "--dt 0.1 .*--output $out/sweep/fem-e0.002-dt0.1.h5" "$work/5b.log" || fail "$what: the lost point was not run"
[ "$(stamp "$out/sweep/sph-dp0.001-C0.1.h5")" = "$kept" ] || fail "$what: a finished point was run again"
[ "$(grep -c '' "$out/sweep/table.csv")" = 5 ] || fail "$what: the table lost rows"

# 6. A point added to a finished sweep is run and joins its table (under .SECONDARY make would
#    otherwise count the table as up to date: conventions.mk, point-list).
what="sweep with a point added"
pipeline SPH_DPS="0.001" SPH_CS="0.1 0.2 0.05" SPH_HS= FEM_SIZES="0.002" FEM_DTS="0.2 0.1" sweep > "$work/6.log" 2>&1 ||
  { cat "$work/6.log"; fail "$what: the sweep failed"; }
[ "$(grep -c 'solidus-heat\|solidus-sph\|solidus-mesh' "$work/6.log")" = 1 ] || { cat "$work/6.log"; fail "$what: not exactly one run"; }
[ "$(grep -c '' "$out/sweep/table.csv")" = 6 ] || fail "$what: the table does not hold the new point"
echo "pass"
