# The engine: libraries with no OpenGL and no windows, one per folder.
#   voussoir_core        core/*.cpp: scene format, connectivity, vertical equilibrium, loads (Eigen, CHOLMOD, simdjson, Threads)
#   voussoir_power       power diagrams and regular triangulations (Liu et al. 2013 Sec. 3; CGAL, Ceres)
#   voussoir_processing  smoothing, remeshing, editing (Liu et al. 2013 Sec. 4-5; Ceres)
#   voussoir_bestfit     best-fit self-supporting surfaces (Panozzo et al. 2013 Sec. 3, 5; Ceres, OpenMesh, muParser, stb)
#   voussoir_fields      plan meshes, curvature directions, cross fields (Panozzo et al. 2013 Sec. 4; CGAL)
#   voussoir_remeshing   field-aligned quad-dominant remeshing (Panozzo et al. 2013 Sec. 4.2; CGAL)
#   voussoir_blocks      staggered block patterns and blocks (Panozzo et al. 2013 Sec. 6; CGAL)
#   voussoir_stability   rigid-block equilibrium (CLP, CHOLMOD ordering) and rigid-body simulation (Bullet)
#   voussoir_tna         the TNA steps of RhinoVAULT / COMPAS TNA: horizontal, vertical to a height, openings
#   voussoir_compas      COMPAS form-diagram files (simdjson) and compas_tna's form-diagram patterns
# A module links the modules whose headers it includes PUBLIC, and the packages
# only its .cpp files include PRIVATE: no core header includes CGAL, Ceres,
# OpenMesh, muParser, stb, CLP or Bullet, so their flags (CGAL's -frounding-math,
# Ceres' glog definitions) and include paths stay in the few files that use them.

# One precompiled header (voussoir_precompiled_headers) for every engine
# library and the viewer, built once with only the flags its headers need: a
# file may add -D flags and packages the header does not see, but a header
# built with a package's -D flags is refused by a file without them. GCC only:
# clang refuses a header built without the file's -D flags too, so there each
# target builds its own.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/engine_headers.cpp "")
add_library(voussoir_engine_headers OBJECT ${CMAKE_CURRENT_BINARY_DIR}/engine_headers.cpp)
target_link_libraries(voussoir_engine_headers PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json voussoir_warnings)
target_compile_definitions(voussoir_engine_headers PRIVATE VOUSSOIR_VERSION="${PROJECT_VERSION}")
target_precompile_headers(voussoir_engine_headers PRIVATE ${voussoir_precompiled_headers})
function(voussoir_engine_precompiled_headers target)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_precompile_headers(${target} REUSE_FROM voussoir_engine_headers)
  else()
    target_precompile_headers(${target} PRIVATE ${voussoir_precompiled_headers})
  endif()
endfunction()

# VOUSSOIR_UNITY_BUILD (scripts/configure-release.sh and scripts/sanitize.sh
# turn it on): the engine libraries
# and the viewer model compile in unity batches of 8 files, which instantiate
# Eigen's and the JSON templates once per batch. Files that include CGAL stay
# apart (their kernel and triangulation aliases differ from file to file), as
# do the files below, whose file-local names another file of their library
# also defines. A new such pair fails the unity build:
# rename the helper, share it (e.g. core/cross2.h), or add the file here.
option(VOUSSOIR_UNITY_BUILD "Compile the engine libraries in unity batches" OFF)
function(voussoir_unity_batches target sources)
  if(NOT VOUSSOIR_UNITY_BUILD)
    return()
  endif()
  set(voussoir_unity_apart
    bestfit/formula_program.cpp        # -ffp-contract=off, below, for itself alone
    remeshing/chain_polylines.cpp      # struct MeshEdges, not fields' MeshEdges
    remeshing/scene_form_diagram.cpp   # seconds_since, as in field_aligned_quads.cpp
    viewer/view_builder.cpp)           # kHighlight, as in block_view.cpp
  set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  foreach(source ${sources})
    file(STRINGS ${source} cgal_includes REGEX "#include <CGAL/")
    set(apart FALSE)
    foreach(name ${voussoir_unity_apart})
      if(source MATCHES "/${name}$")
        set(apart TRUE)
      endif()
    endforeach()
    if(cgal_includes OR apart)
      set_source_files_properties(${source} TARGET_DIRECTORY ${target} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
    endif()
  endforeach()
endfunction()

# Each product and sum of a formula rounded on its own, as muparser's
# evaluation does (a fused multiply-add would round v * a + b once), with GCC
# and clang and on machines with FMA.
set_source_files_properties(bestfit/formula_program.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)

# voussoir_module(NAME DIR PUBLIC_LIBS... [PRIVATE PRIVATE_LIBS...]): a static
# library of every .cpp in DIR (see the root CMakeLists.txt for why globbed).
function(voussoir_module name dir)
  cmake_parse_arguments(PARSE_ARGV 2 module "" "" "PRIVATE")
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}*.cpp)
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${module_UNPARSED_ARGUMENTS} PRIVATE ${module_PRIVATE} voussoir_warnings)
  voussoir_engine_precompiled_headers(${name})
  voussoir_unity_batches(${name} "${sources}")
endfunction()

# Threads: core/parallel_jobs.cpp (a large scene's text is written on two threads).
voussoir_module(voussoir_core "" Eigen3::Eigen nlohmann_json::nlohmann_json voussoir::cholmod PRIVATE simdjson::simdjson Threads::Threads)
target_compile_definitions(voussoir_core PUBLIC VOUSSOIR_VERSION="${PROJECT_VERSION}")

voussoir_module(voussoir_power power/ voussoir_core PRIVATE CGAL::CGAL Ceres::ceres)
voussoir_module(voussoir_processing processing/ voussoir_power PRIVATE Ceres::ceres)
voussoir_module(voussoir_bestfit bestfit/ voussoir_power
                PRIVATE Ceres::ceres voussoir::openmesh voussoir::muparser voussoir::stb)
voussoir_module(voussoir_fields fields/ voussoir_bestfit PRIVATE CGAL::CGAL)
voussoir_module(voussoir_remeshing remeshing/ voussoir_fields PRIVATE CGAL::CGAL)
voussoir_module(voussoir_blocks blocks/ voussoir_remeshing PRIVATE CGAL::CGAL)
voussoir_module(voussoir_stability stability/ voussoir_blocks PRIVATE voussoir::clp voussoir::bullet voussoir::cholmod)
voussoir_module(voussoir_tna tna/ voussoir_bestfit)
voussoir_module(voussoir_compas compas/ voussoir_bestfit PRIVATE simdjson::simdjson)

add_library(voussoir_engine INTERFACE)
target_link_libraries(voussoir_engine INTERFACE voussoir_core voussoir_power voussoir_processing voussoir_bestfit
                      voussoir_fields voussoir_remeshing voussoir_blocks voussoir_stability voussoir_tna voussoir_compas)
