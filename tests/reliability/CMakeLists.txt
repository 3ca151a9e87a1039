# Faults a user of long runs meets (docs/reliability.md): hard kills, full disks and write errors.
# Scripts driving the tools; label reliability.
set(_tools ${PROJECT_BINARY_DIR}/tools)
set(_material ${PROJECT_SOURCE_DIR}/cases/materials/c45.csv)
# SIGKILL at random moments and at the checkpoint writer's kill points, heat and SPH stages:
# every run continued from its .partial ends equal to an uninterrupted run.
add_test(NAME Reliability.HardKillsResumeFromThePartialEqualToAnUninterruptedRun
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_hard_kills.sh ${_tools} ${_material})
# A snapshot write that fails (file-size limit; a full tmpfs when the test may mount one): one
# line, exit 1, and the snapshots before it readable and resumable.
add_test(NAME Reliability.FailedWritesKeepTheSnapshotsBeforeThem
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_write_errors.sh ${_tools} ${_material})
set_tests_properties(Reliability.HardKillsResumeFromThePartialEqualToAnUninterruptedRun
                     Reliability.FailedWritesKeepTheSnapshotsBeforeThem
                     PROPERTIES LABELS reliability TIMEOUT 600 ENVIRONMENT "OMP_WAIT_POLICY=passive")
