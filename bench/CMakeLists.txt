# Benchmarks: each area adds its own folder.
foreach(sub planner scale soak render mapping)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
