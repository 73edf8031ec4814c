cmake_minimum_required(VERSION 3.20)
project(Voussoir VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(VOUSSOIR_BUILD_TESTS "Build the GoogleTest suite" ON)
option(VOUSSOIR_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

# Finds and wraps the installed packages (see third_party/README.md). Included,
# not added as a subdirectory, so that imported targets are visible everywhere.
include(third_party/packages.cmake)

add_subdirectory(core)
add_subdirectory(app)

if(VOUSSOIR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
