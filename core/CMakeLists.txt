# The engine: libraries with no OpenGL and no windows.
#   voussoir_core        scene format, connectivity, vertical equilibrium, loads (Eigen, CHOLMOD)
#   voussoir_power       power diagrams and regular triangulations (Liu et al. 2013 Sec. 3; CGAL, Ceres)
#   voussoir_processing  smoothing, remeshing, editing (Liu et al. 2013 Sec. 4-5)
#   voussoir_bestfit     best-fit self-supporting surfaces (Panozzo et al. 2013 Sec. 3, 5; Ceres)
#   voussoir_fields      plan meshes, curvature directions, cross fields (Panozzo et al. 2013 Sec. 4; CGAL)
#   voussoir_remeshing   field-aligned quad-dominant remeshing (Panozzo et al. 2013 Sec. 4.2)
#   voussoir_blocks      staggered block patterns and blocks (Panozzo et al. 2013 Sec. 6)
#   voussoir_stability   rigid-block equilibrium (CLP) and rigid-body simulation (Bullet)
#   voussoir_tna         the TNA steps of RhinoVAULT / COMPAS TNA: horizontal, vertical to a height, openings
#   voussoir_compas      COMPAS form-diagram files and compas_tna's form-diagram patterns
# CGAL and Ceres stay inside few translation units of the module libraries.

add_library(voussoir_core STATIC
  edge_rows.cpp
  network.cpp
  plan_loops.cpp
  json_text.cpp
  scene.cpp
  scene_io.cpp
  scene_simdjson.cpp
  scene_fields_io.cpp
  scene_network_fields_io.cpp
  scene_triangles.cpp
  scene_equilibrium.cpp
  scene_self_weight.cpp
  scene_thickness.cpp
  self_weight_equilibrium.cpp
  support_reactions.cpp
  vertex_loads.cpp
  vertical_equilibrium.cpp
  vertical_equilibrium_cache.cpp
)
target_include_directories(voussoir_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(voussoir_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json voussoir::cholmod)
target_link_libraries(voussoir_core PRIVATE simdjson::simdjson)
target_compile_options(voussoir_core PRIVATE -Wall -Wextra)
target_precompile_headers(voussoir_core PRIVATE ${voussoir_precompiled_headers})
target_compile_definitions(voussoir_core PUBLIC VOUSSOIR_VERSION="${PROJECT_VERSION}")

# voussoir_module(NAME DIR LIBS...): a static library of every .cpp in DIR.
function(voussoir_module name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT sources)
    add_library(${name} INTERFACE)
    target_link_libraries(${name} INTERFACE voussoir_core ${ARGN})
    return()
  endif()
  add_library(${name} STATIC ${sources})
  target_link_libraries(${name} PUBLIC voussoir_core ${ARGN})
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  target_precompile_headers(${name} PRIVATE ${voussoir_precompiled_headers})
endfunction()

voussoir_module(voussoir_power power CGAL::CGAL Ceres::ceres)
voussoir_module(voussoir_processing processing voussoir_power Ceres::ceres)
voussoir_module(voussoir_bestfit bestfit voussoir_power Ceres::ceres voussoir::openmesh voussoir::muparser voussoir::stb)

voussoir_module(voussoir_fields fields voussoir_bestfit CGAL::CGAL)
voussoir_module(voussoir_remeshing remeshing voussoir_fields CGAL::CGAL)
voussoir_module(voussoir_blocks blocks voussoir_fields voussoir_remeshing)
voussoir_module(voussoir_stability stability voussoir_blocks voussoir::clp voussoir::bullet)
voussoir_module(voussoir_tna tna voussoir_bestfit)
voussoir_module(voussoir_compas compas voussoir_bestfit)

add_library(voussoir_engine INTERFACE)
target_link_libraries(voussoir_engine INTERFACE voussoir_core voussoir_power voussoir_processing voussoir_bestfit
                      voussoir_fields voussoir_remeshing voussoir_blocks voussoir_stability voussoir_tna voussoir_compas)
