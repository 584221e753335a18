# swima_dds: RAII C++ over the Cyclone DDS C API; the only code that calls dds_*.
# Note: headers here are included as "dds/<name>.h", beside Cyclone's own "dds/..." headers;
# never add a file named dds.h, config.h, export.h, features.h or version.h to this folder.
find_package(CycloneDDS REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)  # SHA-256 of the ROS 2 type hashes
add_library(swima_dds
  cdr_sample.cpp
  detail/untyped.cpp
  raw_writer.cpp
  discovery.cpp
  entity.cpp
  error.cpp
  liveliness_log.cpp
  participant.cpp
  project_config.cpp
  qos.cpp
  ros_graph.cpp
  security.cpp
  type_description.cpp
  type_hash.cpp
  waitset.cpp)
target_include_directories(swima_dds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(swima_dds PUBLIC swima_util swima_idl CycloneDDS::ddsc PRIVATE OpenSSL::Crypto swima_warnings)
set_source_files_properties(project_config.cpp PROPERTIES COMPILE_DEFINITIONS
  "SWIMA_DDS_SOURCE_CONFIG=\"${CMAKE_CURRENT_SOURCE_DIR}/../idl/cyclonedds.xml\"")
set_target_properties(swima_dds PROPERTIES POSITION_INDEPENDENT_CODE ON)
