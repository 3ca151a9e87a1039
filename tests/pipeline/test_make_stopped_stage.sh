#!/usr/bin/env bash
# The default pipeline (pipelines/gleeble-c45.mk) keeps a heat stage that stopped, on a coarse
# copy of the case (element 2.5 mm): make would delete a failed target (.DELETE_ON_ERROR) or
# count an interrupted one as up to date, so conventions.mk's run-stage moves the tool's stopped
# checkpoint to heat.h5.stopped. Checks:
#   1. a step that does not converge: make fails, heat.h5.stopped holds the tool's stopped
#      checkpoint, heat.h5 is absent (the next make runs the stage again);
#   2. SIGTERM to make's process group mid-run: the same, status "interrupted by SIGTERM";
#      `resume-heat` then finishes it into heat.h5, h5diff-equal (/data, /series, /state) to an
#      uninterrupted run, and removes heat.h5.stopped;
#   3. resume-heat with nothing stopped: exit 2 and a message;
#   4. a complete heat.h5 and a bad option (exit 2, nothing written): heat.h5 is left as it was,
#      not taken for a stopped checkpoint;
#   5. SIGKILL to the heat tool mid-run (as the out-of-memory killer would): heat.h5.partial is
#      left, and a plain `make heat` continues it (conventions.mk, run-resumable-stage) into a
#      heat.h5 h5diff-equal to the uninterrupted run's, leaving no .partial behind.
source "$(dirname "$0")/pipeline_test_lib.sh"
status_of() { "$bin/solidus-info/solidus-info" "$1" | sed -n 's/^  status: *//p'; }
pipeline() { make --no-print-directory -f "$top/pipelines/gleeble-c45.mk" BIN="$bin" "$@"; }

case_dir() {  # case_dir DIR [extra heat.ini lines...]
  local dir=$1
  shift
  mkdir -p "$dir"
  cp "$top"/cases/gleeble-c45/*.ini "$dir/"
  sed -i 's/^element-size = .*/element-size = 0.0025/' "$dir/mesh.ini"
  for line in "$@"; do
    sed -i "/^${line%% =*} =/d" "$dir/heat.ini"
    echo "$line" >> "$dir/heat.ini"
  done
}
case_dir "$work/case"
case_dir "$work/diverging" "newton-max-iterations = 2" "newton-tolerance-K = 1e-9" "dt-min = 0.1"

# 1. A step that does not converge.
out=$work/out1
if pipeline CASE="$work/diverging" OUT="$out" heat > "$work/1.log" 2>&1; then
  fail "make succeeded with a heat stage that cannot converge"
fi
[ ! -e "$out/heat.h5" ] || fail "heat.h5 left in place: the next make would take it for a finished stage"
[ -f "$out/heat.h5.stopped" ] || { cat "$work/1.log"; fail "no heat.h5.stopped after a stage that did not converge"; }
case $(status_of "$out/heat.h5.stopped") in
  "stopped: heat conduction did not converge"*) ;;
  *) fail "heat.h5.stopped has status '$(status_of "$out/heat.h5.stopped")'" ;;
esac
grep -q "kept the stopped checkpoint as $out/heat.h5.stopped" "$work/1.log" || fail "make did not say where it kept the checkpoint"

# 2. SIGTERM to the whole pipeline mid-run, then resume-heat, against an uninterrupted run.
out=$work/out2
pipeline CASE="$work/case" OUT="$out" mesh > /dev/null 2>&1
AFTER_PROGRESS=1 interrupt_stage TERM "$out/heat.h5" "$work/2.log" pipeline CASE="$work/case" OUT="$out" heat
[ ! -e "$out/heat.h5" ] || fail "heat.h5 left in place after SIGTERM"
case $(status_of "$out/heat.h5.stopped") in
  "stopped: interrupted by SIGTERM"*) ;;
  *) cat "$work/2.log"; fail "after SIGTERM heat.h5.stopped has status '$(status_of "$out/heat.h5.stopped" 2>&1)'" ;;
esac
pipeline CASE="$work/case" OUT="$out" resume-heat > "$work/2r.log" 2>&1 || { cat "$work/2r.log"; fail "resume-heat failed"; }
[ "$(status_of "$out/heat.h5")" = complete ] || fail "the resumed heat.h5 is not complete"
[ ! -e "$out/heat.h5.stopped" ] || fail "resume-heat left heat.h5.stopped behind"
pipeline CASE="$work/case" OUT="$out" -q heat || fail "make counts the resumed heat.h5 as out of date"
ref=$work/ref
pipeline CASE="$work/case" OUT="$ref" heat > /dev/null 2>&1
for d in /data /series /state; do
  h5diff -q "$out/heat.h5" "$ref/heat.h5" "$d" || fail "resumed and uninterrupted runs differ in $d"
done

# 3. Nothing to resume.
rc=0
pipeline CASE="$work/case" OUT="$work/empty" resume-heat > "$work/3.log" 2>&1 || rc=$?
[ "$rc" -ne 0 ] || fail "resume-heat with nothing stopped exited 0"
grep -q "no stopped or killed stage to continue" "$work/3.log" || { cat "$work/3.log"; fail "resume-heat gave no reason"; }

# 4. A bad option after a complete run: the complete heat.h5 stays, nothing is called stopped.
case_dir "$work/bad" "dt = -1"
cp -p "$work/case/mesh.ini" "$work/bad/mesh.ini"
before=$(stat -c %i "$ref/heat.h5")
if pipeline CASE="$work/bad" OUT="$ref" heat > "$work/4.log" 2>&1; then fail "make accepted dt = -1"; fi
[ "$(stat -c %i "$ref/heat.h5" 2>/dev/null)" = "$before" ] || fail "a failed start moved or deleted the complete heat.h5"
[ ! -e "$ref/heat.h5.stopped" ] || fail "a run that wrote nothing was kept as stopped"
# 5. SIGKILL to the tool after its first snapshots, then plain make.
out=$work/out5
pipeline CASE="$work/case" OUT="$out" mesh > /dev/null 2>&1
set -m
pipeline CASE="$work/case" OUT="$out" heat > "$work/5.log" 2>&1 &
job=$!
for _ in $(seq 400); do
  [ -e "$out/heat.h5.partial" ] && break
  sleep 0.05
done
sleep 0.3
# The tool alone, found in make's process group (set -m gave the job its own).
tool=$(ps -e -o pid=,pgid=,comm= | awk -v g="$job" '$2 == g && $3 == "solidus-heat" { print $1 }')
[ -n "$tool" ] || fail "no solidus-heat running under make"
kill -KILL $tool
wait "$job" && fail "make exited 0 after its heat tool was killed (the stage finished before the kill?)"
set +m
[ -f "$out/heat.h5.partial" ] || { cat "$work/5.log"; fail "no heat.h5.partial after SIGKILL"; }
[ ! -e "$out/heat.h5" ] || fail "heat.h5 exists after the tool was killed"
pipeline CASE="$work/case" OUT="$out" heat > "$work/5r.log" 2>&1 || { cat "$work/5r.log"; fail "make heat did not continue heat.h5.partial"; }
grep -q "continuing $out/heat.h5.partial" "$work/5r.log" || { cat "$work/5r.log"; fail "make did not say it continued heat.h5.partial"; }
[ ! -e "$out/heat.h5.partial" ] || fail "heat.h5.partial left after the resumed run completed"
for d in /data /series /state; do
  h5diff -q "$out/heat.h5" "$ref/heat.h5" "$d" || fail "the run continued from heat.h5.partial differs from the uninterrupted one in $d"
done
echo "pass"
