#pragma once
// Geometric validity of a plan domain given as loops (the best-fit block's
// `domain`, a scene's `boundary`): each loop a simple polygon with area, each
// hole inside the outer loop and outside the other holes. Otherwise "inside"
// has no meaning, and a triangulation (Panozzo et al. 2013 Sec. 4; Liu et al.
// 2013 Sec. 3.4, the boundary of the power diagram) would silently drop or
// keep the wrong triangles.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace voussoir {

// Even-odd test: is `point` inside `polygon` (#P plan points, either orientation)?
bool polygon_contains(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& point);

// Inputs:
//   loops       the loops, each #P by 2 plan points in order (closed implicitly);
//               loops[0] is the outer loop when has_outer, every other a hole
//   names       one element name per loop for messages, e.g. "boundary.holes[1]"
//   has_outer   false when there is no outer loop (e.g. the convex hull is meant)
//   source      the file named in messages
// Throws InputError(source, the loop's name, what is wrong, the fix) for a loop
// of fewer than 3 points or no area, segments that cross or touch (in a loop or
// between loops), a hole outside the outer loop or inside another hole.
void check_plan_loops(const std::vector<std::vector<Eigen::Vector2d>>& loops, const std::vector<std::string>& names,
                      bool has_outer, const std::string& source);

}  // namespace voussoir
