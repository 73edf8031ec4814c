#pragma once
// Evenly spaced streamlines of both families of a cross field (Jobard and
// Lefer 1997, "Creating evenly-spaced streamlines of arbitrary density"),
// the line families whose intersections make the quad-dominant form
// diagram Gamma_+ (Alliez et al. 2003; Panozzo Sec. 4.2, last part).
//
// Guide polylines (open edges, supported edges, features) are lines from the
// start: streamlines stop near a guide they run along and seed from it.
// A streamline stops when it leaves the domain (its last point is the first
// point outside), comes within test_ratio * spacing of a parallel line
// (it then joins that line head-on or runs straight a little further so that
// it meets the line it converges to; with run_on_only_to_meet it stops there
// when the straight run would not reach that line), or turns sharply (near
// a singularity).
// Guides with extend_ends are continued from their ends along the field.
// "Parallel" means the tangents differ by less than 45 degrees: the two
// families of a cross field are told apart locally, without a global split,
// so fields with singularities need no cut graph.

#include "core/remeshing/cross_field_sampler.h"

#include <Eigen/Core>
#include <vector>

namespace voussoir {

struct StreamlineOptions {
  double spacing = 1;             // d_sep: distance between neighbouring parallel lines (h)
  double test_ratio = 0.5;        // d_test / d_sep: a line stops this close to a parallel one
  double seed_ratio = 0.8;        // a seed needs this * d_sep free of parallel lines
  double step_ratio = 0.2;        // integration step / d_sep (second-order Runge-Kutta)
  double min_length_ratio = 1.0;  // shorter lines (in d_sep) are dropped
  double guide_parallel_cos = 0.97;  // a guide stops a line only when nearly parallel (14 degrees)
  double simplify_ratio = 0.01;   // polylines are simplified within this * d_sep
  // A line within d_test of a parallel one runs straight on 1.5 d_test to
  // meet it. Where the two are nearly parallel the run does not reach the
  // other line and only crosses one more line of the other family, inside the
  // strip thinner than d_test, so the T-junction left there has a short side.
  // With this the line then stops where it is: its last crossing lies where
  // the strip is still about d_test wide.
  bool run_on_only_to_meet = false;
};

// A line already in the diagram. With extend_ends, a streamline continues
// it from each end where the continuation enters the domain: a feature that
// ends inside the domain then has no free end, and a reflex boundary corner
// sends its two lines into the domain.
struct GuideLine {
  std::vector<Eigen::Vector2d> points;
  bool extend_ends = false;
};

// A line that leaves `point` along `direction` only: a separatrix of a
// singular point (separatrix_directions.h). Traced before any seed, it
// starts one integration step out, with `point` as its first point.
struct PointLine {
  Eigen::Vector2d point = Eigen::Vector2d::Zero(), direction = Eigen::Vector2d::UnitX();
};

struct Streamlines {
  // One polyline per kept streamline, points in order.
  std::vector<std::vector<Eigen::Vector2d>> lines;
  int seeds_tried = 0;
  int lines_dropped = 0;  // traced but shorter than the minimum length
};

// Inputs:
//   field    the cross field and point location on the plan mesh
//   guides        polylines already in the diagram (chains)
//   options       spacing and tolerances
//   separatrices  lines from singular points, traced first (none by default)
// Output: the streamlines (guides not included).
Streamlines trace_evenly_spaced_streamlines(const CrossFieldSampler& field,
                                            const std::vector<GuideLine>& guides,
                                            const StreamlineOptions& options,
                                            const std::vector<PointLine>& separatrices = {});

}  // namespace voussoir
