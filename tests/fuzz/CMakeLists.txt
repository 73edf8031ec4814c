# libFuzzer harnesses (issue 18; scripts/fuzz.sh builds and runs them). Only
# with clang and -DVOUSSOIR_FUZZ=ON, which also instruments the engine:
# configure a separate build folder for them.
foreach(harness fuzz_scene_reader fuzz_target_readers fuzz_compas_reader fuzz_commands)
  add_executable(${harness} ${harness}.cpp)
  target_include_directories(${harness} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_options(${harness} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_scene_reader PRIVATE voussoir_core)
target_link_libraries(fuzz_target_readers PRIVATE voussoir_bestfit)
target_link_libraries(fuzz_compas_reader PRIVATE voussoir_compas)

# The commands without the OpenGL ones (view, render) and simulate, compiled
# into the harness as they are into the executable.
set(fuzzed_command_names
  bestfit blocks edit equilibrium export export_compas fit_weights form_diagram from_weights horizontal import_compas
  pattern remesh smooth stand vertical weights_from_reciprocal)
foreach(name ${fuzzed_command_names})
  target_sources(fuzz_commands PRIVATE ${PROJECT_SOURCE_DIR}/app/cli/command_${name}.cpp)
endforeach()
target_link_libraries(fuzz_commands PRIVATE voussoir_viewer_model voussoir_engine CLI11::CLI11 glm::glm)
set_target_properties(fuzz_commands PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 9)
set_source_files_properties(fuzz_commands.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
