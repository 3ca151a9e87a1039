add_executable(test_fem
  test_steady_conduction.cpp
  test_transient_cylinder.cpp
  test_latent_heat.cpp
  test_heating_run.cpp
  test_components.cpp
  test_heat_inputs.cpp
  test_coupled_heat.cpp
  test_stefan.cpp
)
target_link_libraries(test_fem PRIVATE solidus_fem solidus_meshing solidus_test_support GTest::gtest_main)
target_compile_definitions(test_fem PRIVATE
  SOLIDUS_HEAT_EXE="$<TARGET_FILE:solidus-heat>"
  SOLIDUS_MESH_EXE="$<TARGET_FILE:solidus-mesh>"
  SOLIDUS_C45_FILE="${PROJECT_SOURCE_DIR}/cases/materials/c45.csv"
  SOLIDUS_STEFAN_FILE="${PROJECT_SOURCE_DIR}/cases/materials/stefan-steel.csv")
add_dependencies(test_fem solidus-heat solidus-mesh)
gtest_discover_tests(test_fem PROPERTIES LABELS fem)

if(SOLIDUS_BUILD_BENCHMARKS)
  add_executable(bench_heat bench_heat.cpp)
  target_link_libraries(bench_heat PRIVATE solidus_fem solidus_meshing benchmark::benchmark)
  target_compile_definitions(bench_heat PRIVATE SOLIDUS_C45_FILE="${PROJECT_SOURCE_DIR}/cases/materials/c45.csv")
endif()
