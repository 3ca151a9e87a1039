cmake_minimum_required(VERSION 3.25)
# C is enabled because CMake's FindHDF5 needs it.
project(Solidus VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra -Wpedantic)

option(SOLIDUS_BUILD_TESTS "Build the unit and verification tests" ON)
option(SOLIDUS_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# Folders (under libcommon/, tools/, tests/) to leave out of the build, e.g.
# -DSOLIDUS_SKIP="sph;solidus-sph" while one of them is being rewritten.
set(SOLIDUS_SKIP "" CACHE STRING "Folder names to leave out of the build")
option(SOLIDUS_WITH_OPENVDB "Build the porosity tool (needs OpenVDB)" ON)
# solidus-sph across processes (mpirun -np N; docs/sph.md#several-processes-mpi): Open MPI from
# Debian (libopenmpi-dev). Off by default: the build without MPI is the one of the README.
option(SOLIDUS_MPI "Build solidus-sph for MPI (needs libopenmpi-dev)" OFF)
# Sanitizers for every target (tests/run-sanitizers.sh builds build-asan with address,undefined).
# Undefined behaviour stops the program, so a test cannot pass over it with a printed warning.
set(SOLIDUS_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined")
if(SOLIDUS_SANITIZE)
  add_compile_options(-fsanitize=${SOLIDUS_SANITIZE} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${SOLIDUS_SANITIZE})
  if(SOLIDUS_SANITIZE MATCHES "undefined")
    add_compile_options(-fno-sanitize-recover=undefined)
  endif()
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    # Third-party headers left uninstrumented (the file says which, and why).
    add_compile_options(-fsanitize-ignorelist=${CMAKE_SOURCE_DIR}/tests/sanitizer-ignorelist.txt)
  endif()
endif()
# libFuzzer targets (tests/fuzz): clang only. Every library gets libFuzzer's coverage
# instrumentation, so the fuzzers are guided by the parsers' branches, not only their own.
option(SOLIDUS_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang)" OFF)
if(SOLIDUS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SOLIDUS_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# ---- dependencies (all Debian 12 packages, see pipelines/setup-debian.sh) ----
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# The MPI build writes its checkpoints through parallel HDF5 (Debian's libhdf5-openmpi-dev, MPI-IO);
# the build without MPI keeps the serial library (both are installed side by side).
set(HDF5_PREFER_PARALLEL ${SOLIDUS_MPI})
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(OpenMP REQUIRED COMPONENTS CXX)
if(SOLIDUS_MPI)
  find_package(MPI REQUIRED COMPONENTS C CXX)
  if(NOT HDF5_IS_PARALLEL)
    message(FATAL_ERROR "SOLIDUS_MPI needs parallel HDF5 (libhdf5-openmpi-dev; pipelines/setup-debian.sh installs it), found ${HDF5_C_LIBRARIES} (in a build folder configured before it: remove its CMakeCache.txt)")
  endif()
elseif(HDF5_IS_PARALLEL)
  message(FATAL_ERROR "the build without MPI needs the serial HDF5 (libhdf5-dev), found the parallel ${HDF5_C_LIBRARIES}")
endif()
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
# SuiteSparse 5.x on Debian 12 ships no CMake config: locate CHOLMOD directly.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)
add_library(solidus_cholmod INTERFACE)
target_include_directories(solidus_cholmod SYSTEM INTERFACE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(solidus_cholmod INTERFACE ${CHOLMOD_LIBRARY} ${SUITESPARSECONFIG_LIBRARY})

add_subdirectory(libcommon)
add_subdirectory(tools)

if(SOLIDUS_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
