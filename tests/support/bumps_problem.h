#pragma once
// The Bumps target of examples/bestfit/bumps.json (Panozzo et al. 2013
// Fig. 4 / Table 1 "Bumps") on its domain [-1, 1]^2 triangulated at a given
// spacing, the whole boundary supported. Shared by the best-fit descent's
// tests and the step-cost benchmark.

#include <memory>

#include "core/bestfit/bestfit.h"
#include "core/bestfit/form_diagram_grid.h"
#include "core/bestfit/support_selection.h"
#include "core/network.h"

namespace voussoir::test_support {

struct BumpsProblem {
  std::unique_ptr<HeightTarget> target = make_formula_target(
      "0.6*(1-x^2)*(1-y^2) + 0.12*(exp(-((x-0.45)^2+(y-0.45)^2)/0.03) + exp(-((x+0.45)^2+(y-0.45)^2)/0.03) + "
      "exp(-((x-0.45)^2+(y+0.45)^2)/0.03) + exp(-((x+0.45)^2+(y+0.45)^2)/0.03))",
      "bumps");
  BestFitInput input;

  explicit BumpsProblem(double spacing) {
    PlanDomain domain;
    domain.outer = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    const FormDiagram diagram = triangulate_domain(domain, spacing);
    SupportSelection selection;
    selection.whole_boundary = true;
    input.plan = diagram.vertices;
    input.faces = diagram.faces;
    input.edges = edges_from_faces(diagram.faces);
    input.supports = select_supports(diagram.vertices, diagram.boundary_loops, selection);
    input.target = target.get();
  }
};

}  // namespace voussoir::test_support
