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
