# Sanitizer and fuzzing builds (included by the top-level CMakeLists.txt before any target).
#
#   SWIMA_SANITIZE  a -fsanitize= list applied to EVERY target, e.g. "address,undefined".
#                   Empty (the default): no sanitizer. Any report aborts the process
#                   (-fno-sanitize-recover=all), so a test with a finding fails.
#   SWIMA_FUZZ      builds the libFuzzer targets of tests/fuzz/ and registers a bounded run of
#                   each in ctest. ON by default when the compiler is clang (libFuzzer is
#                   clang's); with a sanitizer, every target also gets -fsanitize=fuzzer-no-link
#                   so libFuzzer sees the coverage of the project's libraries, not only the
#                   harness's.
#
#   CC=clang CXX=clang++ cmake -S . -B build-san -DSWIMA_SANITIZE=address,undefined
#
# The runtime options and suppressions for third-party code are in tests/sanitizers/
# (scripts/test.sh exports them; tests/sanitizers/env.sh prints them).
set(SWIMA_SANITIZE "" CACHE STRING "-fsanitize= list for every target (e.g. address,undefined)")

set(swima_fuzz_default OFF)
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set(swima_fuzz_default ON)
endif()
option(SWIMA_FUZZ "Build the libFuzzer targets of tests/fuzz/ (clang only)" ${swima_fuzz_default})
if(SWIMA_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "SWIMA_FUZZ needs clang (-fsanitize=fuzzer); the fuzz targets are left out")
  set(SWIMA_FUZZ OFF CACHE BOOL "Build the libFuzzer targets of tests/fuzz/ (clang only)" FORCE)
endif()

if(SWIMA_SANITIZE)
  set(swima_sanitize_flags -fsanitize=${SWIMA_SANITIZE} -fno-sanitize-recover=all
                           -fno-omit-frame-pointer -gline-tables-only)
  if(SWIMA_FUZZ)
    list(APPEND swima_sanitize_flags -fsanitize=fuzzer-no-link)
  endif()
  add_compile_options(${swima_sanitize_flags})
  add_link_options(-fsanitize=${SWIMA_SANITIZE} -fno-sanitize-recover=all)
  message(STATUS "swima: sanitizers ${SWIMA_SANITIZE} on every target")
endif()
