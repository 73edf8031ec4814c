find_package(GTest REQUIRED)
include(GoogleTest)

# Test programs are glue around the engine's libraries, which keep the build
# type's optimisation: -O1 compiles them in about two thirds of the time
# (measured on the slowest, e.g. test_weights_from_mesh 44 -> 30 s).
set(voussoir_test_optimisation -O1)

# Every tests/test_*.cpp is one GoogleTest program, named after its file,
# linked against the whole engine, its cases registered with ctest.
file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${test_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE voussoir_engine GTest::gtest GTest::gtest_main)
  target_compile_options(${name} PRIVATE ${voussoir_test_optimisation})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    VOUSSOIR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    VOUSSOIR_BINARY="$<TARGET_FILE:voussoir>")
  add_dependencies(${name} voussoir)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()

# Tests of the newer modules sit in tests/<module>/ and link only their
# module, so building one does not build the rest of the engine.
foreach(module fields remeshing blocks stability)
  file(GLOB module_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/test_*.cpp)
  foreach(source ${module_tests})
    get_filename_component(name ${source} NAME_WE)
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE voussoir_${module} GTest::gtest GTest::gtest_main)
    target_compile_options(${name} PRIVATE ${voussoir_test_optimisation})
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
    target_compile_definitions(${name} PRIVATE VOUSSOIR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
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
