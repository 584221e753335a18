# agents/: the Swima. firmware/ depends on nothing but geom/ (the angle wrap); models/ on nothing but the standard
# library; the agent ties them together at the firmware tick.
add_library(swima_firmware firmware/firmware.cpp firmware/firmware_params.cpp)
target_include_directories(swima_firmware PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(swima_firmware PUBLIC swima_geom PRIVATE swima_warnings)

add_library(swima_models models/battery.cpp models/gyro.cpp models/power_path.cpp models/concentration_sensor.cpp
                         models/sma_tail.cpp)
target_include_directories(swima_models PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(swima_models PUBLIC swima_util PRIVATE swima_warnings)

add_library(swima_agent agent.cpp)
target_include_directories(swima_agent PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(swima_agent PUBLIC swima_util swima_firmware swima_models PRIVATE swima_warnings)
