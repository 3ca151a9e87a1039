#!/usr/bin/env bash
# pvbatch.sh SCRIPT ARGS...: pvbatch under xvfb-run, retried (three tries) when the X server it
# started could not be reached: `xvfb-run -a` picks a free display number, and two of them
# started at once (make -j2, a test beside a pipeline) can pick the same one.
set -uo pipefail
log=$(mktemp)
trap 'rm -f "$log"' EXIT
for try in 1 2 3; do
  xvfb-run -a pvbatch "$@" 2> "$log"
  status=$?
  if [ $status -eq 0 ] || ! grep -q "bad X server connection\|Xvfb failed to start" "$log"; then
    cat "$log" >&2
    exit $status
  fi
  sleep $((try * 2))
done
cat "$log" >&2
exit $status
