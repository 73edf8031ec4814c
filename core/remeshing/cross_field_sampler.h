#pragma once
// Point location in a plan triangle mesh and a continuous cross field
// interpolated from one representative angle per triangle (the discrete
// field of Panozzo Sec. 4.2, Eq. 8-10: theta_i per triangle, 4-fold
// symmetric). Streamline tracing and the quality figures both sample the
// field through this class so that they see the same directions.
//
// The field is made continuous by averaging the 4-fold symmetric vectors
// (cos 4 theta, sin 4 theta) of the triangles around each vertex and
// interpolating them linearly (Ray et al. 2008 representation vectors).

#include "core/fields/plan_mesh.h"
#include "core/remeshing/triangle_grid.h"

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace voussoir {

// The parts of a sampler that depend on M alone: point location and the
// corner angles that weight each triangle's cross at its vertices. Made
// before the field is solved when there is a core to spare.
struct CrossFieldSamplerMesh {
  TriangleGrid grid;
  Eigen::MatrixX3d corner_angles;  // #T by 3, at triangles(t, k)
};
// mesh: finite positions and triangles with indices in range (as the sampler checks).
CrossFieldSamplerMesh cross_field_sampler_mesh(const PlanTriangleMesh& mesh);

class CrossFieldSampler {
 public:
  // Inputs:
  //   mesh    #V by 2 positions, #T by 3 CCW triangles
  //   angles  #T representative angles (radians from +x)
  //   made    cross_field_sampler_mesh(mesh) if already made, else made here
  // Throws InputError if sizes differ or an angle is not finite.
  CrossFieldSampler(const PlanTriangleMesh& mesh, const Eigen::VectorXd& angles,
                    std::optional<CrossFieldSamplerMesh> made = std::nullopt);

  // The triangle containing p (closed), or -1 when p is outside the mesh.
  int locate(const Eigen::Vector2d& p) const;

  // Unit direction of the cross at p (inside triangle t) closest to `near`;
  // one of the four directions theta + k pi/2.
  Eigen::Vector2d direction(const Eigen::Vector2d& p, int t, const Eigen::Vector2d& near) const;

  // Representative angle of the cross at p inside triangle t.
  double angle(const Eigen::Vector2d& p, int t) const;

  const PlanTriangleMesh& mesh() const { return mesh_; }
  double diagonal() const { return grid_.diagonal(); }

 private:
  const PlanTriangleMesh& mesh_;
  Eigen::VectorXd angles_;
  Eigen::MatrixX2d vertex_vectors_;  // #V by 2 averaged (cos 4 theta, sin 4 theta)
  TriangleGrid grid_;
};

}  // namespace voussoir
