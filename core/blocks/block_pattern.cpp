#include "core/blocks/block_pattern.h"

#include <algorithm>
#include <map>
#include <string>

#include "core/input_error.h"

namespace voussoir {

BlockPattern quad_pattern(const QuadSurfaceMesh& mesh, const QuadMeshConnectivity& connectivity) {
  return pattern_from_removed_edges(mesh, connectivity, std::vector<bool>(connectivity.num_edges(), false));
}

BlockPattern pattern_from_removed_edges(const QuadSurfaceMesh& mesh, const QuadMeshConnectivity& connectivity,
                                        const std::vector<bool>& removed) {
  BlockPattern pattern;
  pattern.removed = removed;
  pattern.face_cell.assign(static_cast<size_t>(mesh.num_faces()), -1);
  for (int seed = 0; seed < mesh.num_faces(); ++seed) {
    if (pattern.face_cell[seed] >= 0) continue;
    const int cell = static_cast<int>(pattern.cells.size());
    std::vector<int> faces = {seed}, stack = {seed};
    pattern.face_cell[seed] = cell;
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      for (int e : connectivity.face_edges[f]) {
        if (!removed[e]) continue;
        const int g = connectivity.opposite_face(e, f);
        if (g < 0 || pattern.face_cell[g] >= 0) continue;
        pattern.face_cell[g] = cell;
        faces.push_back(g);
        stack.push_back(g);
      }
    }
    std::sort(faces.begin(), faces.end());
    pattern.cells.push_back(std::move(faces));
  }
  return pattern;
}

void cell_boundary_loop(const QuadSurfaceMesh& mesh, const QuadMeshConnectivity& connectivity,
                        const BlockPattern& pattern, int cell, std::vector<int>& loop, std::vector<int>& loop_edges) {
  // Outgoing boundary half-edge of every vertex on the cell's boundary.
  std::map<int, std::pair<int, int>> next;  // vertex -> (next vertex, edge)
  size_t half_edges = 0;
  for (int f : pattern.cells[cell]) {
    const auto& face = mesh.faces[f];
    for (size_t k = 0; k < face.size(); ++k) {
      const int e = connectivity.face_edges[f][k];
      const int g = connectivity.opposite_face(e, f);
      if (g >= 0 && pattern.face_cell[g] == cell) continue;
      const int u = face[k], v = face[(k + 1) % face.size()];
      if (!next.emplace(u, std::make_pair(v, e)).second)
        throw NumericalFailure("block pattern: cell " + std::to_string(cell) + " touches itself at vertex " +
                               std::to_string(u) + " (its boundary is not one simple loop)");
      ++half_edges;
    }
  }
  loop.clear();
  loop_edges.clear();
  if (next.empty()) throw NumericalFailure("block pattern: cell " + std::to_string(cell) + " has no boundary");
  const int start = next.begin()->first;
  int v = start;
  do {
    loop.push_back(v);
    const auto found = next.find(v);
    if (found == next.end() || loop.size() > half_edges) break;
    loop_edges.push_back(found->second.second);
    v = found->second.first;
  } while (v != start);
  if (loop_edges.size() != half_edges || v != start)
    throw NumericalFailure("block pattern: the boundary of cell " + std::to_string(cell) + " is " +
                           std::to_string(half_edges) + " edges but its loop from vertex " + std::to_string(start) +
                           " closes after " + std::to_string(loop_edges.size()) + " (several loops: a cell with a hole)");
}

}  // namespace voussoir
