# Tests of mission_server/: one folder per part.
file(GLOB parts LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(part ${parts})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${part} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt
     AND NOT "tests/mission_server/${part}" IN_LIST SWIMA_EXCLUDE)
    add_subdirectory(${part})
  endif()
endforeach()
