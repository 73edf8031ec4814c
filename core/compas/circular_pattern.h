#pragma once
// The circular radial form diagram of a dome as compas_tna 0.9 makes it
// (FormDiagram.create_circular_radial, and create_circular_radial_spaced for
// hoops spaced as on a hemisphere): n_parallels meridians from the centre (or
// from an oculus ring) to the rim, cut by n_hoops hoops; the rim supported
// (compas_tna's "all": its largest boundary). Vertices from the inside out,
// ring by ring, counter-clockwise from +x; faces counter-clockwise in plan.
// With no oculus: 1 + n_hoops n_parallels vertices, n_hoops n_parallels faces
// (triangles round the centre, quads elsewhere); with one, (n_hoops + 1)
// n_parallels vertices, n_hoops n_parallels quads and the oculus open (an
// unsupported boundary).

#include <Eigen/Core>

#include "core/compas/pattern_plan.h"
#include "core/scene.h"

namespace voussoir {

struct CircularPatternOptions {
  Eigen::Vector2d center{5.0, 5.0};
  double radius = 5.0;
  int n_hoops = 8, n_parallels = 20;
  double oculus_radius = 0.0;  // 0: closed at the centre
  // Plan: hoop k at r_o + k (R - r_o) / n_hoops (create_circular_radial);
  // Sphere: at r_o + (R - r_o) sin(k / n_hoops * pi / 2), the plan of hoops
  // equally spaced on a hemisphere (create_circular_radial_spaced).
  enum class Spacing { Plan, Sphere } spacing = Spacing::Plan;
};

// Throws InputError (source "pattern circular", the option, the fix) for a
// radius <= 0, an oculus outside [0, radius), fewer than 1 hoop or 3 parallels.
Scene circular_pattern(const CircularPatternOptions& options);

}  // namespace voussoir
