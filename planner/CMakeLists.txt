# swima_planner: allocation, coverage lanes, OMPL Dubins transits, guidance. No I/O.
find_package(ompl REQUIRED)  # Debian libompl-dev 1.5.2: /usr/share/ompl/cmake/omplConfig.cmake
# OMPL_LIBRARIES also names Boost's .so development links, which libompl-dev does not pull in on
# Debian 12; libompl.so carries its own Boost dependencies, so link it alone.
find_library(SWIMA_OMPL_LIBRARY NAMES ompl PATHS ${OMPL_LIBRARY_DIRS} NO_DEFAULT_PATH REQUIRED)

add_library(swima_planner
  src/pond_snapshot.cpp
  src/survey_types.cpp
  src/allocation.cpp
  src/coverage.cpp
  src/dubins_words.cpp
  src/transit_planner_ompl.cpp
  src/plan_budget.cpp
  src/survey_planner.cpp
  src/guidance.cpp
)
add_library(swima::planner ALIAS swima_planner)
target_include_directories(swima_planner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swima_planner
  PUBLIC swima_geom
  # OMPL's headers include Eigen; no planner header does
  PRIVATE Eigen3::Eigen swima_warnings ${SWIMA_OMPL_LIBRARY} Threads::Threads)
# Only the adapter sees OMPL's headers (as system headers: their warnings are not ours). OMPL's
# pkg-config file forces -std=c++14 and its CMake file adds /usr/include; both are avoided here.
set_source_files_properties(src/transit_planner_ompl.cpp PROPERTIES
  COMPILE_OPTIONS "-isystem;${OMPL_INCLUDE_DIR}")
