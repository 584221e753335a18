# The field mapper's cost (Google Benchmark): a full Update against the visited cells, and the
# incremental Update of a mission step. Run: build/bin/swima_mapping_bench
find_package(benchmark REQUIRED)  # Debian: libbenchmark-dev (scripts/install_deps.sh)
add_executable(swima_mapping_bench field_mapper_bench.cpp)
# the mapper's test fixtures (two plumes, rectangular grids, lane surveys)
target_include_directories(swima_mapping_bench PRIVATE ${CMAKE_SOURCE_DIR}/tests/mission_server/mapping)
target_link_libraries(swima_mapping_bench PRIVATE swima_mapping benchmark::benchmark swima_warnings)
