# libFuzzer harnesses (issue 18; scripts/fuzz.sh builds and runs them). Only
# with clang and -DVOUSSOIR_FUZZ=ON, which also instruments the engine:
# configure a separate build folder for them.
foreach(harness fuzz_scene_reader fuzz_target_readers fuzz_compas_reader)
  add_executable(${harness} ${harness}.cpp)
  target_include_directories(${harness} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_options(${harness} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_scene_reader PRIVATE voussoir_core)
target_link_libraries(fuzz_target_readers PRIVATE voussoir_bestfit)
target_link_libraries(fuzz_compas_reader PRIVATE voussoir_compas)
