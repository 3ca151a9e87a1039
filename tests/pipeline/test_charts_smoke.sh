#!/usr/bin/env bash
# The reduced charts (make -f pipelines/charts.mk SMALL=1 charts-smoke, with -j2) in a scratch
# RUNS: the accuracy-against-cost charts of the contact of two blocks (2 x 2 SPH and 2 x 2 FEM
# points) and of the cooling cylinder (2 x 2 x 2 FEM points), and the SPH stability map (the 2D tank at dp 0.02 m for 0.3 s, CFL 0.2 and 3 at
# h/dp 1.3 and 2 with Verlet, CFL 0.6 symplectic), and the solidification map (the closed box at
# the default solid viscosity and CFL 0.2 with both integrators, its reference at CFL 0.1), and
# the heat solvers' map (mushy range 1 and 16 K, k_l/k_s 1 and 4, SPH at dp 0.5 mm and FE at
# 0.5 mm, references of 200 finite volumes). Checks:
#   1. each chart's PNG and the CSV of its numbers are written, with one row per point;
#   2. the contact chart's errors are finite and below the 60 K jump for the stable settings
#      (SPH thermal-dt-factor 0.1, every FEM point), and the case file's setting is marked; the
#      cylinder's within 10 K of the series;
#   3. the map's CFL 3 runs were stopped by the guard, their criterion named in the CSV and in
#      the checkpoint's status (solidus-info), and its CFL 0.2 runs ran to their end;
#   4. the solidification map's Verlet point was stopped by the guard, its symplectic point and
#      its reference ran to the end within 1 % of M/rho_s;
#   5. the heat map has its 8 points, every run reached 10 s with a finite front error (under
#      10 % for FE, 15 % for SPH at this coarse dp) and its reference was finite;
#   6. a second make runs nothing.
source "$(dirname "$0")/pipeline_test_lib.sh"
charts() { make --no-print-directory -j2 -f "$top/pipelines/charts.mk" SMALL=1 BIN="$bin" RUNS="$work" "$@"; }
charts charts-smoke > "$work/1.log" 2>&1 || { cat "$work/1.log"; fail "make charts-smoke failed"; }
fig=$work/figures
for f in contact_conduction_accuracy fem_transient_cylinder_accuracy sph_stability_map solidification_stability \
         heat_stability_map; do
  [ -s "$fig/$f.png" ] || fail "no $f.png"
  [ -s "$fig/$f.csv" ] || fail "no $f.csv"
done
/usr/bin/python3 - "$fig" <<'PY' || fail "the charts' numbers are not as expected"
import csv, math, sys
fig = sys.argv[1]
rows = list(csv.DictReader(open(f"{fig}/contact_conduction_accuracy.csv")))
assert len(rows) == 8, f"{len(rows)} contact rows, expected 8"
assert {r["method"] for r in rows} == {"SPH", "FEM"}
for r in rows:
    e = float(r["error_K"])
    if r["method"] == "FEM" or float(r["time_step_setting"]) == 0.1:
        assert math.isfinite(e) and 0 < e < 60, f"error {e} K of {r}"
assert sum(int(r["default"]) for r in rows) >= 1, "the case file's setting is not among the points"
rows = list(csv.DictReader(open(f"{fig}/fem_transient_cylinder_accuracy.csv")))
assert len(rows) == 8, f"{len(rows)} cylinder rows, expected 8"
for r in rows:  # every setting of the reduced sweep lies within 2 % of the 500 K range
    assert 0 < float(r["error_K"]) < 10, r
rows = list(csv.DictReader(open(f"{fig}/sph_stability_map.csv")))
assert len(rows) == 5, f"{len(rows)} stability rows, expected 5"
assert sum(r["integrator"] == "symplectic" for r in rows) == 1
for r in rows:
    if float(r["cfl"]) == 3:
        assert r["verdict"] == "guard" and r["criterion"], r
    else:
        assert r["verdict"] in ("stable", "inaccurate") and math.isfinite(float(r["pressure_error"])), r
rows = list(csv.DictReader(open(f"{fig}/solidification_stability.csv")))
assert len(rows) == 3, f"{len(rows)} solidification rows, expected 3"
for r in rows:
    if r["integrator"] == "verlet":
        assert r["verdict"] == "guard" and r["criterion"], r
    else:
        assert r["verdict"] == "stable" and abs(float(r["volume_error"])) < 0.01, r
assert sum(r["role"] == "reference" for r in rows) == 1
rows = list(csv.DictReader(open(f"{fig}/heat_stability_map.csv")))
assert len(rows) == 8, f"{len(rows)} heat map rows, expected 8"
assert {r["method"] for r in rows} == {"SPH", "FE"}
for r in rows:
    e = float(r["error_pct"])
    assert r["verdict"] in ("stable", "inaccurate") and math.isfinite(float(r["reference_mm"])), r
    assert math.isfinite(e) and abs(e) < (10 if r["method"] == "FE" else 15), r
PY
status=$("$bin/solidus-info/solidus-info" "$work/hydrostatic-tank-2d/stability/dp0.02-h1.3-cfl3.h5" | sed -n 's/^  status: *//p')
case $status in
  "stopped: "*" at step "*) ;;
  *) fail "the guard-stopped run's status is '$status'" ;;
esac
grep -q "$(echo "$status" | sed 's/^stopped: //; s/ at step.*//')" "$fig/sph_stability_map.csv" || fail "the CSV does not name the criterion '$status'"
charts charts-smoke > "$work/2.log" 2>&1 || { cat "$work/2.log"; fail "the second make failed"; }
! grep -q "solidus-sph --\|solidus-heat --\|solidus_studies" "$work/2.log" || { cat "$work/2.log"; fail "the second make ran something"; }
echo "pass"
