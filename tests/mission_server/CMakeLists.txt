# Tests of mission_server/: one folder per part.
file(GLOB parts LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(part ${parts})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${part} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt
     AND NOT "tests/mission_server/${part}" IN_LIST SWIMA_EXCLUDE)
    add_subdirectory(${part})
  endif()
endforeach()

# The server's inputs (mission_server/inputs.h).
add_executable(server_inputs_test inputs_test.cpp)
target_link_libraries(server_inputs_test PRIVATE swima_server GTest::gtest_main swima_warnings)
gtest_discover_tests(server_inputs_test)

# The measured real-time factor of the web UI (mission_server/pace_meter.h).
add_executable(server_pace_meter_test pace_meter_test.cpp)
target_include_directories(server_pace_meter_test PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(server_pace_meter_test PRIVATE GTest::gtest_main swima_warnings)
gtest_discover_tests(server_pace_meter_test)

# The server's own parts: the survey, the frame conversion, the scene for the renderer and
# for Foxglove.
add_executable(server_parts_test survey_test.cpp guidance_test.cpp frame_builder_test.cpp
                                 foxglove_scene_test.cpp)
target_link_libraries(server_parts_test PRIVATE swima_server GTest::gtest_main swima_warnings)
gtest_discover_tests(server_parts_test)

# rt/swarm/mission_status from a live lockstep run, read by `swarm echo` (server_status.cpp).
add_test(NAME mission_server.mission_status
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mission_status_test.sh $<TARGET_FILE:swarm>
                 ${CMAKE_SOURCE_DIR}/missions)
set_tests_properties(mission_server.mission_status PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)

# The server's online energy estimate and the survey's recall on it (mission_server/
# energy_estimator.h, energy_recall.cpp), fed by the real firmware, battery and pond coupling.
add_library(server_coupled_swimmer STATIC coupled_swimmer.cpp)
target_include_directories(server_coupled_swimmer PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(server_coupled_swimmer PUBLIC swima_server swima_sim PRIVATE swima_warnings)
add_executable(server_energy_test energy_estimator_test.cpp energy_recall_test.cpp)
target_link_libraries(server_energy_test PRIVATE server_coupled_swimmer GTest::gtest_main
                                                 swima_warnings)
gtest_discover_tests(server_energy_test TEST_PREFIX "energy." DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 300)
