# Porosity stage: synthetic lattices with known voids, read-back by OpenVDB and vdb_print.
if(NOT TARGET solidus_pores)
  return()
endif()
list(APPEND CMAKE_MODULE_PATH /usr/lib/x86_64-linux-gnu/cmake/OpenVDB)
find_package(OpenVDB REQUIRED)

add_executable(test_pores test_pores.cpp)
target_link_libraries(test_pores PRIVATE solidus_pores OpenVDB::openvdb GTest::gtest_main)
target_compile_definitions(test_pores PRIVATE SOLIDUS_PORES_EXE="$<TARGET_FILE:solidus-pores>"
                           SOLIDUS_C45_MATERIAL="${CMAKE_SOURCE_DIR}/cases/materials/c45.csv")
add_dependencies(test_pores solidus-pores)
gtest_discover_tests(test_pores PROPERTIES LABELS pores)

if(SOLIDUS_BUILD_BENCHMARKS)
  add_executable(bench_pores bench_pores.cpp)
  target_link_libraries(bench_pores PRIVATE solidus_pores benchmark::benchmark)
endif()
