# solidus_parallel: the processes of a run (communicator.hpp). The MPI build (SOLIDUS_MPI) compiles
# this source against Open MPI (and the checkpoint code against parallel HDF5, CMakeLists.txt at
# the top); pipelines/build.sh builds both through ccache, which shares every other object.
add_library(solidus_parallel STATIC communicator.cpp)
target_include_directories(solidus_parallel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
if(SOLIDUS_MPI)
  target_link_libraries(solidus_parallel PRIVATE MPI::MPI_CXX)
  target_compile_definitions(solidus_parallel PRIVATE SOLIDUS_WITH_MPI)
endif()
