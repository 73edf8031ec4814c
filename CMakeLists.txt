cmake_minimum_required(VERSION 3.20)
project(Voussoir VERSION 0.1.0 LANGUAGES C CXX)
# Release at -O2 instead of CMake's -O3 (unless set otherwise): the CGAL-heavy
# files compile 15-30 % faster (measured: extrude_blocks 35 -> 29 s,
# command_bestfit 25 -> 18 s of CPU).
if(CMAKE_CXX_FLAGS_RELEASE STREQUAL "-O3 -DNDEBUG")
  set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "Flags of Release builds" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  # ccache caches compiles that use a precompiled header only with this sloppiness.
  set(voussoir_ccache ${CMAKE_COMMAND} -E env CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime
      ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${voussoir_ccache})
  set(CMAKE_C_COMPILER_LAUNCHER ${voussoir_ccache})
  # and, with clang, only when the header carries no timestamp of its build.
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    add_compile_options("SHELL:-Xclang -fno-pch-timestamp")
  endif()
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(VOUSSOIR_BUILD_TESTS "Build the GoogleTest suite" ON)
option(VOUSSOIR_BUILD_BENCHMARKS "Configure the benchmark programs (built on request: target `benchmarks`)" ON)

# Headers that nearly every translation unit includes, parsed once per library
# instead of once per file (measured: 4-6 s of each test's and command's compile).
set(voussoir_precompiled_headers
  <algorithm> <array> <chrono> <cmath> <cstdio> <cstdlib> <fstream> <functional> <iostream> <limits> <map>
  <memory> <optional> <random> <set> <sstream> <string> <unordered_map> <utility> <vector>
  <Eigen/Core> <Eigen/Geometry> <Eigen/SparseCore> <nlohmann/json.hpp>)

# The compiler warnings of every Voussoir target (libraries, executable, tests,
# benchmarks): link it PRIVATE, so a target's dependents do not inherit it.
add_library(voussoir_warnings INTERFACE)
target_compile_options(voussoir_warnings INTERFACE -Wall -Wextra)

# Source lists are globbed, one target per folder (CONFIGURE_DEPENDS: a new
# file is picked up by the next build), so that parallel branches adding files
# never edit a shared list. The one exception is app/viewer/, whose folder holds
# two targets: its GL-free half is named in app/CMakeLists.txt.

# Sanitizer builds (issue 18): AddressSanitizer and UndefinedBehaviorSanitizer
# on everything; VOUSSOIR_FUZZ (clang) adds libFuzzer's instrumentation and the
# harnesses in tests/fuzz/. Configure a build folder of their own for them
# (scripts/sanitize.sh, scripts/fuzz.sh).
option(VOUSSOIR_SANITIZE "AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(VOUSSOIR_FUZZ "libFuzzer harnesses (clang), with the sanitizers" OFF)
if(VOUSSOIR_SANITIZE OR VOUSSOIR_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # UBSan's checks stay out of the header-only libraries' templates (Eigen, CGAL,
  # Boost, libstdc++, JSON, CLI11): up to two fifths of a file's compile time
  # under the sanitizers. AddressSanitizer still instruments them
  # (third_party/sanitizer-ignorelist.txt). clang only.
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    add_compile_options(-fsanitize-ignorelist=${PROJECT_SOURCE_DIR}/third_party/sanitizer-ignorelist.txt)
  endif()
endif()
# VOUSSOIR_FUZZ_SCOPE: the code libFuzzer drives. `all` (fuzz_commands: every
# library) instruments everything for coverage. `readers` (scripts/sanitize.sh's
# ci and core scopes, which fuzz the scene, target and COMPAS readers only)
# instruments the readers' libraries only (coverage is 8-18 % of a file's
# compile time under the sanitizers), and compiles at -O0 (half the compile
# time) the code whose run time the sanitized tests hardly see: the option
# parsing, the window, glad, the test programs (their work is in the
# libraries), and the processing, stability and TNA libraries (a few seconds of
# the command-line tests). Best-fit's, the fields' and the blocks' libraries and
# the viewer's model keep -O1: the slowest sanitized tests run there.
set(VOUSSOIR_FUZZ_SCOPE all CACHE STRING "With VOUSSOIR_FUZZ, the code libFuzzer drives: all, readers")
set_property(CACHE VOUSSOIR_FUZZ_SCOPE PROPERTY STRINGS all readers)
if(NOT VOUSSOIR_FUZZ_SCOPE MATCHES "^(all|readers)$")
  message(FATAL_ERROR "VOUSSOIR_FUZZ_SCOPE is all or readers, not '${VOUSSOIR_FUZZ_SCOPE}'")
endif()
if(VOUSSOIR_FUZZ AND VOUSSOIR_FUZZ_SCOPE STREQUAL "all")
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Finds and wraps the installed packages (see third_party/README.md). Included,
# not added as a subdirectory, so that imported targets are visible everywhere.
include(third_party/packages.cmake)
# CGAL's Arrangement_2 iterators downcast a halfedge base pointer to the
# derived type (CGAL/Arrangement_2/Arrangement_2_iterators.h), which UBSan's
# vptr check reports and halts on. That is CGAL's own design, harmless in the
# ordinary build; only the translation units that include CGAL (the targets
# linking CGAL::CGAL) leave the vptr check out, every other check stays on and
# the rest of the project keeps vptr too. A flag rather than a suppression file,
# so that every run (tests, fuzzers, the CLI) holds without UBSAN_OPTIONS.
if(VOUSSOIR_SANITIZE OR VOUSSOIR_FUZZ)
  get_target_property(cgal_target CGAL::CGAL ALIASED_TARGET)
  if(NOT cgal_target)
    set(cgal_target CGAL::CGAL)
  endif()
  set_property(TARGET ${cgal_target} APPEND PROPERTY INTERFACE_COMPILE_OPTIONS -fno-sanitize=vptr)
endif()

add_subdirectory(core)
add_subdirectory(app)

if(VOUSSOIR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VOUSSOIR_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(VOUSSOIR_FUZZ AND VOUSSOIR_FUZZ_SCOPE STREQUAL "readers")
  foreach(target voussoir_core voussoir_power voussoir_bestfit voussoir_compas
                 fuzz_scene_reader fuzz_target_readers fuzz_compas_reader)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
  endforeach()
  # A target's options come after the build type's flags: -O0 wins.
  set(voussoir_unfuzzed voussoir_processing voussoir_stability voussoir_tna voussoir_commands voussoir voussoir_glad)
  if(VOUSSOIR_BUILD_TESTS)
    get_property(test_programs DIRECTORY tests PROPERTY BUILDSYSTEM_TARGETS)
    list(FILTER test_programs INCLUDE REGEX "^tests?_")
    list(APPEND voussoir_unfuzzed ${test_programs} voussoir_test_headers)
  endif()
  foreach(target ${voussoir_unfuzzed})
    target_compile_options(${target} PRIVATE -O0)
  endforeach()
endif()
