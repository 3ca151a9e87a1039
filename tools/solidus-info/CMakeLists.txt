add_executable(solidus-info main.cpp)
target_link_libraries(solidus-info PRIVATE solidus_common)
install(TARGETS solidus-info)
