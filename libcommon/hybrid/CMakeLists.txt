# solidus_hybrid: the FE solid around the SPH particle region, solved together (the seed's
# "coupling by fixing particles to the FE nodes"): the split of a seed checkpoint into particle
# elements and FE elements, the coupled solver, and the hybrid stage behind solidus-sph --input
# on a seed checkpoint with a mesh. See docs/sph.md#hybrid.
add_library(solidus_hybrid STATIC
  particle_region.cpp
  hybrid_solver.cpp
  hybrid_stage.cpp
)
target_include_directories(solidus_hybrid PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(solidus_hybrid PUBLIC solidus_fem solidus_sph solidus_seeding OpenMP::OpenMP_CXX)
