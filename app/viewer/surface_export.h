#pragma once
// The surface and its thrust network as files for CAD and analysis
// (GL-free), in the scene's coordinates (z up, scene units):
//   OBJ: the vertices and faces (object "surface"), the thrust network as
//        two-point polylines on the same vertices (object "thrust_network",
//        `l i j` per edge in the scene's edge order), and the form diagram
//        as polylines on the plan points (x, y, 0) written after them
//        (object "form_diagram");
//   STL: binary, the faces' fan triangles with unit normals;
//   CSV: one row per edge, in the scene's order:
//        edge,i,j,force_density,plan_length,length,horizontal_force,axial_force
//        horizontal force = q x plan length (the length of the edge's dual in
//        the force diagram), axial force = q x length in space (Panozzo et
//        al. 2013 Sec. 3: q is the horizontal force over the plan length).
// Numbers in OBJ and CSV read back to the same doubles (17 digits).

#include <string>

#include "app/viewer/scene_geometry.h"

namespace voussoir::viewer {

enum class SurfaceFileFormat { Obj, Stl, Csv };

std::string surface_obj(const SceneGeometry& geometry);
std::string surface_stl(const SceneGeometry& geometry);
std::string edge_table_csv(const SceneGeometry& geometry);

// Writes `path` atomically. Throws InputError naming geometry.source when the
// scene has nothing of the kind to write (no vertices: what to run first; no
// faces for STL; no edges for OBJ; no force densities for CSV).
void write_surface_file(const SceneGeometry& geometry, SurfaceFileFormat format, const std::string& path);

}  // namespace voussoir::viewer
