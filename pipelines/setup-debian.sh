#!/usr/bin/env bash
# Installs every Debian 12 package Solidus needs, with apt-get.
# Idempotent: when everything is already installed it only runs dpkg-query (well under a second).
#   pipelines/setup-debian.sh               what the build, the tests and the cases need
#   pipelines/setup-debian.sh --benchmarks  also PySPH and OpenFOAM, for the side-by-side SPH benchmark
#                                           and the cross-checks by other codes (docs/verification/sph-dam-break-cross-checks.md)
#   pipelines/setup-debian.sh --sanitizers  also clang and its sanitizer and libFuzzer runtimes, for
#                                           tests/run-sanitizers.sh (docs/reliability.md)
#   pipelines/setup-debian.sh --paraview    also ParaView (pvbatch) and Xvfb, for the pictures
#                                           (make -f pipelines/pictures.mk) and the test that opens
#                                           every checkpoint's XDMF file in ParaView
#   pipelines/setup-debian.sh --gmsh        also Gmsh, for meshes from a Gmsh geometry
#                                           (make -f pipelines/gleeble-c45.mk refined) and the test of them
# The options can be combined (setup-debian.sh --benchmarks --paraview).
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
  libopenmpi-dev openmpi-bin  # the MPI build of solidus-sph (SOLIDUS_MPI), which CI builds and tests
  libhdf5-openmpi-dev    # ... and its parallel checkpoint writing (MPI-IO); beside the serial libhdf5-dev
  ccache                 # pipelines/build.sh: the MPI build shares the serial build's objects
  python3-h5py python3-numpy python3-matplotlib  # docs: reading checkpoints without our code, charts
)

for option in "$@"; do
  case $option in
    --sanitizers|--benchmarks|--paraview|--gmsh) ;;
    *) echo "setup-debian.sh: unknown option '$option' (expected --benchmarks, --sanitizers, --paraview or --gmsh)" >&2; exit 2 ;;
  esac
done
has() { local o; for o in "${@:2}"; do [ "$o" = "$1" ] && return 0; done; return 1; }
if has --sanitizers "$@"; then
  # gcc's ASan/UBSan runtimes come with build-essential; libFuzzer needs clang, whose runtimes
  # (ASan, UBSan, TSan, libfuzzer) Debian 12 ships in libclang-rt-14-dev; its OpenMP is libomp.
  PACKAGES+=(clang libclang-rt-14-dev libomp-dev)
fi
if has --benchmarks "$@"; then
  PACKAGES+=(python3-pysph python3-scipy)  # pipelines/benchmarks/pysph_vs_solidus.sh
  PACKAGES+=(openfoam)  # interFoam: solidus_studies.dam_break_openfoam, solidus_studies.standing_wave_openfoam
fi
if has --gmsh "$@"; then
  PACKAGES+=(gmsh)  # 4.8, with OpenCASCADE: cases/gleeble-c45/refined.geo, tests/pipeline/test_gmsh_geometry.sh
fi
if has --paraview "$@"; then
  # pvbatch renders off screen under xvfb-run (Debian's ParaView is built against X11);
  # pipelines/paraview/*.py, tests/pipeline/test_paraview_opens_checkpoints.sh
  PACKAGES+=(paraview python3-paraview xvfb xauth)  # pvbatch needs python3-paraview (only recommended)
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
