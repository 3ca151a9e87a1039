#!/usr/bin/env bash
# The one-stage SPH pipelines (pipelines/sph-scene.mk, here dam-break.mk at a/40 for 0.1 s, one
# thread) keep a stage that was interrupted as sph.h5.stopped, and resume-sph finishes it:
#   1. SIGINT to make's process group mid-run: make fails, sph.h5 is absent, sph.h5.stopped has
#      status "stopped: interrupted by SIGINT";
#   2. resume-sph writes sph.h5 and removes sph.h5.stopped, and make then counts it as up to
#      date; it is h5diff-equal (/data, /series) to an uninterrupted run.
source "$(dirname "$0")/pipeline_test_lib.sh"
status_of() { "$bin/solidus-info/solidus-info" "$1" | sed -n 's/^  status: *//p'; }
pipeline() { make --no-print-directory -f "$top/pipelines/dam-break.mk" BIN="$bin" \
               SPH_ARGS="--dp 0.0025 --end-time 0.1 --snapshot-interval 0.02 --threads 1 --quiet" "$@"; }
out=$work/out
interrupt_stage INT "$out/sph.h5" "$work/1.log" pipeline OUT="$out" sph
[ ! -e "$out/sph.h5" ] || fail "sph.h5 left in place after SIGINT"
case $(status_of "$out/sph.h5.stopped") in
  "stopped: interrupted by SIGINT"*) ;;
  *) cat "$work/1.log"; fail "after SIGINT sph.h5.stopped has status '$(status_of "$out/sph.h5.stopped" 2>&1)'" ;;
esac
pipeline OUT="$out" resume-sph > "$work/2.log" 2>&1 || { cat "$work/2.log"; fail "resume-sph failed"; }
[ "$(status_of "$out/sph.h5")" = complete ] || fail "the resumed sph.h5 is not complete"
[ ! -e "$out/sph.h5.stopped" ] || fail "resume-sph left sph.h5.stopped behind"
pipeline OUT="$out" -q "$out/sph.h5" || fail "make counts the resumed sph.h5 as out of date"
pipeline OUT="$work/ref" sph > /dev/null 2>&1 || fail "the uninterrupted run failed"
for group in /data /series; do
  h5diff "$out/sph.h5" "$work/ref/sph.h5" $group > "$work/diff.log" 2>&1 ||
    { head "$work/diff.log"; fail "the resumed run differs from the uninterrupted one in $group"; }
done
echo "pass"
