#!/usr/bin/env bash
# Installs every Debian 12 package Solidus needs, with apt-get.
# Idempotent: when everything is already installed it only runs dpkg-query (well under a second).
#   pipelines/setup-debian.sh               what the build, the tests and the cases need
#   pipelines/setup-debian.sh --benchmarks  also PySPH and OpenFOAM, for the side-by-side SPH benchmark
#                                           and the cross-checks by other codes (docs/verification/sph-dam-break-cross-checks.md)
#   pipelines/setup-debian.sh --sanitizers  also clang and its sanitizer and libFuzzer runtimes, for
#                                           tests/run-sanitizers.sh (docs/reliability.md)
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config
  libeigen3-dev          # dense/sparse linear algebra
  libsuitesparse-dev     # CHOLMOD sparse Cholesky for the FEM
  libhdf5-dev hdf5-tools # checkpoints; h5diff/h5dump for tests
  libcli11-dev           # command-line parsing
  libopenvdb-dev libopenvdb-tools libboost-iostreams-dev libtbb-dev libblosc-dev  # porosity grids (vdb_print)
  libgtest-dev libgmock-dev libbenchmark-dev  # tests and benchmarks
  libssl-dev             # SHA-256 of input checkpoints (OpenSSL's EVP)
  python3-h5py python3-numpy python3-matplotlib  # docs: reading checkpoints without our code, charts
)

if [ "${1:-}" = "--sanitizers" ]; then
  # gcc's ASan/UBSan runtimes come with build-essential; libFuzzer needs clang, whose runtimes
  # (ASan, UBSan, TSan, libfuzzer) Debian 12 ships in libclang-rt-14-dev.
  PACKAGES+=(clang libclang-rt-14-dev)
fi
if [ "${1:-}" = "--benchmarks" ]; then
  PACKAGES+=(python3-pysph python3-scipy)  # pipelines/benchmarks/pysph_vs_solidus.sh
  PACKAGES+=(openfoam)  # interFoam: solidus_studies.dam_break_openfoam, solidus_studies.standing_wave_openfoam
fi

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "setup: installing ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
