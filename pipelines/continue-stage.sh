#!/usr/bin/env bash
# continue-stage.sh [--stopped FILE] OUTPUT COMMAND...
#
# Runs a resumable stage's COMMAND (solidus-heat, solidus-sph: it ends in --output OUTPUT) for a
# pipeline (conventions.mk, run-resumable-stage), continuing what an earlier run left:
#  - OUTPUT.partial, left by a run that was killed (SIGKILL, the out-of-memory killer, a batch
#    limit, a lost node, a full disk): complete up to its last snapshot (docs/reliability.md);
#  - with --stopped FILE (a pipeline's resume-<stage>), also FILE, a stopped checkpoint that
#    conventions.mk's run-stage kept.
# The newest of those is continued (COMMAND --resume IT). Without --stopped, a .partial that the
# tool refuses to continue (exit 2: the options changed since, or it holds no state yet) is
# replaced by a run from the start; with nothing to continue, COMMAND runs as it is. With
# --stopped and nothing to continue: exit 2 and a message.
set -euo pipefail
# Like run-stage's: only makes this shell wait for the tool, which handles the signal itself.
trap : INT TERM HUP
stopped=
if [ "${1:-}" = --stopped ]; then
  stopped=$2
  shift 2
fi
out=$1
shift
from=
for f in "$out.partial" $stopped; do
  [ -f "$f" ] || continue
  if [ -z "$from" ] || [ "$f" -nt "$from" ]; then from=$f; fi
done
if [ -z "$from" ]; then
  if [ -n "$stopped" ]; then
    echo "no stopped or killed stage to continue ($stopped, $out.partial)" >&2
    exit 2
  fi
  "$@"
  exit
fi
echo "continuing $from (--resume)" >&2
rc=0
"$@" --resume "$from" || rc=$?
if [ "$rc" -eq 2 ] && [ -z "$stopped" ]; then
  echo "$from cannot be continued with these options (above): running the stage from the start" >&2
  rc=0
  "$@" || rc=$?
fi
exit "$rc"
