# mission/serve_address.h alone: "[ADDR:]PORT" (--serve, --foxglove, outputs.foxglove), shared
# with the web UI's server (swima_web).
add_library(swima_serve_address serve_address.cpp)
target_include_directories(swima_serve_address PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(swima_serve_address PRIVATE swima_warnings)
target_compile_features(swima_serve_address PUBLIC cxx_std_20)
set_target_properties(swima_serve_address PROPERTIES POSITION_INDEPENDENT_CODE ON)

# swima_mission: the mission-file format (YAML) and its loader. Geometry from geom/.
add_library(swima_mission
  mission.cpp
  mission_error.cpp
  placement.cpp
  load_mission.cpp
  detail/yaml_field.cpp
  detail/parse_pond.cpp
  detail/parse_agents.cpp
  detail/parse_run.cpp
)
add_library(swima::mission ALIAS swima_mission)
# public headers are included as "mission/<name>.h"; detail/ headers are internal.
target_include_directories(swima_mission PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(swima_mission PUBLIC swima_geom swima_serve_address yaml-cpp
                                    PRIVATE swima_warnings)
target_compile_features(swima_mission PUBLIC cxx_std_20)

# mission/clock_limits.h alone (header only, no dependencies): the real-time factor's range,
# shared with the web UI's server (swima_web) and the pond.
add_library(swima_clock_limits INTERFACE)
target_include_directories(swima_clock_limits INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(swima_mission PUBLIC swima_clock_limits)
