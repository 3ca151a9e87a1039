# solidus_common: the checkpoint format, materials, the CLI convention and the data types
# every stage shares. Physics lives in subject libraries beside it (each folder with its own
# CMakeLists.txt: meshing, fem, seeding, sph, ...), linked by the tools that need them.
add_library(solidus_common STATIC
  core/atomic_output.cpp
  core/input_file.cpp
  core/interrupt.cpp
  core/progress.cpp
  core/sha256.cpp
  core/version.cpp
  io/h5.cpp
  io/checkpoint.cpp
  io/xdmf.cpp
  io/describe.cpp
  cli/run_control.cpp
  cli/tool.cpp
  materials/material.cpp
  materials/enthalpy.cpp
  mesh/tet_mesh.cpp
  particles/particle_set.cpp
)
target_include_directories(solidus_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(solidus_common SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS} ${CLI11_INCLUDE_DIR})
# solidus_parallel: the processes a checkpoint writer shares its file with (parallel/communicator.hpp).
target_link_libraries(solidus_common PUBLIC Eigen3::Eigen ${HDF5_C_LIBRARIES} OpenMP::OpenMP_CXX solidus_parallel
                      PRIVATE OpenSSL::Crypto)
if(SOLIDUS_MPI)  # parallel HDF5's hdf5.h includes mpi.h
  target_link_libraries(solidus_common PUBLIC MPI::MPI_C)
endif()
target_compile_definitions(solidus_common PRIVATE SOLIDUS_VERSION="${PROJECT_VERSION}")
# The source revision, recorded in every checkpoint's provenance: `git describe` at every build
# (core/source_revision.cmake rewrites the header only when it changes, so only version.cpp
# recompiles then).
set(_revision_header ${CMAKE_CURRENT_BINARY_DIR}/generated/source_revision.hpp)
add_custom_target(solidus_source_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${_revision_header}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/core/source_revision.cmake
  BYPRODUCTS ${_revision_header}
  COMMENT "Source revision")
add_dependencies(solidus_common solidus_source_revision)
target_include_directories(solidus_common PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

# Subject libraries: each folder that has a CMakeLists.txt.
file(GLOB _subjects LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(_s IN LISTS _subjects)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_s}/CMakeLists.txt AND NOT "${_s}" IN_LIST SOLIDUS_SKIP)
    add_subdirectory(${_s})
  endif()
endforeach()
