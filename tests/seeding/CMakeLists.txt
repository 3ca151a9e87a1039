add_executable(test_seeding
  test_lattice.cpp
  test_locator.cpp
  test_quadrature.cpp
  test_integrals.cpp
  test_seeder.cpp
  test_seed_stage.cpp
)
# Tests may use the mesh generators; the seeding library itself does not depend on them.
target_link_libraries(test_seeding PRIVATE solidus_seeding solidus_meshing solidus_test_support GTest::gtest_main)
target_compile_definitions(test_seeding PRIVATE
  SOLIDUS_SEED_EXE="$<TARGET_FILE:solidus-seed>"
  SOLIDUS_C45_FILE="${PROJECT_SOURCE_DIR}/cases/materials/c45.csv")
add_dependencies(test_seeding solidus-seed)
gtest_discover_tests(test_seeding PROPERTIES LABELS seeding)

if(SOLIDUS_BUILD_BENCHMARKS)
  add_executable(bench_seed bench_seed.cpp)
  target_link_libraries(bench_seed PRIVATE solidus_seeding solidus_meshing benchmark::benchmark)
  target_compile_definitions(bench_seed PRIVATE SOLIDUS_C45_FILE="${PROJECT_SOURCE_DIR}/cases/materials/c45.csv")
endif()
