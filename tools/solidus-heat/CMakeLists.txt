add_executable(solidus-heat main.cpp)
target_link_libraries(solidus-heat PRIVATE solidus_fem)
