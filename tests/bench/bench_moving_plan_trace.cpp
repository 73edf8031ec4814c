// Trace of the moving-plan descent (core/bestfit/moving_plan_descent.h;
// Panozzo et al. 2013 Sec. 5.2, Eq. 18-19): f after every accepted step and
// d_H / diagonal of the descent's state every EVERY steps, then the fit's own
// figures after the last pass (d_H of Panozzo Table 1, the stop, the L-BFGS
// restarts and the checkpoint the last pass fell back to).
//
//   bench_moving_plan_trace SCENE [EVERY]   (default 25)
//
// SCENE: a scene with a "bestfit" block and a form diagram (e.g. the output
// of `voussoir form-diagram`); the fit is `voussoir bestfit`'s with the
// block's options and the moving-plan descent.

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/bestfit/bestfit.h"
#include "core/bestfit/bestfit_spec.h"
#include "core/bestfit/bestfit_start.h"
#include "core/bestfit/sample_target_surface.h"
#include "core/scene_io.h"

int main(int argc, char** argv) {
  using namespace voussoir;
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_moving_plan_trace SCENE [EVERY]\n");
    return 2;
  }
  const std::string path = argv[1];
  const int every = argc > 2 ? std::max(1, std::atoi(argv[2])) : 25;
  const Scene scene = read_scene(path);
  const nlohmann::json& block = bestfit_block(scene, path);
  TargetSpec target = read_target_spec(block, path);
  BestFitStart start = bestfit_start(scene, block, path, {});
  BestFitInput input;
  input.target = target.target.get();
  input.target_surface = std::move(target.surface);
  input.plan = start.plan;
  input.faces = start.faces;
  input.edges = start.edges;
  input.supports = start.supports;
  BestFitOptions options = read_fit_options(block, path, {});
  options.method = DescentMethod::MovingPlan;
  const TriangleMesh target_mesh = input.target_surface.triangles.rows() > 0
                                       ? input.target_surface
                                       : sample_target_surface(*input.target, input.plan, input.faces,
                                                               options.target_subdivisions);
  const double diagonal = bounding_box_diagonal(target_mesh);
  std::printf("| step | f | d_H (descent state) |\n|---|---|---|\n");
  options.moving_plan.observe = [&](int step, double energy, const Eigen::MatrixX2d& plan,
                                    const Eigen::VectorXd& heights) {
    if (step % every != 0 && step != 1) return;
    Eigen::MatrixX3d vertices(plan.rows(), 3);
    vertices << plan, heights;
    const double distance = hausdorff_distance(triangle_mesh(vertices, input.faces), target_mesh, 0, nullptr,
                                               options.hausdorff_divisions) /
                            diagonal;
    std::printf("| %d | %.6g | %.4f |\n", step, energy, distance);
  };
  const BestFitResult result = best_fit(input, options);
  std::printf("\nsteps %d, stop %s, restarts %d, fallback_step %d, success %d, d_H %.4f, Err. %.1e, fit %.2f s%s%s\n",
              result.iterations, stop_reason_name(result.stop_reason), result.moving_plan.restarts,
              result.moving_plan.fallback_step, result.success ? 1 : 0, result.hausdorff_normalized,
              result.max_relative_residual, result.fit_seconds, result.success ? "" : ": ",
              result.success ? "" : result.message.c_str());
  return result.success ? 0 : 3;
}
