add_executable(solidus-mesh main.cpp)
target_link_libraries(solidus-mesh PRIVATE solidus_meshing)
