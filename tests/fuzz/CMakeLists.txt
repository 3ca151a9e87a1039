# Fuzz targets (docs/reliability.md). With -DSOLIDUS_FUZZ=ON (clang) each is a libFuzzer program,
# and the top-level CMakeLists.txt gives every library libFuzzer's coverage instrumentation;
# tests/run-sanitizers.sh runs them (in build-asan, where they are built beside the sanitized
# tests). In every other build each target is linked with
# replay_main.cpp instead, and ctest replays its whole corpus (corpus/<target>/): the seeds and
# every input a fuzzer found, kept as regression tests.
set(_targets checkpoint:solidus_common material:solidus_common gmsh:solidus_meshing)
if(TARGET solidus_sph)
  list(APPEND _targets config:solidus_sph)
endif()
foreach(_t IN LISTS _targets)
  string(REPLACE ":" ";" _t "${_t}")
  list(GET _t 0 _name)
  list(GET _t 1 _library)
  if(SOLIDUS_FUZZ)
    add_executable(fuzz_${_name} fuzz_${_name}.cpp)
    target_link_options(fuzz_${_name} PRIVATE -fsanitize=fuzzer)
    # libFuzzer runs the whole corpus first; -runs=0 stops it there.
    add_test(NAME Fuzz.CorpusReplays.${_name}
             COMMAND fuzz_${_name} -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${_name})
  else()
    add_executable(fuzz_${_name} fuzz_${_name}.cpp replay_main.cpp)
    add_test(NAME Fuzz.CorpusReplays.${_name}
             COMMAND fuzz_${_name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${_name})
  endif()
  set_tests_properties(Fuzz.CorpusReplays.${_name} PROPERTIES LABELS fuzz)
  target_link_libraries(fuzz_${_name} PRIVATE ${_library})
endforeach()

# tests/run-sanitizers.sh sets aside fuzz findings inside libhdf5 (triage.py): that it sets aside
# only those, and fails on ours, is checked on recorded reports.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME Fuzz.TriageTellsLibhdf5FaultsFromOurs
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_triage.py)
  set_tests_properties(Fuzz.TriageTellsLibhdf5FaultsFromOurs PROPERTIES LABELS fuzz)
endif()
