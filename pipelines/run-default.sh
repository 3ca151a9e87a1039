#!/usr/bin/env bash
# The main job (README): installs what is missing, builds, and runs the default case — the
# Gleeble C45 remelting pipeline, mesh to pores — writing into runs/gleeble-c45/ and printing where the results are.
set -euo pipefail
# libgomp spins idle threads by default, which on a shared 2-core machine makes 2-thread runs
# up to 10x slower than 1-thread ones (docs/performance.md, "Threads on a shared machine"); passive waiting costs nothing measurable here.
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$top/pipelines/setup-debian.sh"
bash "$top/pipelines/build.sh"
make -f "$top/pipelines/gleeble-c45.mk" -j "${SOLIDUS_JOBS:-1}" "$@"
out=$top/runs/gleeble-c45
cat <<EOF

Results in $out/:
  report.txt   the table above: our figures beside the seed's and the experiment's
  summary.txt  what each checkpoint holds (solidus-info)
  heat.h5      the heating stage (FE); seed.h5 the particles seeded from it
  sph.h5       hybrid solidification: FE nodal fields and particles per snapshot (ParaView: sph.h5.xmf)
  pores.vdb    the pores as OpenVDB grids (vdb_print, vdb_render); pores.csv, pores.h5 their table and summary
How they compare and why: docs/verification/hybrid-gleeble-c45.md
EOF
