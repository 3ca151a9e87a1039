# Sourced by the pipeline tests that take the repository and the built tools' folder:
# strict mode, $top and $bin, a scratch folder $work removed at exit (kept with KEEP=1), fail,
# and stamp (a file's modification time to the nanosecond: an inode may be reused).
set -euo pipefail
top=$1
bin=$2
work=$(mktemp -d)
trap '[ -n "${KEEP:-}" ] || rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
stamp() { stat -c %y "$1"; }
# interrupt_stage SIGNAL OUTPUT LOG COMMAND...: runs COMMAND (a make that runs the stage writing
# OUTPUT) in the background in a process group of its own, as a shell's foreground job has;
# sends SIGNAL to that group once the tool's temporary output (.NAME.tmp beside OUTPUT) has
# appeared (and, with AFTER_PROGRESS=1 for a tool that is not --quiet, once it has reported a
# step: a progress line " t = ", at most 20 s; it catches signals from then on: on a loaded
# machine 0.3 s after the file appeared was once too early for the heat stage, and SIGTERM
# killed it outright) and 0.3 s more; fails when make then exits 0; and waits until OUTPUT.stopped is in
# place and the temporary file gone (make may exit before its recipe has moved the tool's
# checkpoint: wait for that, as a user at the prompt would see it).
interrupt_stage() {
  local signal=$1 output=$2 log=$3 job
  shift 3
  local tmp
  tmp="$(dirname "$output")/.$(basename "$output").tmp"
  set -m
  "$@" > "$log" 2>&1 &
  job=$!
  for _ in $(seq 400); do
    compgen -G "$tmp" > /dev/null && break
    sleep 0.02
  done
  if [ -n "${AFTER_PROGRESS:-}" ]; then
    for _ in $(seq 400); do
      grep -q " t = " "$log" && break
      sleep 0.05
    done
  fi
  sleep 0.3
  kill -"$signal" -- -"$job"
  if wait "$job"; then fail "make exited 0 after SIG$signal (the stage finished before the signal?)"; fi
  set +m
  for _ in $(seq 400); do
    [ -f "$output.stopped" ] && ! compgen -G "$tmp" > /dev/null && break
    sleep 0.05
  done
}
