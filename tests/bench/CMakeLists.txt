# Benchmarks: never run by ctest and not part of the default build (they would
# add a minute to every clean build); `cmake --build BUILD --target benchmarks`
# builds them all, `--target bench_NAME` one. See docs/performance.md.
# Every bench_*.cpp here is one program linked against the whole engine.
add_custom_target(benchmarks)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(source ${bench_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} EXCLUDE_FROM_ALL ${source})
  target_link_libraries(${name} PRIVATE voussoir_engine)
  add_dependencies(benchmarks ${name})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
endforeach()
# The viewer's edit-frame benchmark also needs the viewer's GL-free half.
if(TARGET bench_viewer_edit)
  target_link_libraries(bench_viewer_edit PRIVATE voussoir_viewer_model)
endif()
