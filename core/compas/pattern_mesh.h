#pragma once
// A form-diagram pattern in plan, as the pattern functions of
// core/compas/ make them (compas_tna 0.9's FormDiagram.create_* layouts).

#include <Eigen/Core>
#include <vector>

namespace voussoir {

struct PatternMesh {
  // #V by 3 positions, z = 0.
  Eigen::MatrixX3d vertices;
  // Polygons, counter-clockwise in plan.
  std::vector<std::vector<int>> faces;
  // #E by 2 edges when the pattern has no faces (an arch); empty otherwise
  // (the edges are those of the faces).
  Eigen::MatrixX2i edges;
  // Supported vertices, ascending, as compas_tna assigns them.
  std::vector<int> supports;
};

// The plan rectangle of a rectangular pattern (compas_tna's x_span, y_span).
struct PlanRectangle {
  double x0 = 0, x1 = 10, y0 = 0, y1 = 10;
};

// compas_tna's `supports` of the rectangular patterns: "corners" (the four
// corners: compas_tna's corner_vertices, boundary vertices of degree 2 or
// turning by more than 20 degrees) or "all" (every boundary vertex).
enum class PatternSupports { Corners, All };

}  // namespace voussoir
