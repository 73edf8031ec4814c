// voussoir fit-weights IN.json -o OUT.json: power weights that fit a
// self-supporting mesh (Liu et al. 2013 Sec. 3.4, the QP of Eq. 15).

#include <Eigen/Core>
#include <iostream>
#include <memory>
#include <unordered_map>

#include "app/cli/commands.h"
#include "core/input_error.h"
#include "core/power/weights_from_mesh.h"
#include "core/scene_io.h"
#include "core/vertical_equilibrium.h"

namespace voussoir::cli {

void add_fit_weights_command(CLI::App& app) {
  struct Arguments {
    std::string input, output;
    int fixed_vertex = 0;
    bool from_zero = false, verbose = false;
  };
  auto args = std::make_shared<Arguments>();
  CLI::App* command = app.add_subcommand(
      "fit-weights",
      "Fit power weights to a self-supporting triangle mesh: minimise the vertical disequilibrium "
      "sum_i (sum_j star_ij (z_i - z_j) - F_i)^2 over the unsupported vertices subject to a non-negative Hodge "
      "star on every interior edge (the triangulation is kept). Writes weights, force_densities (the fitted "
      "Hodge stars; 0 on boundary edges, which join supports) and report.objective, report.constraint_violation, "
      "report.min_hodge_star, report.outer_iterations, report.seconds. Vertices are not changed. See "
      "docs/power-diagrams.md.");
  command->add_option("input", args->input, "Scene with vertices (x, y, z), triangle faces, supports, loads")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("-o,--output", args->output, "Output scene file (written atomically)")->required();
  command->add_option("--fixed-vertex", args->fixed_vertex, "Vertex whose weight is fixed (shift invariance)")
      ->capture_default_str();
  command->add_flag("--from-zero", args->from_zero, "Start from zero weights even if the file has \"weights\"");
  command->add_flag("--verbose", args->verbose, "Print the augmented-Lagrangian updates");

  command->callback([args] {
    Scene scene = read_scene(args->input);
    const int num_vertices = scene.num_vertices();
    Eigen::MatrixX3i triangles(static_cast<Eigen::Index>(scene.faces.size()), 3);
    for (size_t f = 0; f < scene.faces.size(); ++f) {
      if (scene.faces[f].size() != 3)
        throw InputError(args->input, "faces[" + std::to_string(f) + "]",
                         "has " + std::to_string(scene.faces[f].size()) + " vertices; fit-weights needs triangles",
                         "triangulate the mesh");
      for (int c = 0; c < 3; ++c) triangles(static_cast<Eigen::Index>(f), c) = scene.faces[f][c];
    }
    if (scene.loads.size() != num_vertices)
      throw InputError(args->input, "loads", "missing", "give one vertical load per vertex");
    if (args->fixed_vertex < 0 || args->fixed_vertex >= num_vertices)
      throw InputError(args->input, "--fixed-vertex", "out of range", "give a vertex index");
    WeightsFromMeshOptions options;
    options.fixed_vertex = args->fixed_vertex;
    options.verbose = args->verbose;
    if (!args->from_zero && scene.weights.size() == num_vertices) options.initial_weights = scene.weights;

    WeightsFromMeshResult result;
    try {
      result = weights_from_mesh(scene.vertices, triangles, scene.supported_mask(), scene.loads, options);
    } catch (const InputError& error) {
      throw error.in(args->input);
    }
    if (!result.success)
      throw NumericalFailure(args->input + ": " + result.message + " (objective " + std::to_string(result.objective) +
                             ", min Hodge star " + std::to_string(result.min_hodge_star) + ")");

    // Force densities on the scene's edges (every one must be a triangle edge).
    std::unordered_map<long long, int> fitted_edge;
    for (Eigen::Index e = 0; e < result.edges.rows(); ++e)
      fitted_edge[static_cast<long long>(result.edges(e, 0)) * num_vertices + result.edges(e, 1)] = static_cast<int>(e);
    Eigen::VectorXd force_densities(scene.num_edges());
    for (int e = 0; e < scene.num_edges(); ++e) {
      const int i = std::min(scene.edges(e, 0), scene.edges(e, 1)), j = std::max(scene.edges(e, 0), scene.edges(e, 1));
      const auto it = fitted_edge.find(static_cast<long long>(i) * num_vertices + j);
      if (it == fitted_edge.end())
        throw InputError(args->input, "edges[" + std::to_string(e) + "]", "is not an edge of the triangles",
                         "leave out \"edges\" or list only triangle edges");
      force_densities(e) = result.constrained[it->second] ? result.hodge_stars(it->second) : 0.0;
    }
    // The mesh these weights produce on this triangulation, against the input.
    std::vector<bool> supported = scene.supported_mask();
    for (int v : result.excluded_vertices) supported[v] = true;  // hidden: not part of the mesh
    const VerticalEquilibriumResult reproduced =
        solve_vertical_equilibrium(scene.edges, supported, force_densities, scene.loads, scene.vertices.col(2));
    const double diagonal = (scene.vertices.colwise().maxCoeff() - scene.vertices.colwise().minCoeff()).norm();
    double height_difference = -1;
    if (reproduced.success) height_difference = (reproduced.heights - scene.vertices.col(2)).lpNorm<Eigen::Infinity>();

    scene.weights = result.weights;
    scene.force_densities = force_densities;
    // Fitted segment tuples, derived from the weights like from-weights writes them.
    if (!result.segments.empty() || scene.segments) scene.segments = result.segments;
    nlohmann::json report = {{"command", "fit-weights"},
                             {"message", result.message},
                             {"objective", result.objective},
                             {"relative_objective", result.relative_objective},
                             {"max_relative_residual", result.max_relative_equilibrium_residual},
                             {"constraint_violation", result.constraint_violation},
                             {"min_hodge_star", result.min_hodge_star},
                             {"active_edges", result.num_active_edges},
                             {"pinned_vertices", result.pinned_vertices},
                             {"excluded_vertices", result.excluded_vertices},
                             {"kkt_residual", result.kkt_residual},
                             {"outer_iterations", result.outer_iterations},
                             {"newton_steps", result.newton_steps},
                             {"ceres_iterations", result.inner_iterations},
                             {"seconds", result.seconds},
                             {"num_segments", result.segments.size()},
                             {"max_segment_plane_misfit", result.max_segment_plane_misfit}};
    if (height_difference >= 0) {
      report["reproduced_max_height_difference"] = height_difference;
      report["reproduced_max_height_difference_over_diagonal"] = diagonal > 0 ? height_difference / diagonal : 0.0;
    }
    scene.report = report;
    write_scene(scene, args->output);
    std::cout << "fit-weights: " << num_vertices << " vertices, " << result.edges.rows() << " edges, objective "
              << result.objective << " (relative " << result.relative_objective << "), min Hodge star "
              << result.min_hodge_star << ", " << result.num_active_edges << " edges at the bound, "
              << result.outer_iterations << " updates, " << result.seconds << " s";
    if (height_difference >= 0)
      std::cout << "; the weights' mesh differs from the input by " << height_difference / diagonal
                << " of the diagonal";
    std::cout << "\nwrote " << args->output << "\n";
  });
}

}  // namespace voussoir::cli
