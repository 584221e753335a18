# The server's input handlers (inputs.h), its sample store and locator: what --resume replays.
add_executable(server_resume_test inputs_test.cpp sample_store_test.cpp sample_locator_test.cpp)
target_link_libraries(server_resume_test PRIVATE swima_server GTest::gtest_main swima_warnings)
gtest_discover_tests(server_resume_test)
