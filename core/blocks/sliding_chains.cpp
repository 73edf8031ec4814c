#include "core/blocks/sliding_chains.h"

#include <algorithm>

namespace voussoir {
namespace {

int local_index(const std::vector<int>& face_edges, int e) {
  return static_cast<int>(std::find(face_edges.begin(), face_edges.end(), e) - face_edges.begin());
}

// Walks the strip entering face f through edge e; false if it meets a
// non-quad face or runs longer than #F (a loop).
bool trace_strip(const QuadSurfaceMesh& mesh, const QuadMeshConnectivity& connectivity, int f, int e,
                 std::vector<int>& faces, std::vector<int>& sides, int& last_edge) {
  faces.clear();
  sides.clear();
  while (true) {
    if (mesh.faces[f].size() != 4 || static_cast<int>(faces.size()) > mesh.num_faces()) return false;
    const auto& edges = connectivity.face_edges[f];
    const int k = local_index(edges, e);
    faces.push_back(f);
    sides.push_back(edges[(k + 1) % 4]);
    sides.push_back(edges[(k + 3) % 4]);
    e = edges[(k + 2) % 4];
    const int g = connectivity.opposite_face(e, f);
    if (g < 0) {
      last_edge = e;
      return true;
    }
    f = g;
  }
}

}  // namespace

SlidingChainsResult sliding_chains(const QuadSurfaceMesh& mesh, const QuadMeshConnectivity& connectivity,
                                   const BlockPattern& pattern) {
  SlidingChainsResult result;
  std::vector<int> faces, sides;
  for (int first = 0; first < connectivity.num_edges(); ++first) {
    if (!connectivity.is_boundary_edge(first)) continue;
    const int f = std::max(connectivity.edge_faces[first][0], connectivity.edge_faces[first][1]);
    int last = -1;
    if (!trace_strip(mesh, connectivity, f, first, faces, sides, last) || last < first) continue;
    ++result.strips;
    if (!is_open_edge(mesh, connectivity, first) && !is_open_edge(mesh, connectivity, last)) continue;
    const bool bounded = std::all_of(sides.begin(), sides.end(), [&](int e) {
      return !connectivity.is_boundary_edge(e) && !pattern.removed[e];
    });
    if (!bounded) continue;
    SlidingChain chain;
    chain.faces = faces;
    chain.first_edge = first;
    chain.last_edge = last;
    for (int g : faces)
      if (std::find(chain.blocks.begin(), chain.blocks.end(), pattern.face_cell[g]) == chain.blocks.end())
        chain.blocks.push_back(pattern.face_cell[g]);
    result.chains.push_back(std::move(chain));
  }
  return result;
}

}  // namespace voussoir
