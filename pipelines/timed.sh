#!/usr/bin/env bash
# timed.sh [--keep-guard-stop SOLIDUS_INFO] WALL_FILE COMMAND...: runs COMMAND; when it succeeds,
# writes its wall time [s] to WALL_FILE (through a temporary file renamed into place) and exits 0,
# else exits with its status and leaves WALL_FILE alone. With --keep-guard-stop, a run that the
# blow-up guard stopped (exit 1, its --output's status "stopped: <criterion>", not an interrupt)
# is a result too: a sweep's point that diverged, which its table marks. The sweeps' cost axis
# (pipelines/contact-conduction.mk).
set -euo pipefail
info=
if [ "${1:-}" = --keep-guard-stop ]; then info=$2; shift 2; fi
wall=$1
shift
start=$(date +%s.%N)
status=0
"$@" || status=$?
if [ "$status" -ne 0 ]; then
  output=
  prev=
  for a in "$@"; do [ "$prev" = --output ] && output=$a; prev=$a; done
  state=
  [ -n "$info" ] && [ "$status" -eq 1 ] && [ -n "$output" ] && state=$("$info" "$output" 2> /dev/null | sed -n 's/^  status: *//p')
  case $state in
    "stopped: interrupted"*|"") exit "$status" ;;
    stopped:*) echo "($output: $state, kept as a result)" ;;
    *) exit "$status" ;;
  esac
fi
end=$(date +%s.%N)
awk -v a="$start" -v b="$end" 'BEGIN { printf "%.3f\n", b - a }' > "$wall.tmp"
mv -f "$wall.tmp" "$wall"
