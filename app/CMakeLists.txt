# The voussoir executable: every command in cli/, the viewer and the
# renderer in viewer/ (OpenGL 3.3 through glad, GLFW window or OSMesa).
file(GLOB app_sources CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/viewer/*.cpp)
add_executable(voussoir ${app_sources})
target_link_libraries(voussoir PRIVATE voussoir_engine CLI11::CLI11 Threads::Threads)
target_include_directories(voussoir PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(voussoir PRIVATE -Wall -Wextra)
target_compile_definitions(voussoir PRIVATE VOUSSOIR_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")
# Graphics libraries are linked by the viewer fragment once it exists.
include(${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer.cmake OPTIONAL)
