#pragma once
// The plan parameters shared by the form-diagram patterns of core/compas/
// (compas_tna 0.9's FormDiagram.create_* layouts). Each pattern function
// returns a Scene: vertices at z = 0, faces counter-clockwise in plan (edges
// those of the faces) or, without faces, explicit edges, and supports.

namespace voussoir {

// The plan rectangle of a rectangular pattern (compas_tna's x_span, y_span).
struct PlanRectangle {
  double x0 = 0, x1 = 10, y0 = 0, y1 = 10;
};

// compas_tna's `supports` of the rectangular patterns: "corners" (the four
// corners: compas_tna's corner_vertices, boundary vertices of degree 2 or
// turning by more than 20 degrees) or "all" (every boundary vertex).
enum class PatternSupports { Corners, All };

}  // namespace voussoir
