#pragma once
// Rectangular form-diagram patterns as compas_tna 0.9 makes them
// (FormDiagram.create_ortho, create_cross, create_fan): the same vertices,
// faces and supports, numbered row by row (Y, then X) and with faces
// counter-clockwise in plan. Form diagrams of the thrust networks of Block &
// Ochsendorf's TNA, the force-density setting of Panozzo et al. 2013 Sec. 3.
// Each throws InputError (source "pattern KIND", the option, the fix) for
// parameters compas_tna refuses or that make a degenerate pattern.

#include "core/compas/pattern_plan.h"
#include "core/scene.h"

namespace voussoir {

// A grid of nx by ny quads: (nx + 1)(ny + 1) vertices.
struct OrthoPatternOptions {
  PlanRectangle rectangle;
  int nx = 10, ny = 10;
  PatternSupports supports = PatternSupports::Corners;
};
Scene ortho_pattern(const OrthoPatternOptions& options);

// An n by n grid whose cells along both diagonals of the rectangle are split
// by those diagonals (an X of diagonals through the centre): (n + 1)^2
// vertices, n^2 + 2n faces. n must be even (for odd n the diagonals would
// cross inside the centre cell).
struct CrossPatternOptions {
  PlanRectangle rectangle;
  int n = 10;
  PatternSupports supports = PatternSupports::Corners;
};
Scene cross_pattern(const CrossPatternOptions& options);

// Fans of straight lines from each corner to the two mid-lines of the
// rectangle (n_fans / 2 + 1 lines per mid-line and corner), cut by n_hoops / 2
// hoops parallel to the sides; both counts even. With a = n_fans / 2,
// b = n_hoops / 2: 4 + 4 (2a + 1)(b - 1) + 4a + 1 vertices, 8ab faces.
struct FanPatternOptions {
  PlanRectangle rectangle;
  int n_fans = 10, n_hoops = 10;
  PatternSupports supports = PatternSupports::Corners;
};
Scene fan_pattern(const FanPatternOptions& options);

}  // namespace voussoir
