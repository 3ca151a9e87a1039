#!/usr/bin/env bash
# Configures and builds Solidus (Release) into build/ at the top of the repository.
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
jobs=${SOLIDUS_JOBS:-$(nproc)}
cmake -S "$top" -B "$top/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$top/build" -j "$jobs"
