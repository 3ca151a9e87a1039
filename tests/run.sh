#!/usr/bin/env bash
# The test command (README, CI): installs what is missing, builds (with and without MPI), runs the
# whole suite with ctest, then the MPI build's tests (label mpi: mpirun on 1 to 4 processes), then
# the sanitizer and fuzz runs (tests/run-sanitizers.sh: the tests again under ASan and UBSan, and
# each fuzz target for a minute).
#   bash tests/run.sh                   all of it
#   bash tests/run.sh --no-sanitizers   without the last part (a quicker check while working)
set -euo pipefail
# libgomp spins idle threads by default, which on a shared 2-core machine makes 2-thread runs
# up to 10x slower than 1-thread ones (docs/performance.md, "Threads on a shared machine"); passive waiting costs nothing measurable here.
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
sanitizers=1
for option in "$@"; do
  case $option in
    --no-sanitizers) sanitizers=0 ;;
    *) echo "tests/run.sh: unknown option '$option' (expected --no-sanitizers)" >&2; exit 2 ;;
  esac
done
bash "$top/pipelines/setup-debian.sh"
bash "$top/pipelines/build.sh" --mpi
cd "$top/build"
status=0
ctest --output-on-failure -j "${SOLIDUS_JOBS:-$(nproc)}" --timeout 1200 || status=$?
cd "$top/build-mpi"
ctest --output-on-failure -L mpi --timeout 1200 || status=1
if [ $sanitizers = 1 ]; then
  bash "$top/tests/run-sanitizers.sh" || status=1
fi
exit $status
