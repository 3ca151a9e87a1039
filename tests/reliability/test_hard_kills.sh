#!/usr/bin/env bash
# Hard kills (issue 23): solidus-heat and solidus-sph killed with SIGKILL, as the out-of-memory
# killer or a batch system's hard limit would, then continued from the <output>.partial they
# leave (CheckpointWriter, io/checkpoint.hpp). Tiny cases with a snapshot every step (heat) or
# every 2 steps (SPH), so that a good part of each run is snapshot writing.
#   - random kills: a seeded delay uniform over 0.1 to 1.05 times an uninterrupted run's wall
#     time (start-up included); every other case kills the resumed run too, then resumes again;
#   - kill points: SOLIDUS_KILLPOINT=N makes the tool kill itself at the N-th point of its
#     checkpoint writer (before and after each write, between the parts of a flush): these
#     land inside snapshot transactions for certain.
# Each killed run ends complete with /data, /series and /state h5diff-equal to the
# uninterrupted run's and no .partial or temporary file left; solidus-info describes the
# .partial as unfinished and names the --resume that continues it; a kill before the first
# snapshot leaves no .partial and the run is made again. The counts are printed at the end.
#   test_hard_kills.sh TOOLS_DIR MATERIAL [SEED]
set -euo pipefail
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
bin=$1
material=$2
RANDOM=${3:-23}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
cd "$work"

# finished OUT REF: complete, equal to REF, nothing left beside it.
finished() {
  [ "$("$info" "$1" | sed -n 's/^  status: *//p')" = complete ] || fail "$1 is not complete"
  equal "$1" "$2"
  [ ! -e "$1.partial" ] || fail "$1.partial left beside the complete run"
  [ ! -e "$(dirname "$1")/.$(basename "$1").tmp" ] || fail "a temporary file left beside $1"
}

declare -A count
note() { count[$1]=$(( ${count[$1]:-0} + 1 )); }

# kill_run OUT DELAY ARGS...: starts the tool, SIGKILLs it after DELAY seconds; prints
# "killed" or "finished".
kill_run() {
  local out=$1 delay=$2 rc=0
  shift 2
  "$@" --output "$out" 2> "$out.log" &
  local pid=$!
  sleep "$delay"
  kill -KILL "$pid" 2> /dev/null || true
  wait "$pid" || rc=$?
  if [ "$rc" -eq 0 ]; then echo finished; elif [ "$rc" -eq 137 ]; then echo killed; else
    cat "$out.log" >&2; fail "$* --output $out: exit $rc, not killed"; fi
}

# check_partial OUT: solidus-info calls OUT.partial unfinished and names its --resume.
check_partial() {
  local out=$1 described
  described=$("$info" "$out.partial") || fail "solidus-info cannot read $out.partial"
  grep -q "^  status:     incomplete" <<< "$described" || fail "$out.partial: $(grep status: <<< "$described")"
  grep -q "unfinished: left by a run that was killed" <<< "$described" || fail "solidus-info does not call $out.partial unfinished"
  grep -q -- "--resume $out.partial --output $out" <<< "$described" || fail "solidus-info names no --resume for $out.partial"
}

random_kills() {  # random_kills STAGE CASES ARGS...
  local stage=$1 cases=$2
  shift 2
  local ref=$work/$stage-ref.h5 t0 t1 wall
  t0=$(date +%s%N)
  "$@" --output "$ref"
  t1=$(date +%s%N)
  wall=$(( (t1 - t0) / 1000000 ))  # ms
  local i out delay outcome
  for (( i = 1; i <= cases; ++i )); do
    out=$work/$stage-$i.h5
    delay=$(awk -v w="$wall" -v r=$RANDOM 'BEGIN { printf "%.3f", (0.1 + r / 32768 * 0.95) * w / 1000 }')
    outcome=$(kill_run "$out" "$delay" "$@")
    if [ "$outcome" = finished ]; then note "$stage: finished before the kill"; finished "$out" "$ref"; continue; fi
    if [ ! -e "$out.partial" ]; then
      note "$stage: killed before its first snapshot (no .partial), run again"
      "$@" --output "$out"
      finished "$out" "$ref"
      continue
    fi
    check_partial "$out"
    note "$stage: killed, resumed from .partial"
    if (( i % 2 == 0 )); then  # the resume killed too
      delay=$(awk -v w="$wall" -v r=$RANDOM 'BEGIN { printf "%.3f", r / 32768 * w / 1000 }')
      outcome=$(kill_run "$out" "$delay" "$@" --resume "$out.partial")
      if [ "$outcome" = killed ]; then
        note "$stage: resumed run killed too, resumed again"
        [ -e "$out.partial" ] || fail "the killed resume of $out left no .partial"
        "$@" --output "$out" --resume "$out.partial"
      fi
    else
      "$@" --output "$out" --resume "$out.partial"
    fi
    finished "$out" "$ref"
  done
}

kill_points() {  # kill_points STAGE CASES MAX ARGS...
  local stage=$1 cases=$2 max=$3
  shift 3
  local ref=$work/$stage-ref.h5 i k out rc
  for (( i = 1; i <= cases; ++i )); do
    k=$(( RANDOM % max + 1 ))
    out=$work/$stage-kp$i.h5
    rc=0
    SOLIDUS_KILLPOINT=$k "$@" --output "$out" 2> "$out.log" || rc=$?
    if [ "$rc" -eq 0 ]; then note "$stage: kill point past the end"; finished "$out" "$ref"; continue; fi
    [ "$rc" -eq 137 ] || { cat "$out.log"; fail "SOLIDUS_KILLPOINT=$k: exit $rc"; }
    if [ -e "$out.partial" ]; then
      check_partial "$out"
      note "$stage: killed at a kill point, resumed from .partial"
      "$@" --output "$out" --resume "$out.partial"
    else
      note "$stage: killed at a kill point before the first snapshot, run again"
      "$@" --output "$out"
    fi
    finished "$out" "$ref"
  done
}

random_kills heat 11 "${heat[@]}"
random_kills sph 11 "${sph[@]}"
kill_points heat 8 300 "${heat[@]}"
kill_points sph 8 200 "${sph[@]}"

# A new run to an output whose .partial a killed run left says so, and replaces it.
out=$work/replace.h5
SOLIDUS_KILLPOINT=60 "${heat[@]}" --output "$out" 2> /dev/null && fail "kill point 60 not reached"
[ -e "$out.partial" ] || fail "no .partial after kill point 60"
"${heat[@]}" --output "$out" 2> "$out.log"
grep -q "note: $out.partial, left by a run that did not finish (snapshots up to step [0-9]*), is replaced" "$out.log" ||
  { cat "$out.log"; fail "a new run did not say it replaces $out.partial"; }
finished "$out" "$work/heat-ref.h5"

for k in "${!count[@]}"; do echo "$k: ${count[$k]}"; done | sort
resumed=0
for k in "${!count[@]}"; do [[ $k == *"resumed from .partial" || $k == *"resumed again" ]] && resumed=$(( resumed + count[$k] )); done
# The test is about resuming: 20 of its 45 or so kills at least must have left a .partial (the 16
# kill points do, but for one past the end; random kills that land after a run under a load that
# differs from its reference run's finish first, which made 20 of 37 a flaky bound).
[ "$resumed" -ge 20 ] || fail "only $resumed of the kills were resumed from a .partial"
echo "pass: $resumed kills resumed from a .partial, every run equal to the uninterrupted one"
