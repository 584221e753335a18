# Interop: outside subscribers built only from idl/*.idl (no project code), and a harness
# that runs them against a swima_dds publisher. See run_interop.sh.
find_package(CycloneDDS REQUIRED)
find_program(SWIMA_IDLC idlc REQUIRED)
set(agent_idl ${CMAKE_CURRENT_SOURCE_DIR}/../../idl/swarm_agent.idl)

# --- plain C on Cyclone: idlc output of swarm_agent.idl, generated here ---
set(c_gen ${CMAKE_CURRENT_BINARY_DIR}/cyclone_c)
file(MAKE_DIRECTORY ${c_gen})
add_custom_command(
  OUTPUT ${c_gen}/swarm_agent.c ${c_gen}/swarm_agent.h
  COMMAND ${SWIMA_IDLC} -o ${c_gen} ${agent_idl}
  DEPENDS ${agent_idl}
  COMMENT "idlc swarm_agent.idl (interop C subscriber)"
  VERBATIM)
add_executable(c_subscriber c_subscriber.c ${c_gen}/swarm_agent.c)
target_include_directories(c_subscriber PRIVATE ${c_gen})
target_link_libraries(c_subscriber PRIVATE CycloneDDS::ddsc swima_warnings)

# --- a reader made as rmw_cyclonedds makes its readers: swarm_agent.idl with any @key stripped
# (the project's types have none; the reader stays keyless whatever the IDL says) and
# rmw_dds_common.idl, both through idlc -t (no XTypes type information, like rmw's sertype) ---
set(k_gen ${CMAKE_CURRENT_BINARY_DIR}/rmw_keyless)
file(MAKE_DIRECTORY ${k_gen})
file(READ ${agent_idl} agent_idl_text)
string(REPLACE "@key " "" agent_idl_text "${agent_idl_text}")
file(CONFIGURE OUTPUT ${k_gen}/swarm_agent.idl CONTENT "${agent_idl_text}" @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${agent_idl})
set(idl_dir ${CMAKE_CURRENT_SOURCE_DIR}/../../idl)
set(k_out "")
foreach(idl ${k_gen}/swarm_agent.idl ${idl_dir}/swarm_sim.idl ${idl_dir}/rmw_dds_common.idl)
  get_filename_component(stem ${idl} NAME_WE)
  add_custom_command(
    OUTPUT ${k_gen}/${stem}.c ${k_gen}/${stem}.h
    COMMAND ${SWIMA_IDLC} -t -o ${k_gen} ${idl}
    DEPENDS ${idl}
    COMMENT "idlc -t ${stem}.idl (rmw-style reader: no type information, no keys)"
    VERBATIM)
  list(APPEND k_out ${k_gen}/${stem}.c)
endforeach()
add_executable(rmw_reader rmw_reader.c ${k_out})
target_include_directories(rmw_reader PRIVATE ${k_gen})
target_link_libraries(rmw_reader PRIVATE CycloneDDS::ddsc swima_warnings)
# The hashes ROS 2 computes for the project's types (dds/type_hash.h), to compare with the wire.
add_executable(print_type_hashes print_type_hashes.cpp)
target_link_libraries(print_type_hashes PRIVATE swima_dds swima_warnings)

# --- the publisher the subscribers listen to (the lead swaps in the simulation later) ---
add_executable(telemetry_publisher telemetry_publisher.cpp)
target_link_libraries(telemetry_publisher PRIVATE swima_dds swima_warnings)

# --- eProsima Fast DDS 2.9: fastddsgen output of swarm_agent.idl, generated here ---
find_package(fastrtps QUIET)
find_program(SWIMA_FASTDDSGEN fastddsgen)
set(interop_args)
if(fastrtps_FOUND AND SWIMA_FASTDDSGEN)
  set(f_gen ${CMAKE_CURRENT_BINARY_DIR}/fastdds)
  file(MAKE_DIRECTORY ${f_gen})
  set(f_out ${f_gen}/swarm_agent.cxx ${f_gen}/swarm_agent.h ${f_gen}/swarm_agentPubSubTypes.cxx
            ${f_gen}/swarm_agentPubSubTypes.h)
  add_custom_command(
    OUTPUT ${f_out}
    COMMAND ${SWIMA_FASTDDSGEN} -replace -d ${f_gen} ${agent_idl}
    DEPENDS ${agent_idl}
    COMMENT "fastddsgen swarm_agent.idl (interop Fast DDS subscriber)"
    VERBATIM)
  # One target owns the generator: with the rule attached to both the object library and the
  # executable that links it, a -j2 Makefile build ran fastddsgen twice at once, and one
  # compile found swarm_agentPubSubTypes.cxx half rewritten (seen twice this session).
  add_custom_target(interop_fastdds_gen DEPENDS ${f_out})
  # Generated code is not ours to keep warning-free: no swima_warnings on it.
  add_library(interop_fastdds_types OBJECT ${f_gen}/swarm_agent.cxx ${f_gen}/swarm_agentPubSubTypes.cxx)
  target_include_directories(interop_fastdds_types PUBLIC ${f_gen})
  target_link_libraries(interop_fastdds_types PUBLIC fastrtps fastcdr)
  add_dependencies(interop_fastdds_types interop_fastdds_gen)
  add_executable(fastdds_subscriber fastdds_subscriber.cpp)
  target_link_libraries(fastdds_subscriber PRIVATE interop_fastdds_types swima_warnings)
  set(interop_depends fastdds_subscriber)
else()
  message(STATUS "interop: Fast DDS (libfastrtps-dev, fastddsgen) not found; "
                 "the interop test runs with the Cyclone C subscriber only")
  set(interop_args --no-fastdds)
endif()

set(interop_cmd bash ${CMAKE_CURRENT_SOURCE_DIR}/run_interop.sh
    --bin $<TARGET_FILE_DIR:c_subscriber>
    --config ${CMAKE_CURRENT_SOURCE_DIR}/../../idl/cyclonedds.xml
    --agents 50 --within 5 ${interop_args})
# Publisher and subscribers start together.
add_test(NAME interop_telemetry_50_agents COMMAND ${interop_cmd})
# The subscribers join a swarm that has been publishing for 2 s (an outside tool).
add_test(NAME interop_telemetry_50_agents_late_join COMMAND ${interop_cmd} --late 2)
# RUN_SERIAL: the 5 s bound is about discovery, not about sharing 2 cores with other tests.
# The same against the real simulation (swarm run: pond + 50 agent participants + server).
if(TARGET swarm)
  add_test(NAME interop_swarm_run_50_agents
           COMMAND ${interop_cmd} --swarm $<TARGET_FILE:swarm>
                   --mission ${CMAKE_SOURCE_DIR}/missions/pond_survey.yaml)
  add_test(NAME interop_swarm_run_52_participants
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/count_participants.sh $<TARGET_FILE:swarm>
                   ${CMAKE_SOURCE_DIR}/missions/pond_survey.yaml 50)
  set_tests_properties(interop_swarm_run_50_agents interop_swarm_run_52_participants
                       PROPERTIES TIMEOUT 90 RUN_SERIAL TRUE LABELS "dds;interop")
endif()
set_tests_properties(interop_telemetry_50_agents interop_telemetry_50_agents_late_join
                     PROPERTIES TIMEOUT 60 RUN_SERIAL TRUE LABELS "dds;interop")

# The wire as rmw_cyclonedds writes it (issue #15 item 4): USER_DATA, type hashes, a keyless
# reader and ros_discovery_info, read from a live `swarm run --record` by rmw_reader.
if(TARGET swarm AND Python3_Interpreter_FOUND)
  add_test(NAME interop_rmw_wire
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/rmw_wire.sh $<TARGET_FILE:swarm>
                   $<TARGET_FILE:rmw_reader> $<TARGET_FILE:print_type_hashes>
                   ${CMAKE_SOURCE_DIR}/missions/pond_survey.yaml 20
                   ${CMAKE_SOURCE_DIR}/idl/cyclonedds.xml)
  set_tests_properties(interop_rmw_wire PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE LABELS "dds;interop")
endif()

# Hostile samples on the command topic against a real run (issue: DDS fabric).
add_executable(hostile_commands hostile_commands.cpp)
target_link_libraries(hostile_commands PRIVATE swima_dds swima_warnings)
if(TARGET swarm)
  add_test(NAME interop_hostile_commands
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hostile_commands.sh $<TARGET_FILE:swarm>
                   $<TARGET_FILE:hostile_commands> ${CMAKE_SOURCE_DIR}/missions/pond_survey.yaml)
  set_tests_properties(interop_hostile_commands PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE LABELS "dds;interop")
endif()
