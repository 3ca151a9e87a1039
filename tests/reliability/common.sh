# Sourced by the reliability tests (bash, set -euo pipefail) with $bin (the tools folder),
# $material and $work set: fail, $info, the tiny heat and SPH cases, and `equal`.
fail() { echo "FAIL: $*" >&2; exit 1; }
info=$bin/solidus-info/solidus-info

# The heat case: 77 nodes, 26 steps of 0.25 s, a snapshot every step (about 0.3 MB). The SPH
# case: a 2D tank of 138 particles (48 fluid), a snapshot every 2 steps. END_TIME_SPH sets its
# length (s).
"$bin/solidus-mesh/solidus-mesh" -q --diameter 0.006 --length 0.03 --element-size 0.003 \
  --grip-low-start 0 --grip-low-length 0.008 --grip-high-start 0.022 --grip-high-length 0.008 \
  --output "$work/mesh.h5" > /dev/null
heat=("$bin/solidus-heat/solidus-heat" -q --input "$work/mesh.h5" --material "$material"
      --programme "ramp 400 1460; hold 2" --dt 0.25 --control-point 0,0,0.015 --probe centre:0,0,0.015
      --snapshot-interval 0.25)
sph=("$bin/solidus-sph/solidus-sph" -q --dimension 2 --dp 0.05 --fluid-block "0 0 0.4 0.3" --boundary-tank "0 0 0.4 0.4"
     --sound-speed 20 --end-time "${END_TIME_SPH:-0.03}" --snapshot-every 2 --threads 1)

# equal OUT REF: /data, /series and /state alike (h5diff exits 0 on objects it cannot compare).
equal() {
  local d out
  for d in /data /series /state; do
    out=$(h5diff -c "$1" "$2" "$d" "$d" 2>&1) && ! grep -q "not comparable" <<< "$out" ||
      fail "$1 differs from the uninterrupted run in $d: $(head -3 <<< "$out")"
  done
}
