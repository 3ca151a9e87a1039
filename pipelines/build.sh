#!/usr/bin/env bash
# Configures and builds Solidus (Release) into build/ at the top of the repository.
#   pipelines/build.sh         the build of the README (no MPI)
#   pipelines/build.sh --mpi   also build-mpi/: solidus-sph and its MPI tests for mpirun (SOLIDUS_MPI)
# Both compile through ccache where it is installed (setup-debian.sh installs it): the MPI build
# differs from the other in libcommon/parallel/communicator.cpp and in the sources that include
# hdf5.h (parallel HDF5's), and shares the rest (the pair loop's units among them).
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
jobs=${SOLIDUS_JOBS:-$(nproc)}
launcher=()
if command -v ccache >/dev/null; then
  # Paths relative to the top, and no working directory in the hash: build/ and build-mpi/ share entries.
  export CCACHE_BASEDIR=$top CCACHE_NOHASHDIR=1
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
cmake -S "$top" -B "$top/build" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" >/dev/null
cmake --build "$top/build" -j "$jobs"
if [ "${1:-}" = --mpi ]; then
  cmake -S "$top" -B "$top/build-mpi" -DCMAKE_BUILD_TYPE=Release -DSOLIDUS_MPI=ON -DSOLIDUS_BUILD_BENCHMARKS=OFF \
        -DSOLIDUS_SERIAL_BUILD_DIR="$top/build" "${launcher[@]}" >/dev/null
  cmake --build "$top/build-mpi" -j "$jobs" --target solidus-sph test_decomposition test_shared_checkpoint
fi
