#include "core/remeshing/polyline_arrangement.h"

#include <CGAL/Arr_consolidated_curve_data_traits_2.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <unordered_map>

namespace voussoir {

namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using SegmentTraits = CGAL::Arr_segment_traits_2<Kernel>;
using Traits = CGAL::Arr_consolidated_curve_data_traits_2<SegmentTraits, int>;
using Arrangement = CGAL::Arrangement_2<Traits>;

struct SegmentInfo {
  int chain, side;
  Eigen::Vector2d direction;  // b - a of the input segment: its sign pattern is exact
};

}  // namespace

PlanGraph arrange_polylines(const std::vector<ArrangedPolyline>& polylines) {
  std::vector<Traits::Curve_2> curves;
  std::vector<SegmentInfo> info;
  for (const auto& line : polylines)
    for (size_t k = 0; k + 1 < line.points.size(); ++k) {
      const Eigen::Vector2d& a = line.points[k];
      const Eigen::Vector2d& b = line.points[k + 1];
      if (a == b) continue;
      curves.emplace_back(SegmentTraits::Curve_2(Kernel::Point_2(a.x(), a.y()), Kernel::Point_2(b.x(), b.y())),
                          static_cast<int>(info.size()));
      info.push_back({line.chain, line.side, b - a});
    }
  Arrangement arrangement;
  CGAL::insert(arrangement, curves.begin(), curves.end());

  PlanGraph graph;
  std::unordered_map<const void*, int> index;  // by vertex address
  index.reserve(arrangement.number_of_vertices());
  for (auto v = arrangement.vertices_begin(); v != arrangement.vertices_end(); ++v) {
    if (v->is_isolated()) continue;
    index[&*v] = static_cast<int>(graph.points.size());
    graph.points.emplace_back(CGAL::to_double(v->point().x()), CGAL::to_double(v->point().y()));
  }
  graph.corner.assign(graph.points.size(), 0);
  for (auto e = arrangement.edges_begin(); e != arrangement.edges_end(); ++e) {
    const int u = index.at(&*e->source()), v = index.at(&*e->target());
    int chain = -1, side = 0;
    for (auto d = e->curve().data().begin(); d != e->curve().data().end(); ++d) {
      const SegmentInfo& s = info[*d];
      if (s.chain < 0 || (chain >= 0 && chain <= s.chain)) continue;
      chain = s.chain;
      // The segment and the half-edge agree when both run left to right or both not (exact).
      const bool segment_left_to_right = s.direction.x() > 0 || (s.direction.x() == 0 && s.direction.y() > 0);
      const bool edge_left_to_right = e->direction() == CGAL::ARR_LEFT_TO_RIGHT;
      side = segment_left_to_right == edge_left_to_right ? s.side : -s.side;
    }
    graph.edges.push_back({u, v});
    graph.edge_chain.push_back(chain);
    graph.edge_side.push_back(side);
  }
  return graph;
}

}  // namespace voussoir
