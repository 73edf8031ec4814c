#pragma once
// The stress potential of a power-diagram parameterisation and smooth
// versions of it (Liu et al. 2013, Sec. 4.1 and 4.3 step 1, Eq. 9-10).
//
//   Liu Eq. 9:  Phi_i = (x_i^2 + y_i^2 - w_i) / 2   (the lifted points; Phi is the
//           piecewise-linear union of the lifted triangles)
//   Liu Eq. 10: w_0(x, y) = x^2 + y^2 - 2 Phi_0(x, y)
//
// A smooth Phi_0 is either analytic (a quadratic a x^2 + b y^2 + c xy + d x +
// e y + f, which covers Liu's Fig. 6 and Fig. 8 potentials) or the
// discrete Phi refined by modified butterfly subdivision (Zorin et al. 1996)
// applied `levels` times (the paper uses 2) and evaluated smoothly.

#include <Eigen/Core>
#include <memory>
#include <string>

namespace voussoir {

// V #V by 2, w #V -> #V values (Liu Eq. 9).
Eigen::VectorXd stress_potential_from_weights(const Eigen::MatrixX2d& V, const Eigen::VectorXd& w);
// Inverse of Liu Eq. 9 (= Eq. 10 at the vertices): w_i = x_i^2 + y_i^2 - 2 Phi_i.
Eigen::VectorXd weights_from_stress_potential(const Eigen::MatrixX2d& V, const Eigen::VectorXd& phi);

// A smooth potential Phi_0 with its gradient and Hessian.
class StressPotentialField {
 public:
  virtual ~StressPotentialField() = default;
  virtual double value(const Eigen::Vector2d& p) const = 0;
  virtual Eigen::Vector2d gradient(const Eigen::Vector2d& p) const = 0;
  virtual Eigen::Matrix2d hessian(const Eigen::Vector2d& p) const = 0;
  // Gradient and Hessian together (one pass for grid-sampled fields).
  virtual void gradient_and_hessian(const Eigen::Vector2d& p, Eigen::Vector2d& gradient_out,
                                    Eigen::Matrix2d& hessian_out) const {
    gradient_out = gradient(p);
    hessian_out = hessian(p);
  }
  // Liu Eq. 10 and its gradient: w_0 = |p|^2 - 2 Phi_0, grad w_0 = 2 p - 2 grad Phi_0.
  double weight(const Eigen::Vector2d& p) const { return p.squaredNorm() - 2 * value(p); }
  Eigen::Vector2d weight_gradient(const Eigen::Vector2d& p) const { return 2 * p - 2 * gradient(p); }
};

// Phi_0 = a x^2 + b y^2 + c x y + d x + e y + f.
struct QuadraticPotential {
  double a = 0.5, b = 0.5, c = 0, d = 0, e = 0, f = 0;
};
std::unique_ptr<StressPotentialField> make_quadratic_potential(const QuadraticPotential& q);

// Parses "a,b,c[,d,e,f]" or a named potential: "fig6" (x^2 + 5y^2 + xy) or
// "fig8" ((x^2 + y^2)/2). Throws std::invalid_argument on anything else.
QuadraticPotential parse_quadratic_potential(const std::string& text);

// One level of modified butterfly subdivision of the scalar field `values` on
// the plan triangulation (V, F): every edge gets a new vertex at its midpoint
// whose value follows Zorin et al.'s rules (10-point stencil between regular
// interior vertices, the valence-k stencil at an irregular end, the 4-point
// rule on boundary edges); each triangle becomes four. Outputs replace inputs.
// move_positions: apply the stencils to the plan positions too (subdividing the
// surface (x, y, Phi) as a whole); otherwise new vertices sit at edge midpoints.
void butterfly_subdivide(Eigen::MatrixX2d& V, Eigen::MatrixX3i& F, Eigen::VectorXd& values,
                         bool move_positions = false);

// Phi_0 from the discrete potential: butterfly subdivision of (x, y, Phi) `levels` times,
// evaluated by a moving least-squares quadratic over the refined samples within
// twice the mean edge length (so Phi_0, grad Phi_0 and Hess Phi_0 are smooth
// and consistent; a piecewise-linear evaluation makes Liu Eq. 14 chatter), sampled
// once into a bicubic Hermite grid of the mean edge length for speed.
// V #V by 2, F #F by 3, phi #V.
std::unique_ptr<StressPotentialField> make_subdivided_potential(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F,
                                                                const Eigen::VectorXd& phi, int levels = 2);

// A piecewise-linear scalar field on a plan triangulation (used for Phi_0 and
// for the load distribution of remeshing step (e)); hessian() is zero.
std::unique_ptr<StressPotentialField> make_piecewise_linear_field(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F,
                                                                  const Eigen::VectorXd& values);

}  // namespace voussoir
