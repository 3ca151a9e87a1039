add_executable(solidus-seed main.cpp)
target_link_libraries(solidus-seed PRIVATE solidus_seeding)
install(TARGETS solidus-seed)
