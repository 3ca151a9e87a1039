#!/usr/bin/env bash
# The main job (README): installs what is missing, builds, and runs the default case — the
# Gleeble C45 remelting pipeline — writing into runs/gleeble-c45/.
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$top/pipelines/setup-debian.sh"
bash "$top/pipelines/build.sh"
make -f "$top/pipelines/gleeble-c45.mk" -j "${SOLIDUS_JOBS:-1}" "$@"
