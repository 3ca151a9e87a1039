#!/usr/bin/env bash
# Strong and weak scaling of solidus-sph over MPI processes and OpenMP threads, and the
# communication per step (docs/performance.md#several-processes-mpi). Needs the MPI build
# (pipelines/build.sh --mpi). Writes one CSV row per run to OUT (default
# runs/benchmarks/mpi_scaling.csv): the tool's --timing figures plus the case and layout.
#   strong: the 3D dam break (dp 5 mm, 48 148 particles with the walls), 500 steps, as 1x1, 1x2 (threads), 2x1 (processes)
#   weak:   a tank at rest 0.2 m long per process (dp 5 mm, 16 000 fluid particles and about 29 000 in all per process), 500 steps
#   snapshots: the strong case with a snapshot every 25 steps (20 more), on 1 and 2 processes: their
#           cost is the wall time over the strong case's (every process writes its own particles)
# Processes beyond the cores (4 on this 2-core machine) are run for the communication volume
# only: their times measure the oversubscription, not the method.
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
sph=$top/build-mpi/tools/solidus-sph/solidus-sph
out=${1:-$top/runs/benchmarks/mpi_scaling.csv}
[ -x "$sph" ] || { echo "mpi_scaling.sh: $sph missing (bash pipelines/build.sh --mpi)" >&2; exit 2; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_WAIT_POLICY=passive
mpirun=(mpirun --oversubscribe --mca mpi_yield_when_idle 1 --bind-to none)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$(dirname "$out")"
header_done=0
run() {  # run CASE PROCESSES THREADS ARGS...
  local name=$1 np=$2 threads=$3
  shift 3
  "${mpirun[@]}" -np "$np" "$sph" "$@" --threads "$threads" --max-steps 500 --end-time 100 --snapshot-interval 0 \
    --output "$work/$name-$np-$threads.h5" --timing "$work/t.csv" -q
  if [ $header_done = 0 ]; then echo "case,$(head -1 "$work/t.csv")" >"$out.tmp"; header_done=1; fi
  echo "$name,$(tail -1 "$work/t.csv")" >>"$out.tmp"
  echo "$name: $np process(es) x $threads thread(s): $(tail -1 "$work/t.csv" | cut -d, -f6) s" >&2
}
dam=(--config "$top/cases/dam-break/dam-break-3d.ini")
run strong 1 1 "${dam[@]}"
run strong 1 2 "${dam[@]}"
run strong 2 1 "${dam[@]}"
run strong 4 1 "${dam[@]}"
run snapshots 1 1 "${dam[@]}" --snapshot-every 25
run snapshots 2 1 "${dam[@]}" --snapshot-every 25
for np in 1 2 4; do
  length=$(awk -v n=$np 'BEGIN { printf "%g", 0.2 * n }')
  run weak "$np" 1 --dimension 3 --dp 0.005 --fluid-block "0 0 0 $length 0.1 0.1" \
    --boundary-tank "0 0 0 $length 0.1 0.15" --sound-speed 20 --domain "-0.05 -0.05 -0.05 $(awk -v l=$length 'BEGIN{print l+0.05}') 0.15 0.25"
done
mv "$out.tmp" "$out"
echo "wrote $out" >&2
