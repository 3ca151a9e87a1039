# solidus_solidification: what a series of particle snapshots says about their solidification:
# each particle's solidus crossing, the temperature gradient and cooling rate then, and the
# Niyama criterion. Particle physics over the SPH kernel and neighbour search, without OpenVDB,
# so any stage that solidifies can use it (today the pores stage reads it from the SPH series).
add_library(solidus_solidification STATIC
  solidification_history.cpp
)
target_include_directories(solidus_solidification PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(solidus_solidification PUBLIC solidus_common solidus_sph)
