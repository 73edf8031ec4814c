// Benchmark of weights_from_mesh (fit-weights, Liu et al. 2013 Sec. 3.4) on a
// scene file with the solver options on the command line, to measure what
// each option does (the before/after table of docs/power-diagrams.md comes
// from scripts/bench-fit-weights.sh, which runs the CLI itself):
//   bench_weights_from_mesh SCENE.json [--from-zero] [--verbose]
//       [--proximal X] [--penalty X] [--max-updates N]
// prints one line: vertices updates ceres_solves ceres_iterations seconds
// relative_objective min_star/margin kkt success.

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "core/power/weights_from_mesh.h"
#include "core/scene_io.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s SCENE.json [--from-zero] [--verbose] [--proximal X] [--penalty X] [--max-updates N]\n",
                 argv[0]);
    return 1;
  }
  const voussoir::Scene scene = voussoir::read_scene(argv[1]);
  voussoir::WeightsFromMeshOptions options;
  bool from_zero = false;
  for (int a = 2; a < argc; ++a) {
    const std::string flag = argv[a];
    const bool has_value = a + 1 < argc;
    if (flag == "--from-zero") from_zero = true;
    else if (flag == "--verbose") options.verbose = true;
    else if (flag == "--proximal" && has_value) options.proximal_weight = std::atof(argv[++a]);
    else if (flag == "--penalty" && has_value) options.initial_penalty = std::atof(argv[++a]);
    else if (flag == "--max-updates" && has_value) options.max_outer_iterations = std::atoi(argv[++a]);
    else {
      std::fprintf(stderr, "unknown argument %s\n", flag.c_str());
      return 1;
    }
  }
  Eigen::MatrixX3i triangles(static_cast<Eigen::Index>(scene.faces.size()), 3);
  for (size_t f = 0; f < scene.faces.size(); ++f)
    for (int c = 0; c < 3; ++c) triangles(static_cast<Eigen::Index>(f), c) = scene.faces[f][c];
  if (!from_zero && scene.weights.size() == scene.num_vertices()) options.initial_weights = scene.weights;
  const voussoir::WeightsFromMeshResult fit =
      voussoir::weights_from_mesh(scene.vertices, triangles, scene.supported_mask(), scene.loads, options);
  std::printf("%d vertices, %d updates, %d Newton steps, %d Ceres evaluations, %.3f s, relative objective %.3g, "
              "min star / margin %.4g, kkt %.3g, penalty %.3g, %s: %s\n",
              scene.num_vertices(), fit.outer_iterations, fit.newton_steps, fit.inner_iterations, fit.seconds,
              fit.relative_objective, fit.min_hodge_star / (options.star_margin * fit.force_density_scale),
              fit.kkt_residual, fit.final_penalty, fit.success ? "success" : "FAILED", fit.message.c_str());
  return fit.success ? 0 : 2;
}
