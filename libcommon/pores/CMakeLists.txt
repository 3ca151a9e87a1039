# solidus_pores: the porosity stage (needs OpenVDB; off with -DSOLIDUS_WITH_OPENVDB=OFF): one
# particle snapshot voxelised with the SPH kernel, the specimen envelope, the pores segmented,
# their closure times from the solidification history, OpenVDB grids and the pores table, and
# the stage function behind solidus-pores. See docs/porosity.md.
# OpenVDB's headers are slow to compile, so only vdb_ops.cpp includes them and no header of
# this folder or of libcommon does.
if(NOT SOLIDUS_WITH_OPENVDB)
  return()
endif()
list(APPEND CMAKE_MODULE_PATH /usr/lib/x86_64-linux-gnu/cmake/OpenVDB)
find_package(OpenVDB REQUIRED)

add_library(solidus_pores STATIC
  voxelize.cpp
  envelope.cpp
  extract.cpp
  pore_closure.cpp
  vdb_ops.cpp
  pores_stage.cpp
)
target_include_directories(solidus_pores PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(solidus_pores PUBLIC solidus_common solidus_sph solidus_solidification
                      PRIVATE OpenVDB::openvdb)
