# solidus-pores: the porosity stage (libcommon/pores; needs OpenVDB, off with
# -DSOLIDUS_WITH_OPENVDB=OFF).
if(NOT TARGET solidus_pores)
  return()
endif()
add_executable(solidus-pores main.cpp)
target_link_libraries(solidus-pores PRIVATE solidus_pores)
