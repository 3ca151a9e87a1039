#!/usr/bin/env bash
# ParaView opens every kind of checkpoint with particles or fields through its XDMF file: a heat
# stage (FE mesh, nodal and element fields), a seed stage (particles from that heat result) and
# two SPH runs (a scene with heat, and the seed's particles under gravity), all tiny.
# pipelines/paraview/check_xdmf.py, under pvbatch, compares ParaView's time steps, point counts,
# fields and temperature range with the HDF5 file read by h5py. Skipped (exit 77) where pvbatch
# or xvfb-run is not installed (pipelines/setup-debian.sh --paraview installs them).
source "$(dirname "$0")/pipeline_test_lib.sh"
pvbatch=${PVBATCH:-pvbatch}  # PVBATCH=none shows the skip on a machine that has ParaView
for tool in "$pvbatch" xvfb-run; do
  command -v "$tool" > /dev/null || { echo "SKIP: $tool is not installed (pipelines/setup-debian.sh --paraview)"; exit 77; }
done
case_dir=$top/cases/contact-conduction
material=$top/cases/materials/c45.csv
"$bin/solidus-mesh/solidus-mesh" -q --config "$case_dir/mesh.ini" --element-size 0.001 -o "$work/mesh.h5" > /dev/null
"$bin/solidus-heat/solidus-heat" -q --config "$case_dir/heat.ini" --material "$material" -i "$work/mesh.h5" -o "$work/heat.h5"
"$bin/solidus-seed/solidus-seed" -q -i "$work/heat.h5" -m "$material" --region whole --dp 0.0005 -o "$work/seed.h5" > /dev/null
"$bin/solidus-sph/solidus-sph" -q --config "$case_dir/sph.ini" --material "$material" --dp 0.001 --end-time 0.2 --threads 1 -o "$work/sph-heat.h5"
"$bin/solidus-sph/solidus-sph" -q -i "$work/seed.h5" --max-steps 20 --snapshot-every 5 --threads 1 -o "$work/sph-seed.h5"
"$top/pipelines/paraview/pvbatch.sh" "$top/pipelines/paraview/check_xdmf.py" "$work/heat.h5" "$work/seed.h5" "$work/sph-heat.h5" \
  "$work/sph-seed.h5" > "$work/pv.log" 2>&1 || { cat "$work/pv.log"; fail "ParaView did not read the checkpoints as they are"; }
cat "$work/pv.log"
[ "$(grep -c ': as in the file$' "$work/pv.log")" = 4 ] || fail "not every checkpoint was checked"
echo "pass"
