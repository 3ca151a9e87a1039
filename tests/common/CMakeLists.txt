add_executable(test_common
  test_checkpoint.cpp
  test_cli.cpp
  test_interrupt.cpp
  test_materials.cpp
  test_run_control.cpp
  test_tools.cpp
)
target_link_libraries(test_common PRIVATE solidus_common solidus_test_support GTest::gtest_main)
target_compile_definitions(test_common PRIVATE
  SOLIDUS_INFO_EXE="$<TARGET_FILE:solidus-info>"
  SOLIDUS_C45_FILE="${PROJECT_SOURCE_DIR}/cases/materials/c45.csv")
add_dependencies(test_common solidus-info)
gtest_discover_tests(test_common PROPERTIES LABELS common)
