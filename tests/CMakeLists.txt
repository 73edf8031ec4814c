find_package(GTest REQUIRED)
include(GoogleTest)

# Test programs are glue around the engine's libraries, which keep the build
# type's optimisation: -O1 compiles them in about two thirds of the time
# (measured on the slowest, e.g. test_weights_from_mesh 44 -> 30 s).
set(voussoir_test_optimisation -O1)

# One precompiled header for every test program (the engine's common headers
# and GoogleTest), built once here with the tests' flags and reused by each.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/test_headers.cpp "")
add_library(voussoir_test_headers OBJECT ${CMAKE_CURRENT_BINARY_DIR}/test_headers.cpp)
# Only the headers' own packages: a precompiled header is refused by a file
# that lacks one of its -D flags, and the core tests lack the modules'.
target_link_libraries(voussoir_test_headers PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json GTest::gtest voussoir_warnings)
target_compile_options(voussoir_test_headers PRIVATE ${voussoir_test_optimisation} -Wno-dangling-else)
target_precompile_headers(voussoir_test_headers PRIVATE
  ${voussoir_precompiled_headers} <Eigen/Dense> <Eigen/SparseCholesky> <gtest/gtest.h>)

# VOUSSOIR_SOURCE_DIR for the sources that name it or include tests/support/source_paths.h: an absolute
# path in a -D flag makes ccache miss across worktrees and clones. A unity batch takes one set of flags, so
# there a program that has such a source gives it to all of its sources.
function(voussoir_source_dir_where_used name)
  foreach(source ${ARGN})
    file(READ ${source} text)
    if(text MATCHES "VOUSSOIR_SOURCE_DIR|tests/support/source_paths\\.h")
      if(VOUSSOIR_UNITY_BUILD)
        target_compile_definitions(${name} PRIVATE VOUSSOIR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
        return()
      endif()
      set_property(SOURCE ${source} TARGET_DIRECTORY ${name} APPEND PROPERTY
                   COMPILE_DEFINITIONS VOUSSOIR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    endif()
  endforeach()
endfunction()

# voussoir_test(NAME "SOURCES" LIBS...): one GoogleTest program, its cases registered with ctest.
function(voussoir_test name sources)
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main voussoir_warnings)
  # GoogleTest's EXPECT_* macros are if/else statements: `if (c) EXPECT_...;` is not ambiguous.
  target_compile_options(${name} PRIVATE ${voussoir_test_optimisation} -Wno-dangling-else)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  voussoir_source_dir_where_used(${name} ${sources})
  target_precompile_headers(${name} REUSE_FROM voussoir_test_headers)
  # NO_PRETTY_VALUES: a parameterised case is named Suite.Case/NAME (or /INDEX), not followed by the bytes of
  # its parameter (pointers among them, so the names changed from build to build).
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES PROPERTIES TIMEOUT 600)
endfunction()

# Unit tests: the tests/FOLDER/test_*.cpp are one program, tests_FOLDER, linked
# only to FOLDER's library, so building it builds that module and the modules
# below it, never CGAL code it does not use, the viewer or the CLI. With
# VOUSSOIR_UNITY_BUILD a folder compiles as one file: about half the CPU of
# its files one by one (docs/testing.md), and two files' helpers of one name
# fail the build instead of meeting only at run time. A new module's tests:
# add FOLDER:LIBRARY here.
set(voussoir_test_folders
  core:voussoir_core power:voussoir_power processing:voussoir_processing bestfit:voussoir_bestfit
  fields:voussoir_fields remeshing:voussoir_remeshing blocks:voussoir_blocks stability:voussoir_stability
  tna:voussoir_tna compas:voussoir_compas viewer:voussoir_viewer_model)
foreach(entry ${voussoir_test_folders})
  string(REPLACE ":" ";" entry "${entry}")
  list(GET entry 0 folder)
  list(GET entry 1 library)
  file(GLOB folder_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/test_*.cpp)
  voussoir_test(tests_${folder} "${folder_tests}" ${library})
  if(VOUSSOIR_UNITY_BUILD)
    set_target_properties(tests_${folder} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  endif()
endforeach()
# Tests that include a package's own headers (the libraries keep them private).
target_link_libraries(tests_bestfit PRIVATE Ceres::ceres)
target_link_libraries(tests_remeshing PRIVATE CGAL::CGAL)
target_link_libraries(tests_stability PRIVATE voussoir::bullet voussoir::clp)

# Command-line tests: every tests/cli/test_*.cpp runs the voussoir executable
# (tests/support/run_voussoir.h) and reads what it writes with the engine and
# the viewer's model; and tests/test_*.cpp, the tests that span the engine.
file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${cli_tests})
  get_filename_component(name ${source} NAME_WE)
  voussoir_test(${name} ${source} voussoir_viewer_model)
  target_compile_definitions(${name} PRIVATE VOUSSOIR_BINARY="$<TARGET_FILE:voussoir>")
  add_dependencies(${name} voussoir)
endforeach()

# Tests that are scripts (Xvfb, glTF validator, image comparison) add
# themselves in these fragments.
file(GLOB test_fragments CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(fragment ${test_fragments})
  include(${fragment})
endforeach()

if(VOUSSOIR_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
