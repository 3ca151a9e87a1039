#!/usr/bin/env bash
# restart-from-heat of the default pipeline (pipelines/gleeble-c45.mk), on a coarse copy of the
# case (element 2.5 mm, seed dp 1 mm) in a scratch OUT. Checks:
#   1. `make -n restart-from-heat` deletes nothing (a recipe line with $(MAKE) runs even under
#      -n, so the rm must not share it) and names the sub-make's makefile, not conventions.mk;
#   2. `make restart-from-heat` runs (its sub-make once recursed into conventions.mk and
#      failed): heat.h5 and seed.h5 are new files, mesh.h5 is the same file, summary.txt (through
#      the hybrid and pores stages, 0.02 s of solidification) and report.txt are written, and
#      make then counts everything as up to date;
#   3. pipelines/charts.mk's heating chart hands the decision to this pipeline: `make -n heating`
#      lists no heat stage while heat.h5 is up to date, and the heat stage once mesh.h5 is newer
#      (its rule for heat.h5 once had no prerequisites, so it never saw the change).
source "$(dirname "$0")/pipeline_test_lib.sh"
out=$work/runs/gleeble-c45  # where charts.mk (RUNS) looks for it
pipeline() { make --no-print-directory -f "$top/pipelines/gleeble-c45.mk" BIN="$bin" CASE="$work/case" OUT="$out" "$@"; }

mkdir -p "$work/case"
cp "$top"/cases/gleeble-c45/*.ini "$work/case/"
sed -i 's/^element-size = .*/element-size = 0.0025/' "$work/case/mesh.ini"
sed -i 's/^dp = .*/dp = 1e-3/' "$work/case/seed.ini"
sed -i 's/^end-time = .*/end-time = 0.02/' "$work/case/sph.ini"
pipeline all > "$work/first.log" 2>&1 || { cat "$work/first.log"; fail "the first run of the pipeline failed"; }
mesh=$(stamp "$out/mesh.h5")
heat=$(stamp "$out/heat.h5")
seed=$(stamp "$out/seed.h5")

# 1. A dry run deletes nothing.
pipeline -n restart-from-heat > "$work/dry.log" 2>&1 || { cat "$work/dry.log"; fail "make -n restart-from-heat failed"; }
[ -f "$out/heat.h5" ] && [ "$(stamp "$out/heat.h5")" = "$heat" ] || fail "make -n restart-from-heat deleted heat.h5"
[ -f "$out/seed.h5" ] || fail "make -n restart-from-heat deleted seed.h5"
grep -qF "rm -f $out/heat.h5* $out/seed.h5*" "$work/dry.log" || { cat "$work/dry.log"; fail "the dry run does not show the rm"; }
grep -q -- "-f $top/pipelines/gleeble-c45.mk all" "$work/dry.log" ||
  { cat "$work/dry.log"; fail "the sub-make is not called on gleeble-c45.mk"; }

# 2. The real restart.
pipeline restart-from-heat > "$work/restart.log" 2>&1 || { cat "$work/restart.log"; fail "make restart-from-heat failed"; }
[ "$(stamp "$out/mesh.h5")" = "$mesh" ] || fail "restart-from-heat rebuilt mesh.h5"
[ "$(stamp "$out/heat.h5")" != "$heat" ] || fail "restart-from-heat did not rebuild heat.h5"
[ "$(stamp "$out/seed.h5")" != "$seed" ] || fail "restart-from-heat did not rebuild seed.h5"
grep -q "stage:      seed" "$out/summary.txt" || fail "restart-from-heat did not write summary.txt"
grep -q "stage:      pores" "$out/summary.txt" || fail "the summary does not reach the pores stage"
grep -q "centre below the solidus after" "$out/report.txt" || fail "the pipeline wrote no report.txt"
pipeline -q "$out/summary.txt" || fail "make counts the restarted pipeline as out of date"

# 3. The chart's dry run sees through to the heat stage's own prerequisites.
charts() { make --no-print-directory -n -f "$top/pipelines/charts.mk" BIN="$bin" CASE="$work/case" RUNS="$work/runs" heating; }
charts > "$work/charts1.log" 2>&1 || { cat "$work/charts1.log"; fail "make -n heating failed"; }
! grep -q "solidus-heat --config" "$work/charts1.log" || { cat "$work/charts1.log"; fail "make -n heating would rerun an up-to-date heat stage"; }
touch "$out/mesh.h5"
charts > "$work/charts2.log" 2>&1 || { cat "$work/charts2.log"; fail "make -n heating failed"; }
grep -q "solidus-heat --config" "$work/charts2.log" || { cat "$work/charts2.log"; fail "make -n heating does not rebuild heat.h5 after mesh.h5 changed"; }
echo "pass"
