# solidus_fem: linear-tetrahedron finite elements for the heating stage (and, later, the FE
# solid around the SPH melt): geometry, assembly, CHOLMOD solves, enthalpy heat conduction,
# electric potential and Joule heating, boundary losses, heating programme and PID control.
add_library(solidus_fem STATIC
  tet_geometry.cpp
  nodal_matrix.cpp
  sparse_cholesky.cpp
  volumetric_enthalpy.cpp
  boundary_losses.cpp
  electric_potential.cpp
  heat_conduction.cpp
  heating_programme.cpp
  pid_controller.cpp
  probes.cpp
  heating_simulation.cpp
  heating_stage.cpp
)
target_include_directories(solidus_fem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(solidus_fem PUBLIC solidus_common solidus_cholmod)
