#!/usr/bin/env bash
# mesh -> heat -> seed -> sph -> pores on a small, coarse specimen, run twice.
# Checks: every tool exits 0; solidus-info describes every checkpoint; the pores summary's
# provenance lists mesh, heat, seed and sph with the SHA-256 of each file; the two runs give
# h5diff-equal checkpoints and identical pore tables (determinism through the whole chain).
set -euo pipefail
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
bin=$1
material=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

run_chain() {
  local out=$1
  mkdir -p "$out"
  "$bin/solidus-mesh/solidus-mesh" -q --diameter 0.006 --length 0.03 --element-size 0.0015 \
    --grip-low-start 0 --grip-low-length 0.008 --grip-high-start 0.022 --grip-high-length 0.008 \
    --output "$out/mesh.h5"
  "$bin/solidus-heat/solidus-heat" -q --input "$out/mesh.h5" --material "$material" \
    --programme "ramp 400 1460; hold 2" --dt 0.25 --control-point "0,0,0.015" \
    --probe "centre:0,0,0.015" --output "$out/heat.h5"
  "$bin/solidus-seed/solidus-seed" -q --input "$out/heat.h5" --material "$material" \
    --dp 5e-4 --output "$out/seed.h5"
  "$bin/solidus-sph/solidus-sph" -q --input "$out/seed.h5" --max-steps 40 --snapshot-every 20 \
    --sound-speed 10 --output "$out/sph.h5"
  "$bin/solidus-pores/solidus-pores" -q --input "$out/sph.h5" --material "$material" \
    --output "$out/pores.vdb" --summary "$out/pores.h5" > "$out/pores.txt"
}

# Both runs use the same paths (the paths are part of each file's config and provenance).
run_chain "$work/run"
mv "$work/run" "$work/first"
run_chain "$work/run"
mv "$work/run" "$work/b"
mv "$work/first" "$work/run"
ln -s "$work/run" "$work/a"

for f in mesh heat seed sph pores; do
  "$bin/solidus-info/solidus-info" "$work/a/$f.h5" > "$work/a/$f.info"
  grep -q "stage:      $f " "$work/a/$f.info" || { echo "solidus-info: wrong stage for $f.h5"; cat "$work/a/$f.info"; exit 1; }
done

# The provenance chain of the last stage goes back to the mesh, with each file's checksum.
for f in mesh heat seed sph; do
  sum=$(sha256sum "$work/a/$f.h5" | cut -c1-16)
  grep -q "$f  $work/run/$f.h5  sha256 $sum" "$work/a/pores.info" || {
    echo "pores provenance lacks $f.h5 with sha256 $sum"; cat "$work/a/pores.info"; exit 1; }
done

for f in mesh heat seed sph pores; do
  h5diff "$work/a/$f.h5" "$work/b/$f.h5" > /dev/null || {
    echo "$f.h5 differs between two equal runs"; h5diff "$work/a/$f.h5" "$work/b/$f.h5" | head; exit 1; }
done
cmp "$work/a/pores.csv" "$work/b/pores.csv"
echo "chain complete and reproducible: $(grep -c . "$work/a/pores.csv") lines in the pores table"
