#include "core/blocks/extrude_blocks.h"

#include "core/blocks/polygon_triangulation.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <string>

#include "core/input_error.h"

namespace voussoir {
namespace {

double polygon_diameter(const Eigen::MatrixX3d& points, const std::vector<int>& polygon) {
  double diameter = 0;
  for (size_t i = 0; i < polygon.size(); ++i)
    for (size_t j = i + 1; j < polygon.size(); ++j)
      diameter = std::max(diameter, (points.row(polygon[i]) - points.row(polygon[j])).norm());
  return diameter;
}

bool is_planar(const Eigen::MatrixX3d& points, const std::vector<int>& polygon, double tolerance) {
  return polygon.size() == 3 ||
         polygon_nonplanarity(points, polygon) <= tolerance * polygon_diameter(points, polygon);
}

// A face of Q lifted by `offset` rows, as one polygon or, when not planar
// there, as the triangles of the face on S (`triangles`, rows of Q): the
// same on the extrados and the intrados, so that the block's volume is odd
// in the thickness (two triangulations of a skew face would enclose a
// volume of their own between them at any thickness).
void add_cap(const Eigen::MatrixX3d& points, const std::vector<int>& face,
             const std::vector<std::array<int, 3>>& triangles, int offset, bool reverse, double tolerance,
             std::vector<std::vector<int>>& out) {
  std::vector<int> lifted;
  for (int v : face) lifted.push_back(v + offset);
  std::vector<std::vector<int>> pieces;
  if (is_planar(points, lifted, tolerance)) {
    pieces.push_back(lifted);
  } else {
    for (const auto& t : triangles) pieces.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  }
  for (auto& piece : pieces) {
    if (reverse) std::reverse(piece.begin(), piece.end());
    out.push_back(std::move(piece));
  }
}

// The side face over Q edge u -> v, split on the diagonal min_in -> max_out.
void add_side(const Eigen::MatrixX3d& points, int u, int v, int num_vertices, double tolerance,
              std::vector<std::vector<int>>& out) {
  const int u_in = u, v_in = v, u_out = u + num_vertices, v_out = v + num_vertices;
  const std::vector<int> quad = {u_in, v_in, v_out, u_out};
  // Decided on the edge's canonical order, so that the two blocks beside it
  // (which walk it in opposite directions) get the same faces to the last bit.
  const int lo = std::min(u, v), hi = std::max(u, v);
  if (is_planar(points, {lo, hi, hi + num_vertices, lo + num_vertices}, tolerance)) {
    out.push_back(quad);
  } else if (u < v) {  // diagonal u_in - v_out
    out.push_back({u_in, v_in, v_out});
    out.push_back({u_in, v_out, u_out});
  } else {  // diagonal v_in - u_out
    out.push_back({u_in, v_in, u_out});
    out.push_back({v_in, v_out, u_out});
  }
}

}  // namespace

Eigen::VectorXd extrusion_offset_scales(const QuadSurfaceMesh& mesh, double max_scale) {
  const int nv = mesh.num_vertices();
  Eigen::VectorXd weight = Eigen::VectorXd::Zero(nv), projected = Eigen::VectorXd::Zero(nv);
  for (const auto& face : mesh.faces)
    for (const auto& t : triangulate_polygon(mesh.points, face)) {
      const Eigen::Vector3d a = mesh.points.row(t[0]).transpose(), b = mesh.points.row(t[1]).transpose(),
                            c = mesh.points.row(t[2]).transpose();
      const Eigen::Vector3d area = 0.5 * (b - a).cross(c - a);
      for (int v : t) {
        weight[v] += area.norm() / 3;
        projected[v] += mesh.normals.row(v).dot(area) / 3;
      }
    }
  Eigen::VectorXd scales = Eigen::VectorXd::Ones(nv);
  for (int v = 0; v < nv; ++v)
    if (projected[v] > 0) scales[v] = std::clamp(weight[v] / projected[v], 1.0, max_scale);
    else if (weight[v] > 0) scales[v] = max_scale;
  return scales;
}

double polygon_nonplanarity(const Eigen::MatrixX3d& points, const std::vector<int>& polygon) {
  if (polygon.size() < 4) return 0;
  Eigen::MatrixX3d centred(static_cast<Eigen::Index>(polygon.size()), 3);
  for (size_t k = 0; k < polygon.size(); ++k) centred.row(static_cast<Eigen::Index>(k)) = points.row(polygon[k]);
  const Eigen::RowVector3d mean = centred.colwise().mean();
  centred.rowwise() -= mean;
  // Full V: thin V is for dynamic column counts (an assertion in Eigen); V is 3 x 3 either way.
  Eigen::JacobiSVD<Eigen::MatrixX3d> svd(centred, Eigen::ComputeFullV);
  const Eigen::Vector3d normal = svd.matrixV().col(2);
  return (centred * normal).cwiseAbs().maxCoeff();
}

void polyhedron_volume_centroid(const Eigen::MatrixX3d& points, const std::vector<std::vector<int>>& faces,
                                double& volume, Eigen::Vector3d& centroid) {
  volume = 0;
  centroid.setZero();
  if (faces.empty()) return;
  const Eigen::Vector3d origin = points.row(faces[0][0]).transpose();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (const auto& face : faces) {
    const Eigen::Vector3d a = points.row(face[0]).transpose() - origin;
    for (size_t k = 1; k + 1 < face.size(); ++k) {
      const Eigen::Vector3d b = points.row(face[k]).transpose() - origin;
      const Eigen::Vector3d c = points.row(face[k + 1]).transpose() - origin;
      const double tetrahedron = a.dot(b.cross(c)) / 6;
      volume += tetrahedron;
      moment += tetrahedron * (a + b + c) / 4;
    }
  }
  centroid = origin + (volume != 0 ? Eigen::Vector3d(moment / volume) : Eigen::Vector3d::Zero());
}

BlockAssembly extrude_blocks(const QuadSurfaceMesh& mesh, const QuadMeshConnectivity& connectivity,
                             const BlockPattern& pattern, const ExtrudeBlocksOptions& options) {
  if (!(options.thickness > 0) || !std::isfinite(options.thickness))
    throw InputError("blocks", "thickness", "must be a finite number > 0, got " + std::to_string(options.thickness),
                     "give a positive shell thickness");
  if (!(options.density >= 0) || !std::isfinite(options.density))
    throw InputError("blocks", "density", "must be a finite number >= 0", "give the weight per unit volume");
  const int nv = mesh.num_vertices();
  BlockAssembly assembly;
  assembly.thickness = options.thickness;
  assembly.density = options.density;
  assembly.pattern = options.pattern_name;
  if (!(options.max_offset_scale >= 1))
    throw InputError("blocks", "max_offset_scale", "must be >= 1", "give the largest offset scale, e.g. 2");
  const Eigen::MatrixX3d offsets = (0.5 * options.thickness * extrusion_offset_scales(mesh, options.max_offset_scale))
                                       .asDiagonal() * mesh.normals;
  assembly.points.resize(2 * nv, 3);
  assembly.points.topRows(nv) = mesh.points - offsets;
  assembly.points.bottomRows(nv) = mesh.points + offsets;

  const int num_cells = static_cast<int>(pattern.cells.size());
  for (int cell = 0; cell < num_cells; ++cell) {
    BlockAssembly::Block block;
    block.cells = pattern.cells[cell];
    for (int f : block.cells) {
      const auto triangles = triangulate_polygon(mesh.points, mesh.faces[f]);
      add_cap(assembly.points, mesh.faces[f], triangles, nv, false, options.planar_tolerance, block.faces);
      add_cap(assembly.points, mesh.faces[f], triangles, 0, true, options.planar_tolerance, block.faces);
      for (int v : mesh.faces[f]) block.support = block.support || mesh.supported[v];
    }
    std::vector<int> loop, loop_edges;
    cell_boundary_loop(mesh, connectivity, pattern, cell, loop, loop_edges);
    const size_t n = loop.size();
    for (size_t k = 0; k < n; ++k)
      add_side(assembly.points, loop[k], loop[(k + 1) % n], nv, options.planar_tolerance, block.faces);

    // Neighbour across every boundary edge of the loop (-1: boundary of Q).
    std::vector<int> neighbour(n, -1);
    for (size_t k = 0; k < n; ++k) {
      const int e = loop_edges[k];
      const int f = connectivity.edge_faces[e][0], g = connectivity.edge_faces[e][1];
      if (f >= 0 && g >= 0) neighbour[k] = pattern.face_cell[pattern.face_cell[f] == cell ? g : f];
    }
    // Maximal runs of equal neighbour b > cell, starting after a change so
    // a run is not split where the cyclic loop wraps.
    size_t start = 0;
    while (start < n && neighbour[start] == neighbour[(start + n - 1) % n]) ++start;
    if (start == n) start = 0;  // one neighbour all around (or none)
    for (size_t step = 0; step < n;) {
      const size_t k = (start + step) % n;
      const int b = neighbour[k];
      size_t length = 1;
      while (length < n && neighbour[(k + length) % n] == b) ++length;
      if (b > cell) {
        BlockAssembly::Interface interface;
        interface.a = cell;
        interface.b = b;
        for (size_t j = 0; j <= length; ++j) interface.polygon.push_back(loop[(k + j) % n]);
        for (size_t j = length + 1; j-- > 0;) interface.polygon.push_back(loop[(k + j) % n] + nv);
        assembly.interfaces.push_back(std::move(interface));
      }
      step += length;
    }
    polyhedron_volume_centroid(assembly.points, block.faces, block.volume, block.centroid);
    block.mass = options.density * block.volume;
    assembly.blocks.push_back(std::move(block));
  }
  return assembly;
}

}  // namespace voussoir
