# solidus_meshing: specimen mesh generators (cylinder, box), Gmsh MSH 4.1 import, quality summary.
add_library(solidus_meshing STATIC
  boundary.cpp
  cylinder.cpp
  box.cpp
  gmsh.cpp
  quality.cpp
  mesh_stage.cpp
)
target_include_directories(solidus_meshing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(solidus_meshing PUBLIC solidus_common)
