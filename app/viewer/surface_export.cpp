#include "app/viewer/surface_export.h"

#include "app/viewer/mesh_files.h"
#include "core/input_error.h"
#include "core/scene_io.h"

namespace voussoir::viewer {
namespace {

std::string obj_vertex(double x, double y, double z) {
  return "v " + exact_number(x) + " " + exact_number(y) + " " + exact_number(z) + "\n";
}

std::string obj_lines(const Eigen::MatrixX2i& edges, int first) {
  std::string out;
  for (Eigen::Index e = 0; e < edges.rows(); ++e)
    out += "l " + std::to_string(first + edges(e, 0)) + " " + std::to_string(first + edges(e, 1)) + "\n";
  return out;
}

// Why there is nothing to write, with what to run first.
void refuse_empty(const SceneGeometry& geometry, const std::string& element, const std::string& problem,
                  const std::string& fix) {
  const std::string source = geometry.source.empty() ? "scene" : geometry.source;
  if (geometry.num_vertices() == 0 && geometry.bestfit_preview)
    throw InputError(source, "vertices", "not fitted yet: the scene has a target but no surface",
                     "run voussoir bestfit " + source + " -o FIT.json and export the result");
  throw InputError(source, element, problem, fix);
}

}  // namespace

std::string surface_obj(const SceneGeometry& geometry) {
  const int n = geometry.num_vertices();
  std::string out = "# Voussoir surface, thrust network and form diagram: scene coordinates (z up)\n";
  out += "# " + std::to_string(n) + " surface vertices, then " + std::to_string(n) + " plan points (z = 0)\n";
  out += "o surface\n";
  for (int i = 0; i < n; ++i) out += obj_vertex(geometry.vertices(i, 0), geometry.vertices(i, 1), geometry.vertices(i, 2));
  for (const auto& face : geometry.faces) {
    out += "f";
    for (int v : face) out += " " + std::to_string(v + 1);
    out += "\n";
  }
  out += "o thrust_network\n" + obj_lines(geometry.edges, 1);
  out += "o form_diagram\n";
  for (int i = 0; i < n; ++i) out += obj_vertex(geometry.vertices(i, 0), geometry.vertices(i, 1), 0.0);
  out += obj_lines(geometry.edges, n + 1);
  return out;
}

std::string surface_stl(const SceneGeometry& geometry) {
  return binary_stl("Voussoir surface (binary STL, scene coordinates, z up)", geometry.vertices, geometry.triangles);
}

std::string edge_table_csv(const SceneGeometry& geometry) {
  std::string out = "edge,i,j,force_density,plan_length,length,horizontal_force,axial_force\n";
  for (int e = 0; e < geometry.num_edges(); ++e) {
    const int i = geometry.edges(e, 0), j = geometry.edges(e, 1);
    const Eigen::Vector3d d = geometry.vertices.row(j) - geometry.vertices.row(i);
    const double q = geometry.force_densities[e], plan = d.head<2>().norm(), length = d.norm();
    out += std::to_string(e) + "," + std::to_string(i) + "," + std::to_string(j) + "," + exact_number(q) + "," +
           exact_number(plan) + "," + exact_number(length) + "," + exact_number(q * plan) + "," +
           exact_number(q * length) + "\n";
  }
  return out;
}

void write_surface_file(const SceneGeometry& geometry, SurfaceFileFormat format, const std::string& path) {
  std::string bytes;
  switch (format) {
    case SurfaceFileFormat::Obj:
      if (geometry.num_edges() == 0 && geometry.num_faces() == 0)
        refuse_empty(geometry, "edges", "the scene has no faces and no edges to write as OBJ",
                     "give the form diagram's faces or edges (docs/scene-format.md)");
      bytes = surface_obj(geometry);
      break;
    case SurfaceFileFormat::Stl:
      if (geometry.triangles.rows() == 0)
        refuse_empty(geometry, "faces", "the scene has no faces to write as STL",
                     "give the form diagram's faces, or export the network as OBJ or CSV");
      bytes = surface_stl(geometry);
      break;
    case SurfaceFileFormat::Csv:
      if (geometry.num_edges() == 0 || !geometry.has_force_densities)
        refuse_empty(geometry, "force_densities", "the scene has no edges with force densities to tabulate",
                     "solve it first: voussoir equilibrium, from-weights or bestfit");
      bytes = edge_table_csv(geometry);
      break;
  }
  write_file_atomically(path, bytes);
}

}  // namespace voussoir::viewer
