add_executable(solidus-sph main.cpp)
target_link_libraries(solidus-sph PRIVATE solidus_sph solidus_hybrid)
install(TARGETS solidus-sph)
