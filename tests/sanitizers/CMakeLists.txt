# Sanitizer build support (SWIMA_SANITIZE, cmake/swima_sanitize.cmake): runtime options for
# third-party code that cannot be suppressed by file (see each source). lsan.supp/ubsan.supp
# are read at run time through env.sh.
if(NOT SWIMA_SANITIZE MATCHES "address")
  return()
endif()
if(TARGET fastdds_subscriber)
  target_sources(fastdds_subscriber PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/fastdds_asan_options.cpp)
endif()
