add_executable(test_hybrid test_hybrid.cpp)
target_link_libraries(test_hybrid PRIVATE solidus_hybrid solidus_meshing solidus_test_support GTest::gtest_main)
target_include_directories(test_hybrid PRIVATE ${PROJECT_SOURCE_DIR}/tests/fem)
target_compile_definitions(test_hybrid PRIVATE
  SOLIDUS_SPH_EXE="$<TARGET_FILE:solidus-sph>"
  SOLIDUS_SEED_EXE="$<TARGET_FILE:solidus-seed>"
  SOLIDUS_MESH_EXE="$<TARGET_FILE:solidus-mesh>"
  SOLIDUS_HEAT_EXE="$<TARGET_FILE:solidus-heat>"
  SOLIDUS_INFO_EXE="$<TARGET_FILE:solidus-info>"
  SOLIDUS_C45_FILE="${PROJECT_SOURCE_DIR}/cases/materials/c45.csv")
add_dependencies(test_hybrid solidus-sph solidus-seed solidus-mesh solidus-heat solidus-info)
gtest_discover_tests(test_hybrid PROPERTIES LABELS hybrid)
