# swima_mapping: the mission server's pollution mapper (binning, GP regression, sources,
# metrics, adaptive targets). Eigen and std::thread only; no I/O.
add_library(swima_mapping
  src/field_mapper.cpp
  src/grid.cpp
  src/lag_compensator.cpp
  src/metrics.cpp
  src/sample_bins.cpp
  src/sources.cpp
  src/targets.cpp
)
target_include_directories(swima_mapping PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swima_mapping PUBLIC swima_geom PRIVATE Eigen3::Eigen PRIVATE swima_warnings Threads::Threads)
set_target_properties(swima_mapping PROPERTIES POSITION_INDEPENDENT_CODE ON)
