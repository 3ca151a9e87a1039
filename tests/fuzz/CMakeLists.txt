# Fuzz targets (docs/reliability.md). With -DSOLIDUS_FUZZ=ON (clang) each is a libFuzzer program,
# and the top-level CMakeLists.txt gives every library libFuzzer's coverage instrumentation;
# tests/run-sanitizers.sh runs them. In every other build each target is linked with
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
  else()
    add_executable(fuzz_${_name} fuzz_${_name}.cpp replay_main.cpp)
    add_test(NAME Fuzz.CorpusReplays.${_name}
             COMMAND fuzz_${_name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${_name})
    set_tests_properties(Fuzz.CorpusReplays.${_name} PROPERTIES LABELS fuzz)
  endif()
  target_link_libraries(fuzz_${_name} PRIVATE ${_library})
endforeach()
