#!/usr/bin/env bash
# The main job (README): installs what is missing, builds, and runs the default case — the
# Gleeble C45 remelting pipeline — writing into runs/gleeble-c45/.
set -euo pipefail
# libgomp spins idle threads by default, which on a shared 2-core machine makes 2-thread runs
# up to 10x slower than 1-thread ones (docs/performance.md, "Threads on a shared machine"); passive waiting costs nothing measurable here.
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$top/pipelines/setup-debian.sh"
bash "$top/pipelines/build.sh"
make -f "$top/pipelines/gleeble-c45.mk" -j "${SOLIDUS_JOBS:-1}" "$@"
