# Tests mirror the source tree: tests/<dir>/ holds the tests of <dir>/.
file(GLOB test_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${test_dirs})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${dir} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt
     AND NOT "tests/${dir}" IN_LIST SWIMA_EXCLUDE)
    add_subdirectory(${dir})
  endif()
endforeach()
