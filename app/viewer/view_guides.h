#pragma once
// Orientation and scale in the 3D view, as the geometry the view draws
// (GL-free): a ground grid, a scale bar and the scales of force arrows, each
// at a "round" size of 1, 2 or 5 x 10^k scene units so that a user can read
// lengths off the picture, as Rhino's grid and Polyscope's ground plane do.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace voussoir::viewer {

// The smallest value 1, 2 or 5 x 10^k that is >= x, and the largest that is
// <= x (x > 0 and finite; 1 otherwise).
double round_step_at_least(double x);
double round_step_at_most(double x);

// Text of a round value: "0.2", "5", "1e+04" (%g, no float noise).
std::string round_value_text(double value);

// A square grid at height z covering the model's plan box [lo, hi] with one
// cell to spare on each side, its lines at multiples of `spacing`:
//   spacing = round_step_at_least(max plan side / 10), so 4 to 10 cells
//   span the model whatever its size.
struct GroundGrid {
  double spacing = 1, z = 0;
  Eigen::Vector2d lo = Eigen::Vector2d::Zero(), hi = Eigen::Vector2d::Ones();  // grid corners (multiples of spacing)
  int cells_x = 1, cells_y = 1;
};

// Inputs: lo, hi the model's 3D bounding box; ground_z the height of the
// ground (the lowest support). A flat or point-sized box gets spacing 1 for
// a zero extent (round_step_at_least of 0).
GroundGrid ground_grid(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double ground_z);

// The lowest z of the supported rows of `vertices`; without supports the
// lowest z of all of them (0 for none).
//   vertices: #V by 3; supported: #V flags
double ground_height(const Eigen::MatrixX3d& vertices, const std::vector<bool>& supported);

// A scale bar on the ground along +x, ending at the model's front corner
// (max x, max y: the corner nearest the default camera), half a grid cell
// outside the model: length = round_step_at_most(max plan side / 3).
struct ScaleBar {
  Eigen::Vector3d start = Eigen::Vector3d::Zero(), end = Eigen::Vector3d::UnitX();
  double length = 1;
};
ScaleBar scale_bar(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const GroundGrid& grid);

// How long force arrows are drawn: length = force x length_per_force, with
// the largest |force| drawn `longest` long. The legend reads "an arrow
// `reference_length` long = `reference_force`": reference_length is the
// scale bar's length, so the picture can be read against the bar.
struct ArrowScale {
  double length_per_force = 0;  // 0: no force to draw
  double reference_length = 1, reference_force = 0;
};
//   magnitudes: the forces' magnitudes (any sign); longest: > 0 world units
ArrowScale arrow_scale(const std::vector<double>& magnitudes, double longest, double reference_length);

// An arrow per force: from tail to head, the head at the point of application
// when `head_at_point` (loads pushing down onto a vertex, reactions pushing
// up into a support), else the tail there.
struct Arrows {
  std::vector<Eigen::Vector3d> tails, heads;
  std::vector<int> vertices;  // the vertex each arrow belongs to
};
//   points: #V by 3 application points; forces: #V by 3 (rows of zero length are skipped)
Arrows force_arrows(const Eigen::MatrixX3d& points, const Eigen::MatrixX3d& forces, const ArrowScale& scale,
                    bool head_at_point);

}  // namespace voussoir::viewer
