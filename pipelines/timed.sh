#!/usr/bin/env bash
# timed.sh WALL_FILE COMMAND...: runs COMMAND; when it succeeds, writes its wall time [s] to
# WALL_FILE (through a temporary file renamed into place) and exits 0, else exits with its
# status and leaves WALL_FILE alone. The sweeps' cost axis (pipelines/contact-conduction.mk).
set -euo pipefail
wall=$1
shift
start=$(date +%s.%N)
"$@"
end=$(date +%s.%N)
awk -v a="$start" -v b="$end" 'BEGIN { printf "%.3f\n", b - a }' > "$wall.tmp"
mv -f "$wall.tmp" "$wall"
