#include "core/self_weight_equilibrium.h"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <sstream>

namespace voussoir {
namespace {

using Product = std::function<Eigen::VectorXd(const Eigen::VectorXd&)>;

// GMRES (Saad and Schultz 1986) for A x = b from x = 0, at most `dimension`
// products, until |A x - b| <= tolerance |b|.
Eigen::VectorXd gmres(const Product& product, const Eigen::VectorXd& b, int dimension, double tolerance) {
  const double b_norm = b.norm();
  if (b_norm == 0) return Eigen::VectorXd::Zero(b.size());
  Eigen::MatrixXd basis(b.size(), dimension + 1);
  Eigen::MatrixXd hessenberg = Eigen::MatrixXd::Zero(dimension + 1, dimension);
  basis.col(0) = b / b_norm;
  Eigen::VectorXd coefficients;
  for (int j = 0; j < dimension; ++j) {
    Eigen::VectorXd w = product(basis.col(j));
    for (int i = 0; i <= j; ++i) {  // modified Gram-Schmidt
      hessenberg(i, j) = w.dot(basis.col(i));
      w -= hessenberg(i, j) * basis.col(i);
    }
    hessenberg(j + 1, j) = w.norm();
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(j + 2);
    rhs(0) = b_norm;
    const Eigen::MatrixXd h = hessenberg.topLeftCorner(j + 2, j + 1);
    coefficients = h.householderQr().solve(rhs);
    const bool breakdown = hessenberg(j + 1, j) <= 1e-14 * b_norm;
    if ((h * coefficients - rhs).norm() <= tolerance * b_norm || breakdown || !coefficients.allFinite()) break;
    basis.col(j + 1) = w / hessenberg(j + 1, j);
  }
  if (!coefficients.allFinite()) return Eigen::VectorXd::Zero(b.size());
  return basis.leftCols(coefficients.size()) * coefficients;
}

// One evaluation of G: the heights for the loads, the loads of that surface.
struct Evaluation {
  Eigen::VectorXd loads, heights, image, residual;  // residual = image - loads, 0 at supports
  double relative = INFINITY;                        // max |residual| / max |image| over unsupported
};

}  // namespace

SelfWeightResult iterate_self_weight(const Eigen::MatrixX3d& vertices, const std::vector<std::vector<int>>& faces,
                                     const std::vector<bool>& supported, const Eigen::VectorXd& fixed_loads,
                                     const Eigen::VectorXd& thickness, const HeightsForLoads& heights_for_loads,
                                     const SelfWeightOptions& options) {
  const Eigen::VectorXd weight_per_area =
      thickness.size() > 0 ? Eigen::VectorXd(options.density * thickness)
                           : Eigen::VectorXd::Constant(vertices.rows(), options.density);
  Eigen::MatrixX3d surface = vertices;
  auto surface_loads = [&](const Eigen::VectorXd& heights) {
    surface.col(2) = heights;
    return Eigen::VectorXd(fixed_loads + weight_per_area.cwiseProduct(vertex_dual_areas(
                                             surface, faces, options.area_kind, AreaMeasure::Surface)));
  };
  Eigen::VectorXd free_mask(vertices.rows());
  for (Eigen::Index i = 0; i < free_mask.size(); ++i) free_mask(i) = supported[static_cast<size_t>(i)] ? 0.0 : 1.0;

  SelfWeightResult result;
  auto evaluate = [&](const Eigen::VectorXd& loads) {
    Evaluation e;
    e.loads = loads;
    e.heights = heights_for_loads(loads);
    ++result.iterations;
    e.image = surface_loads(e.heights);
    e.residual = (e.image - loads).cwiseProduct(free_mask);
    const double scale = e.image.cwiseProduct(free_mask).cwiseAbs().maxCoeff();
    e.relative = e.residual.cwiseAbs().maxCoeff() / (scale > 0 ? scale : 1.0);
    if (!std::isfinite(e.relative)) e.relative = INFINITY;
    return e;
  };
  Evaluation current = evaluate(surface_loads(vertices.col(2)));
  const double first = current.relative;
  // Records an accepted iterate and asks the callback whether to go on.
  auto accept = [&] {
    result.residuals.push_back(current.relative);
    if (!options.progress) return;
    const double decades = std::log10(first / options.tolerance);
    const double fraction = decades > 0 ? std::log10(first / current.relative) / decades : 1.0;
    std::ostringstream stage;
    stage << "self-weight: load residual " << current.relative << " after " << result.iterations << " solves";
    result.cancelled =
        !report_progress(options.progress, std::isfinite(fraction) ? std::clamp(fraction, 0.0, 1.0) : -1.0, stage.str());
  };
  accept();
  auto done = [&] {
    return result.cancelled || current.relative <= options.tolerance || result.iterations >= options.max_iterations;
  };

  // Plain steps: the method itself, or two to leave the flat start (where
  // right-angled plan triangles sit on the kink of the mixed Voronoi cells).
  for (int step = 0; !done() && (options.method == SelfWeightMethod::Plain || step < 2); ++step) {
    current = evaluate(current.image);
    accept();
  }
  while (!done() && std::isfinite(current.relative)) {
    const Evaluation base = current;
    const Product jacobian_times = [&](const Eigen::VectorXd& v) {
      const double h = 1e-7 * (1 + base.loads.norm()) / v.norm();
      return Eigen::VectorXd((evaluate(base.loads + h * v).residual - base.residual) / h);
    };
    const Eigen::VectorXd step = gmres(jacobian_times, -base.residual, options.krylov_dimension, 1e-3);
    // Backtracking on |R|; when no step length helps, one plain step.
    bool accepted = false;
    for (double t = 1; t >= 1e-4 && result.iterations < options.max_iterations; t /= 2) {
      Evaluation trial = evaluate(base.loads + t * step);
      if (trial.residual.norm() < (1 - 1e-4 * t) * base.residual.norm()) {
        current = std::move(trial);
        accepted = true;
        break;
      }
    }
    if (!accepted) current = evaluate(base.image);
    ++result.newton_steps;
    accept();
  }

  result.load_residual = current.relative;
  result.converged = !result.cancelled && current.relative <= options.tolerance;
  // Supports' loads move nothing: give them the surface's.
  result.loads = current.loads.cwiseProduct(free_mask) +
                 current.image.cwiseProduct(Eigen::VectorXd::Ones(free_mask.size()) - free_mask);
  result.heights = current.heights;
  if (result.cancelled) {
    std::ostringstream message;
    message << cancelled_message() << " after " << result.iterations << " equilibrium solves (load residual "
            << result.load_residual << ")";
    result.message = message.str();
  } else if (!result.converged) {
    std::ostringstream message;
    message << "the self-weight iteration did not converge: after " << result.iterations
            << " equilibrium solves the loads differ from the surface's by " << result.load_residual
            << " of the largest load (tolerance " << options.tolerance << "); the highest vertex is at z = "
            << current.heights.maxCoeff()
            << " (when it keeps rising the force densities are too small to carry the self-weight: raise them)";
    result.message = message.str();
  }
  return result;
}

nlohmann::json self_weight_report(const SelfWeightOptions& options, const SelfWeightResult& result,
                                  const Eigen::VectorXd& thickness) {
  nlohmann::json report = {{"density", options.density},
          {"area", options.area_kind == DualArea::Barycentric ? "barycentric" : "voronoi"},
          {"measure", "surface"},
          {"method", options.method == SelfWeightMethod::Plain ? "plain" : "newton-krylov"},
          {"tolerance", options.tolerance},
          {"iterations", result.iterations},
          {"newton_steps", result.newton_steps},
          {"load_residual", result.load_residual}};
  report["thickness"] = thickness.size() > 0 ? "per vertex" : "none";
  if (thickness.size() > 0) {
    report["thickness_min"] = thickness.minCoeff();
    report["thickness_max"] = thickness.maxCoeff();
  }
  return report;
}

}  // namespace voussoir
