# The SPH decomposition over MPI processes (docs/sph.md#several-processes-mpi).
add_executable(test_decomposition test_decomposition.cpp mpi_gtest_main.cpp)
target_link_libraries(test_decomposition PRIVATE solidus_sph GTest::gtest)
# One checkpoint written by every process (io::CheckpointWriter's rows, parallel HDF5).
add_executable(test_shared_checkpoint test_shared_checkpoint.cpp mpi_gtest_main.cpp)
target_link_libraries(test_shared_checkpoint PRIVATE solidus_common GTest::gtest)
if(SOLIDUS_MPI)
  # Three processes (oversubscribed on 2 cores): each exchange has a process with two neighbours.
  set(_mpirun ${MPIEXEC_EXECUTABLE} --oversubscribe --mca mpi_yield_when_idle 1 --bind-to none)
  set(_root_ok "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMP_WAIT_POLICY=passive")
  add_test(NAME Mpi.DecompositionOnThreeProcesses COMMAND ${_mpirun} -np 3 $<TARGET_FILE:test_decomposition>)
  add_test(NAME Mpi.SharedCheckpointOnThreeProcesses COMMAND ${_mpirun} -np 3 $<TARGET_FILE:test_shared_checkpoint>)
  # SOLIDUS_SERIAL_BUILD_DIR: the build without MPI whose solidus-sph is the reference (tests/run.sh).
  set(SOLIDUS_SERIAL_BUILD_DIR "${PROJECT_SOURCE_DIR}/build" CACHE PATH "The serial build the MPI runs are compared with")
  add_test(NAME Mpi.OneTwoAndFourProcessesGiveTheSerialResultBitwise
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_matches_serial.sh $<TARGET_FILE:solidus-sph>
                   ${SOLIDUS_SERIAL_BUILD_DIR}/tools/solidus-sph/solidus-sph ${PROJECT_SOURCE_DIR}/cases)
  set_tests_properties(Mpi.DecompositionOnThreeProcesses Mpi.SharedCheckpointOnThreeProcesses
                       Mpi.OneTwoAndFourProcessesGiveTheSerialResultBitwise
                       PROPERTIES LABELS mpi ENVIRONMENT "${_root_ok}")
  add_dependencies(test_decomposition solidus-sph)
else()
  gtest_discover_tests(test_decomposition PROPERTIES LABELS sph ENVIRONMENT "OMP_WAIT_POLICY=passive")
  gtest_discover_tests(test_shared_checkpoint PROPERTIES LABELS common)
endif()
