# The voussoir executable: every command in cli/, the viewer and the
# renderer in viewer/ (OpenGL 3.3 through glad, GLFW window or OSMesa).
#
# voussoir_viewer_model: the viewer's GL-free half (what is drawn and picked,
# the edit session, glTF building), compiled once and shared by the
# executable, the viewer tests and the viewer benchmark.
set(viewer_model_names
  block_export block_geometry block_view camera color_map dropped_files edit_session gltf_export mesh_files pipeline_steps
  image_file panel_layout power_geometry scene_geometry scene_on_load structures surface_export surface_guides tube_mesh view_builder
  view_guides view_layout view_picking viewer_files)
set(viewer_model_sources "")
foreach(name ${viewer_model_names})
  list(APPEND viewer_model_sources ${CMAKE_CURRENT_SOURCE_DIR}/viewer/${name}.cpp)
endforeach()
add_library(voussoir_viewer_model STATIC ${viewer_model_sources})
target_link_libraries(voussoir_viewer_model PUBLIC voussoir_engine glm::glm TinyGLTF::TinyGLTF voussoir::stb)
target_link_libraries(voussoir_viewer_model PRIVATE voussoir_warnings)
target_include_directories(voussoir_viewer_model PUBLIC ${PROJECT_SOURCE_DIR})
voussoir_engine_precompiled_headers(voussoir_viewer_model)
voussoir_unity_batches(voussoir_viewer_model "${viewer_model_sources}")

# The command files (and main) parse options (CLI11, header-only and heavy to
# compile) and call one job each; the work is in the engine's libraries, so
# -O1 here costs nothing at run time. They compile in unity batches: they
# instantiate the same CLI11 and JSON templates.
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_library(voussoir_commands OBJECT ${command_sources} ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
target_link_libraries(voussoir_commands PRIVATE voussoir_viewer_model voussoir_engine CLI11::CLI11 glm::glm voussoir_warnings)
target_include_directories(voussoir_commands PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(voussoir_commands PRIVATE -O1)
target_precompile_headers(voussoir_commands PRIVATE ${voussoir_precompiled_headers} <CLI/CLI.hpp>)
set_target_properties(voussoir_commands PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)

# The executable: the commands and the window/GL half of the viewer.
file(GLOB viewer_window_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/viewer/*.cpp)
list(REMOVE_ITEM viewer_window_sources ${viewer_model_sources})
add_executable(voussoir ${viewer_window_sources} $<TARGET_OBJECTS:voussoir_commands>)
target_link_libraries(voussoir PRIVATE voussoir_viewer_model voussoir_engine CLI11::CLI11 Threads::Threads voussoir_warnings)
target_include_directories(voussoir PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(voussoir PRIVATE VOUSSOIR_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")
voussoir_engine_precompiled_headers(voussoir)
set_target_properties(voussoir PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
# Its Renderer::Impl holds types of the file's anonymous namespace (GCC warns inside a unity file).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/viewer/gl_renderer.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
# Graphics libraries are linked by the viewer fragment.
include(${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer.cmake)
