cmake_minimum_required(VERSION 3.25)
project(swima_swarm VERSION 0.1.0 LANGUAGES C CXX)

# Release by default: the experiments and the scale runs are long simulations.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Warnings everywhere; errors when SWIMA_WERROR is on (CI turns it on).
option(SWIMA_WERROR "Treat warnings as errors" OFF)
if(DEFINED ENV{CI})
  set(SWIMA_WERROR ON)
endif()
add_library(swima_warnings INTERFACE)
target_compile_options(swima_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                                -Wno-sign-conversion $<$<BOOL:${SWIMA_WERROR}>:-Werror>)

# SWIMA_SANITIZE (e.g. address,undefined) for every target; SWIMA_FUZZ (clang) for tests/fuzz/.
include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/swima_sanitize.cmake)

find_package(box2d REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(spdlog REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

enable_testing()
find_package(GTest REQUIRED)
include(GoogleTest)

# Layers one way (README "Architecture"): every build checks the #include lines of the sources
# against the graph in tests/architecture/check_layers.py, and an upward include fails it.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_custom_target(check_layers ALL
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/architecture/check_layers.py
            ${CMAKE_CURRENT_SOURCE_DIR}
    COMMENT "check_layers: includes go down the layers only" VERBATIM)
endif()

# Layers, lowest first: each depends only on the ones above it. SWIMA_EXCLUDE (a list of
# folders, e.g. "planner;tests/planner") leaves some out of a developer build.
set(SWIMA_EXCLUDE "" CACHE STRING "Folders to leave out of the build")
foreach(dir geom util mcap idl dds missionlog recorder agents world mission sim experiments planner mission_server cli tests bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt AND NOT dir IN_LIST SWIMA_EXCLUDE)
    add_subdirectory(${dir})
  endif()
endforeach()
