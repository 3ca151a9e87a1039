#!/usr/bin/env bash
# The test command (README): installs what is missing, builds, runs the whole suite with ctest.
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$top/pipelines/setup-debian.sh"
bash "$top/pipelines/build.sh"
cd "$top/build"
ctest --output-on-failure -j "${SOLIDUS_JOBS:-$(nproc)}" --timeout 1200
