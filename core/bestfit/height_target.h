#pragma once
// Target height fields H(x, y) for best-fit (Panozzo et al. 2013 Sec. 3: "a
// height function H = H(x, y) defined over some planar domain"), behind one
// evaluator interface:
//   - a formula in x and y (muparser syntax, e.g. "0.3*(1 - x^2 - y^2)"; the
//     constant pi and the functions atan2(y, x) and hypot(x, y) are added),
//   - a triangle mesh that is a height field (OBJ through OpenMesh, PLY and
//     OFF through core/bestfit/ply_mesh.h and off_mesh.h, or arrays), evaluated by barycentric interpolation in the
//     plan triangle that holds (x, y),
//   - a grayscale PNG: pixel (0, 0) is the top-left corner of the plan extent
//     [x0, y0, x1, y1]; H = height_offset + height_scale * gray / 255,
//     bilinear between pixel centres.
// Outside a mesh or image target the height of the nearest point of its plan
// footprint is returned (height fields are extended constantly).

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace voussoir {

class HeightTarget {
 public:
  virtual ~HeightTarget() = default;
  virtual double height(double x, double y) const = 0;
  // What the target is, for reports ("formula 1 - x^2", "mesh target.obj").
  virtual std::string description() const = 0;
  // Heights at the plan positions of the rows of `points` (#P by >= 2):
  // height() at each, unless a target evaluates many points faster (a
  // formula: on two threads), always to the same values.
  virtual Eigen::VectorXd heights(const Eigen::MatrixXd& points) const;
};

// Throws InputError(source, "bestfit.target.formula", ...) when the formula
// does not parse or uses a variable other than x and y.
std::unique_ptr<HeightTarget> make_formula_target(const std::string& formula, const std::string& source);

// A height-field triangle mesh. vertices #V by 3 (x, y, H); triangles #T by 3.
// Throws InputError when a triangle is degenerate in plan.
std::unique_ptr<HeightTarget> make_mesh_target(const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& triangles,
                                               const std::string& source);

// Reads an OBJ or PLY mesh with OpenMesh, an OFF mesh with read_off_mesh
// (polygons are fanned into triangles), and returns its vertices and triangles.
void read_height_field_mesh(const std::string& path, Eigen::MatrixX3d& vertices, Eigen::MatrixX3i& triangles);

std::unique_ptr<HeightTarget> make_mesh_file_target(const std::string& path);

// extent = {x0, y0, x1, y1}.
std::unique_ptr<HeightTarget> make_image_target(const std::string& png_path, const Eigen::Vector4d& extent,
                                                double height_scale, double height_offset);

}  // namespace voussoir
