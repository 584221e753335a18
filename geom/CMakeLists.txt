# swima_geom: plane geometry at the bottom of the tree (Vec2, Pose2, Box, Segment, Polygon and
# its algorithms, convex hull, clipping, intervals on lines, shapes, the angle wrap, GridSpec).
# Depends on nothing; headers are included as "geom/<name>.h".
add_library(swima_geom
  clip.cpp
  convex.cpp
  grid_spec.cpp
  interval.cpp
  line_intervals.cpp
  polygon.cpp
  segment.cpp
  shapes.cpp
)
add_library(swima::geom ALIAS swima_geom)
target_include_directories(swima_geom PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(swima_geom PRIVATE swima_warnings)
target_compile_features(swima_geom PUBLIC cxx_std_20)
set_target_properties(swima_geom PROPERTIES POSITION_INDEPENDENT_CODE ON)
