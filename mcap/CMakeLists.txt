# swima_mcap: a small MCAP (mcap.dev) writer and reader, from the MCAP specification. Nothing of
# the project's: records are plain bytes and strings, so the library depends only on libzstd.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SWIMA_ZSTD REQUIRED IMPORTED_TARGET libzstd)  # Debian: libzstd-dev
add_library(swima_mcap
  byte_cursor.cpp
  compression.cpp
  crc32.cpp
  reader.cpp
  reader_summary.cpp
  writer.cpp)
target_include_directories(swima_mcap PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(swima_mcap PRIVATE PkgConfig::SWIMA_ZSTD swima_warnings)
set_target_properties(swima_mcap PROPERTIES POSITION_INDEPENDENT_CODE ON)
