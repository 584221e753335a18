# Tests of idl/ and dds/ over real DDS on loopback. Each test takes its own domain id
# (test_domain.h), so concurrent runs do not see each other.
add_executable(dds_tests
  dds_test_main.cpp
  cdr_sample_test.cpp
  liveliness_log_test.cpp
  idl_msg_consistency_test.cpp
  multiprocess_test.cpp
  raii_test.cpp
  raw_reader_test.cpp
  raw_writer_test.cpp
  roundtrip_test.cpp
  topic_traits_test.cpp
  type_hash_test.cpp
  waitset_discovery_test.cpp)
target_link_libraries(dds_tests PRIVATE swima_dds GTest::gtest swima_warnings)
target_compile_definitions(dds_tests PRIVATE SWIMA_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../..")
add_dependencies(dds_tests dds_probe)
gtest_discover_tests(dds_tests WORKING_DIRECTORY ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
                     PROPERTIES TIMEOUT 120 LABELS dds)

# One process of DdsMultiProcess.*
add_executable(dds_probe dds_probe.cpp)
target_link_libraries(dds_probe PRIVATE swima_dds swima_warnings)
