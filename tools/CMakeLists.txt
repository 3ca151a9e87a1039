# One folder per tool, each a thin main() over libcommon.
file(GLOB _tools LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(_t IN LISTS _tools)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_t}/CMakeLists.txt AND NOT "${_t}" IN_LIST SOLIDUS_SKIP)
    add_subdirectory(${_t})
  endif()
endforeach()
