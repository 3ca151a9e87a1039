# solidus_seeding: FE mesh -> SPH particles. Lattices, a spatial index for point location in
# tetrahedral meshes (reused by the hybrid SPH stage), P1 interpolation, regions, the FE-node
# coupling layer, exact FE integrals over a region, and the seeding stage itself.
add_library(solidus_seeding STATIC
  lattice.cpp
  tet_shape.cpp
  tet_locator.cpp
  tet_quadrature.cpp
  tet_clipping.cpp
  region.cpp
  region_integrals.cpp
  coupling.cpp
  seeder.cpp
  seed_stage.cpp
)
target_include_directories(solidus_seeding PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(solidus_seeding PUBLIC solidus_common)
