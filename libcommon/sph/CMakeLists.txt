# solidus_sph: weakly compressible SPH (seed Eqs. 4-6): kernels, equation of state, neighbour
# search, the pair loop and its flow terms, dynamic boundaries, time stepping, the blow-up
# guard, scenes, and the SPH stage function behind solidus-sph. See docs/sph.md.
add_library(solidus_sph STATIC
  blowup_guard.cpp
  boundaries.cpp
  flow_rates.cpp
  flow_rates_avx2.cpp
  flow_rates_avx512.cpp
  kernels.cpp
  neighbour_search.cpp
  particle_io.cpp
  particles.cpp
  scene.cpp
  solver.cpp
  sph_options.cpp
  sph_setup.cpp
  sph_stage.cpp
  time_stepping.cpp
)
target_include_directories(solidus_sph PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(solidus_sph PUBLIC solidus_common OpenMP::OpenMP_CXX)
# sqrt without errno lets the pair loop vectorise; no other fast-math (results stay IEEE).
target_compile_options(solidus_sph PRIVATE -fno-math-errno)
# The pair loop is also compiled for AVX2 + FMA and for AVX-512, and the widest the processor
# has is chosen at run time (flow_rates.cpp).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set_source_files_properties(flow_rates_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
  set_source_files_properties(flow_rates_avx512.cpp PROPERTIES COMPILE_OPTIONS
    "-mavx512f;-mavx512vl;-mavx512dq;-mavx512bw;-mfma;-mprefer-vector-width=512")
  target_compile_definitions(solidus_sph PRIVATE SOLIDUS_SPH_X86_BUILDS)
endif()
