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
target_link_libraries(voussoir_test_headers PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json GTest::gtest)
target_compile_options(voussoir_test_headers PRIVATE ${voussoir_test_optimisation})
target_precompile_headers(voussoir_test_headers PRIVATE
  ${voussoir_precompiled_headers} <Eigen/Dense> <Eigen/SparseCholesky> <gtest/gtest.h>)

# voussoir_test(NAME SOURCE LIBS...): one GoogleTest program, its cases registered with ctest.
function(voussoir_test name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_compile_options(${name} PRIVATE ${voussoir_test_optimisation})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE VOUSSOIR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_precompile_headers(${name} REUSE_FROM voussoir_test_headers)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

# Every tests/test_*.cpp and tests/cli/test_*.cpp is one GoogleTest program,
# named after its file, linked against the whole engine, its cases registered with ctest.
file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_*.cpp)
foreach(source ${test_sources})
  get_filename_component(name ${source} NAME_WE)
  voussoir_test(${name} ${source} voussoir_engine)
  target_compile_definitions(${name} PRIVATE VOUSSOIR_BINARY="$<TARGET_FILE:voussoir>")
  add_dependencies(${name} voussoir)
endforeach()

# Tests of the engine core and of the newer modules sit in tests/<module>/ and link only their
# module, so building one does not build the rest of the engine.
foreach(module core power fields remeshing blocks stability tna compas)
  file(GLOB module_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/test_*.cpp)
  foreach(source ${module_tests})
    get_filename_component(name ${source} NAME_WE)
    voussoir_test(${name} ${source} voussoir_${module})
  endforeach()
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
