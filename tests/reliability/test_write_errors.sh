#!/usr/bin/env bash
# Failed snapshot writes (issue 23): solidus-heat and solidus-sph writing a run that does not
# fit, under a file-size limit (ulimit -f: the tools ignore SIGXFSZ, so the write fails with
# EFBIG) and, where the test may mount one (root), on a full tmpfs (ENOSPC). Each must end with
# exit 1 and one line naming the output and its .partial; the .partial must hold the snapshots
# up to the step the line names, be described by solidus-info, and continue (--resume, with
# room) to a run equal to an uninterrupted one; no temporary file and no output are left.
#   test_write_errors.sh TOOLS_DIR MATERIAL
set -euo pipefail
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
bin=$1
material=$2
work=$(mktemp -d)
mnt=
cleanup() { if [ -n "$mnt" ]; then umount "$mnt" 2> /dev/null || true; fi; rm -rf "$work"; }
trap cleanup EXIT
END_TIME_SPH=0.06
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
cd "$work"
"${heat[@]}" --output "$work/heat-ref.h5"
"${sph[@]}" --output "$work/sph-ref.h5"

# failed_write TOOL OUT LOG RC: exit 1, one line, the .partial as the line says.
failed_write() {
  local tool=$1 out=$2 log=$3 rc=$4 step last
  [ "$rc" -eq 1 ] || { cat "$log"; fail "$tool: exit $rc after a failed write, expected 1"; }
  [ "$(wc -l < "$log")" -eq 1 ] || { cat "$log"; fail "$tool: not one line"; }
  grep -q "^$tool: $out: cannot write checkpoint (disk full or file-size limit?); $out.partial keeps the snapshots up to step [0-9]* (continue with --resume $out.partial)\$" "$log" ||
    { cat "$log"; fail "$tool: unexpected message"; }
  step=$(sed -n 's/.*keeps the snapshots up to step \([0-9]*\) .*/\1/p' "$log")
  [ ! -e "$out" ] || fail "$out written after a failed write"
  [ ! -e "$(dirname "$out")/.$(basename "$out").tmp" ] || fail "a temporary file left beside $out"
  last=$("$info" "$out.partial" | sed -n 's/^  snapshots: .*, steps [0-9]*\.\.\([0-9]*\),.*/\1/p') ||
    fail "solidus-info cannot read $out.partial"
  [ "$last" = "$step" ] || fail "$out.partial ends at step $last, the message says $step"
  echo "$tool: failed write at step > $step, $out.partial keeps steps up to $step"
}

# resumes SOURCE_PARTIAL OUT REF ARGS...: continues the .partial with room to a run equal to REF.
resumes() {
  local from=$1 out=$2 ref=$3
  shift 3
  "$@" --output "$out" --resume "$from" || fail "--resume $from failed"
  [ "$("$info" "$out" | sed -n 's/^  status: *//p')" = complete ] || fail "$out is not complete"
  equal "$out" "$ref"
  [ ! -e "$out.partial" ] || fail "$out.partial left after the resumed run"
}

# 1. File-size limit (bash's ulimit -f counts KiB); SIGXFSZ left at its default: the tool
#    ignores it itself. The limit lies between the first snapshots and the whole run.
size_of() { stat -c %s "$1"; }
for stage in heat sph; do
  declare -n args=$stage
  ref=$work/$stage-ref.h5
  limit=$(( $(size_of "$ref") / 1024 * 2 / 3 ))
  out=$work/$stage-fsize.h5
  rc=0
  ( ulimit -f "$limit"; exec "${args[@]}" --output "$out" ) 2> "$out.log" || rc=$?
  failed_write "solidus-$stage" "$out" "$out.log" "$rc"
  resumes "$out.partial" "$out" "$ref" "${args[@]}"
  unset -n args
done

# 2. A full file system: a tmpfs smaller than the run (two files grow in it: the .partial and
#    the temporary file, each about the run's size at the end).
mnt=$work/small
mkdir "$mnt"
if ! mount -t tmpfs -o size=$(( $(size_of "$work/heat-ref.h5") / 1024 ))k tmpfs "$mnt" 2> "$work/mount.log"; then
  mnt=
  echo "SKIP full tmpfs: cannot mount one here ($(head -1 "$work/mount.log")); the file-size limit above covers the write errors"
else
  for stage in heat sph; do
    declare -n args=$stage
    out=$mnt/$stage.h5
    rc=0
    "${args[@]}" --output "$out" 2> "$work/$stage-full.log" || rc=$?
    failed_write "solidus-$stage" "$out" "$work/$stage-full.log" "$rc"
    cp "$out.partial" "$work/$stage-full.h5.partial"
    rm -f "$out.partial"
    resumes "$work/$stage-full.h5.partial" "$work/$stage-full.h5" "$work/$stage-ref.h5" "${args[@]}"
    unset -n args
  done
fi
echo pass
