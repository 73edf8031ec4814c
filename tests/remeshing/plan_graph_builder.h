#pragma once
// Small hand-made plan graphs for the clean-up tests of Gamma_+
// (short_edge_collapse.h, t_junction_retraction.h), and their checks.

#include "core/remeshing/plan_graph.h"
#include "core/remeshing/planar_faces.h"
#include "core/remeshing/segment_crossings.h"

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

namespace voussoir::test_support {

struct Builder {
  PlanGraph g;
  std::map<std::string, int> at;
  void point(const std::string& name, double x, double y, bool corner = false) {
    at[name] = static_cast<int>(g.points.size());
    g.points.emplace_back(x, y);
    g.corner.push_back(corner);
  }
  void edge(const std::string& a, const std::string& b, int chain) {
    g.edges.push_back({at[a], at[b]});
    g.edge_chain.push_back(chain);
    g.edge_side.push_back(chain >= 0 ? 1 : 0);
  }
  // The boundary as one chain, CCW (domain on the left).
  void boundary(const std::vector<std::string>& loop) {
    for (size_t k = 0; k < loop.size(); ++k) edge(loop[k], loop[(k + 1) % loop.size()], 0);
  }
};

// Planar, every face CCW and simple, V - E + F = 1.
inline void expect_valid(const PlanGraph& g, const PlanarFaces& faces) {
  EXPECT_TRUE(crossing_edge_pairs(g.points, g.edges).empty());
  EXPECT_EQ(faces.nonpositive_faces, 0);
  EXPECT_EQ(faces.nonsimple_faces, 0);
  EXPECT_EQ(faces.components, 1);
  EXPECT_EQ(static_cast<long>(g.points.size()) - static_cast<long>(g.edges.size()) + static_cast<long>(faces.faces.size()), 1);
}

inline int non_quads(const PlanarFaces& faces) {
  int count = 0;
  for (const auto& face : faces.faces) count += face.size() != 4;
  return count;
}

}  // namespace voussoir::test_support
