# swima_foxglove: a Foxglove WebSocket server (ws-protocol v1) on websocketpp + standalone asio
# (Debian 12: libwebsocketpp-dev, libasio-dev; both header-only). Plain bytes and strings in its
# public header; the mission server feeds it the recorder's CDR samples (foxglove_bridge.cpp).
find_path(SWIMA_WEBSOCKETPP_INCLUDE websocketpp/server.hpp)
find_path(SWIMA_ASIO_INCLUDE asio.hpp)
if(NOT SWIMA_WEBSOCKETPP_INCLUDE OR NOT SWIMA_ASIO_INCLUDE)
  message(FATAL_ERROR "swima_foxglove needs websocketpp and standalone asio: "
                      "apt-get install libwebsocketpp-dev libasio-dev (scripts/install_deps.sh)")
endif()

# websocketpp 0.8.2's headers are not valid C++20 (template-ids on constructors): the one file
# that includes them is built as C++17 on its own.
add_library(swima_foxglove_asio OBJECT src/ws_server.cpp)
set_target_properties(swima_foxglove_asio PROPERTIES CXX_STANDARD 17 POSITION_INDEPENDENT_CODE ON)
target_include_directories(swima_foxglove_asio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include
                                                       ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(swima_foxglove_asio SYSTEM PRIVATE ${SWIMA_WEBSOCKETPP_INCLUDE}
                                                              ${SWIMA_ASIO_INCLUDE})
target_compile_definitions(swima_foxglove_asio PRIVATE ASIO_STANDALONE)
target_link_libraries(swima_foxglove_asio PRIVATE nlohmann_json::nlohmann_json Threads::Threads
                                                  swima_warnings)

add_library(swima_foxglove src/ws_protocol.cpp $<TARGET_OBJECTS:swima_foxglove_asio>)
target_include_directories(swima_foxglove PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(swima_foxglove PRIVATE nlohmann_json::nlohmann_json Threads::Threads
                                             swima_warnings)
set_target_properties(swima_foxglove PROPERTIES POSITION_INDEPENDENT_CODE ON)
