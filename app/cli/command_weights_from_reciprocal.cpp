// voussoir weights-from-reciprocal IN.json -o OUT.json: power weights whose
// power diagram is a given reciprocal diagram (Liu et al. 2013 Sec. 3.4,
// "Computing power weights from a reciprocal diagram"; core/power/weights_from_reciprocal.h).
//
// The reciprocal diagram is read either as per-edge force densities r_e
// ("force_densities", aligned with the scene's edges) or as a "force_diagram"
// field (vertices + one dual edge per scene edge), from which r_e = |e*| / |e|
// with a sign: the force diagram is the power diagram rotated by +90 degrees,
// so a compression edge e* = f[left] - f[right] points against e = p_j - p_i.
// The angle between e* and e is checked (they must be parallel).

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <unordered_map>

#include "app/cli/commands.h"
#include "app/cli/option_checks.h"
#include "core/input_error.h"
#include "core/power/hodge_star.h"
#include "core/power/weights_from_reciprocal.h"
#include "core/scene_io.h"

namespace voussoir::cli {
namespace {

constexpr double kPi = 3.14159265358979323846;

// r_e from the scene's force diagram (read and checked by core/scene_io.h:
// one dual edge per scene edge, indices in range); worst angle in degrees.
Eigen::VectorXd force_densities_from_force_diagram(const Scene& scene, const std::string& source,
                                                   double& worst_angle_degrees, int& worst_angle_edge,
                                                   Eigen::MatrixX2d& force_vertices, Eigen::MatrixX2i& force_edges) {
  force_vertices = scene.force_diagram->vertices;
  force_edges = scene.force_diagram->edges;
  Eigen::VectorXd force_densities = Eigen::VectorXd::Zero(scene.num_edges());
  worst_angle_degrees = 0;
  worst_angle_edge = -1;
  for (int e = 0; e < scene.num_edges(); ++e) {
    const int a = force_edges(e, 0), b = force_edges(e, 1);
    if (a < 0) continue;  // no dual (boundary edge): r_e is not used
    const Eigen::Vector2d dual = (force_vertices.row(b) - force_vertices.row(a)).transpose();
    const Eigen::Vector2d primal = (scene.vertices.row(scene.edges(e, 1)) - scene.vertices.row(scene.edges(e, 0)))
                                       .head<2>()
                                       .transpose();
    const double primal_length = primal.norm(), dual_length = dual.norm();
    if (!(primal_length > 0)) throw InputError(source, "edges[" + std::to_string(e) + "]", "has zero length", "");
    if (dual_length == 0) continue;  // r_e = 0
    // Deviation from parallel (either direction), in [0, 90] degrees.
    const double cross = primal.x() * dual.y() - primal.y() * dual.x();
    const double angle = std::atan2(std::abs(cross), std::abs(primal.dot(dual))) * 180 / kPi;
    if (angle > worst_angle_degrees) worst_angle_degrees = angle, worst_angle_edge = e;
    // Compression (a positive Hodge star) when the dual points against the edge.
    force_densities(e) = (primal.dot(dual) <= 0 ? 1.0 : -1.0) * dual_length / primal_length;
  }
  return force_densities;
}

}  // namespace

void add_weights_from_reciprocal_command(CLI::App& app) {
  struct Arguments {
    std::string input, output, source = "auto";
    int fixed_vertex = 0, fixed_triangle = 0;
    double fixed_weight = 0;
    std::vector<double> circumcenter;
    double angle_tolerance_degrees = 1e-4;
    double consistency_tolerance = 1e-8;
    int kernel_check_max_vertices = 600;
  };
  auto args = std::make_shared<Arguments>();
  CLI::App* command = app.add_subcommand(
      "weights-from-reciprocal",
      "Power weights that reproduce a given reciprocal (force) diagram on a triangulated, convex, hole-free primal "
      "diagram (Liu et al. 2013 Sec. 3.4): the closure rule keeps N_e - N_b - 2 N_i Hodge-star equations, one "
      "weight and one weighted circumcentre are fixed, and the square system is solved by sparse QR. The reciprocal "
      "diagram is \"force_densities\" (r_e per edge) or \"force_diagram\" (r_e = |e*| / |e|, checked parallel). "
      "Writes weights and report.rank, kernel_dimension, solve_residual, max_edge_residual, closure_residual, "
      "seconds. See docs/power-diagrams.md.");
  command->add_option("input", args->input, "Scene with vertices, triangle faces and force_densities or force_diagram")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("-o,--output", args->output, "Output scene file (written atomically)")->required();
  command->add_option("--reciprocal", args->source,
                      "Where the reciprocal diagram is read: auto (force_diagram if present, else force_densities), "
                      "force_diagram, force_densities")
      ->check(CLI::IsMember({"auto", "force_diagram", "force_densities"}))
      ->capture_default_str();
  command->add_option("--fixed-vertex", args->fixed_vertex, "Vertex whose weight is fixed")->capture_default_str();
  command->add_option("--fixed-weight", args->fixed_weight, "Its weight")->check(FiniteNumber)->capture_default_str();
  command->add_option("--fixed-triangle", args->fixed_triangle, "Face whose weighted circumcentre is pinned")
      ->capture_default_str();
  command->add_option("--circumcenter", args->circumcenter,
                      "X Y: where that circumcentre goes, in plan (power-diagram) coordinates. Default: where the "
                      "force diagram puts it (rotated back by -90 degrees), or the ordinary circumcentre")
      ->expected(2);
  command->add_option("--angle-tolerance", args->angle_tolerance_degrees,
                      "Largest accepted angle (degrees) between a force-diagram edge and its primal edge")->check(FinitePositive)
      ->capture_default_str();
  command->add_option("--consistency-tolerance", args->consistency_tolerance,
                      "max |star_e - r_e| / max |r| below which the input counts as reciprocal")->check(FinitePositive)
      ->capture_default_str();
  command->add_option("--kernel-check-max-vertices", args->kernel_check_max_vertices,
                      "Compute the kernel dimension of the selected system by a dense SVD up to this many vertices")
      ->capture_default_str();

  command->callback([args] {
    const auto start = std::chrono::steady_clock::now();
    const std::string& source = args->input;
    Scene scene = read_scene(source);
    const int num_vertices = scene.num_vertices();
    Eigen::MatrixX3i triangles(static_cast<Eigen::Index>(scene.faces.size()), 3);
    for (size_t f = 0; f < scene.faces.size(); ++f) {
      if (scene.faces[f].size() != 3)
        throw InputError(source, "faces[" + std::to_string(f) + "]",
                         "has " + std::to_string(scene.faces[f].size()) + " vertices; the primal diagram must be a "
                         "triangulation", "triangulate it (added edges get force density 0)");
      for (int c = 0; c < 3; ++c) triangles(static_cast<Eigen::Index>(f), c) = scene.faces[f][c];
    }
    if (triangles.rows() == 0) throw InputError(source, "faces", "no triangle", "give the triangulated primal diagram");
    if (triangles.minCoeff() < 0 || triangles.maxCoeff() >= num_vertices)
      throw InputError(source, "faces", "vertex index out of range", "");
    const std::string field =
        args->source != "auto" ? args->source
                               : (scene.force_diagram ? "force_diagram" : "force_densities");

    // r_e on the scene's edges.
    Eigen::VectorXd scene_force_densities;
    double worst_angle = 0;
    int worst_angle_edge = -1;
    Eigen::MatrixX2d force_vertices;
    Eigen::MatrixX2i force_edges;
    if (field == "force_diagram") {
      if (!scene.force_diagram)
        throw InputError(source, "force_diagram", "missing", "give \"force_diagram\" or use --reciprocal force_densities");
      scene_force_densities =
          force_densities_from_force_diagram(scene, source, worst_angle, worst_angle_edge, force_vertices, force_edges);
      if (worst_angle > args->angle_tolerance_degrees)
        throw InputError(source, "force_diagram.edges[" + std::to_string(worst_angle_edge) + "]",
                         "is at " + std::to_string(worst_angle) + " degrees to its primal edge (tolerance " +
                             std::to_string(args->angle_tolerance_degrees) + "): not a reciprocal diagram",
                         "make every dual edge parallel to its primal edge, or raise --angle-tolerance");
    } else {
      if (scene.force_densities.size() != scene.num_edges())
        throw InputError(source, "force_densities",
                         "has " + std::to_string(scene.force_densities.size()) + " values for " +
                             std::to_string(scene.num_edges()) + " edges",
                         "give one force density per edge, or a \"force_diagram\"");
      scene_force_densities = scene.force_densities;
    }

    // Onto triangle_edge_topology(F).edges.
    TriangleEdgeTopology topology;
    try {
      topology = triangle_edge_topology(triangles, num_vertices);
    } catch (const std::invalid_argument& error) {
      throw InputError(source, "faces", error.what(), "give a manifold, consistently counter-clockwise triangulation");
    }
    std::unordered_map<long long, int> scene_edge;
    for (int e = 0; e < scene.num_edges(); ++e) {
      const int i = std::min(scene.edges(e, 0), scene.edges(e, 1)), j = std::max(scene.edges(e, 0), scene.edges(e, 1));
      scene_edge[static_cast<long long>(i) * num_vertices + j] = e;
    }
    Eigen::VectorXd force_densities = Eigen::VectorXd::Zero(topology.edges.rows());
    for (Eigen::Index e = 0; e < topology.edges.rows(); ++e) {
      const auto it = scene_edge.find(static_cast<long long>(topology.edges(e, 0)) * num_vertices + topology.edges(e, 1));
      if (it != scene_edge.end()) {
        force_densities(e) = scene_force_densities(it->second);
        if (field == "force_diagram" && !topology.is_boundary(e) && force_edges(it->second, 0) < 0)
          throw InputError(source, "force_diagram.edges[" + std::to_string(it->second) + "]",
                           "an interior edge has no dual edge", "give its dual edge (a zero-length one for r = 0)");
      } else if (!topology.is_boundary(e)) {
        throw InputError(source, "edges",
                         "the interior triangle edge (" + std::to_string(topology.edges(e, 0)) + ", " +
                             std::to_string(topology.edges(e, 1)) + ") is not in \"edges\"",
                         "leave out \"edges\" or list every triangle edge");
      }
    }

    WeightsFromReciprocalOptions options;
    options.fixed_vertex = args->fixed_vertex;
    options.fixed_weight = args->fixed_weight;
    options.fixed_triangle = args->fixed_triangle;
    options.consistency_tolerance = args->consistency_tolerance;
    if (args->fixed_triangle < 0 || args->fixed_triangle >= triangles.rows())
      throw InputError(source, "--fixed-triangle", "out of range", "give a face index");
    if (args->circumcenter.size() == 2) {
      options.fixed_circumcenter << args->circumcenter[0], args->circumcenter[1];
    } else if (field == "force_diagram" && args->fixed_triangle < force_vertices.rows()) {
      // The first #F force-diagram vertices are the faces' duals; (X, Y) = (-y, x) undone.
      const Eigen::RowVector2d dual = force_vertices.row(args->fixed_triangle);
      options.fixed_circumcenter << dual.y(), -dual.x();
    }
    const Eigen::MatrixX2d plan = scene.vertices.leftCols<2>();
    WeightsFromReciprocalResult result;
    try {
      result = weights_from_reciprocal(plan, triangles, force_densities, options);
    } catch (const InputError& error) {
      throw InputError(source, error.element(), error.what(), "");
    }
    // The paper's conjecture, checked when small: the selected rows without the
    // circumcentre rows have a two-dimensional kernel.
    int kernel_dimension = -1;
    if (num_vertices <= args->kernel_check_max_vertices) {
      const Eigen::SparseMatrix<double> system =
          selected_hodge_star_system(plan, triangles, topology, result.selected_edges, options.fixed_vertex);
      const Eigen::MatrixXd dense = Eigen::MatrixXd(system);
      Eigen::JacobiSVD<Eigen::MatrixXd> svd(dense.transpose());
      const Eigen::VectorXd singular = svd.singularValues();
      const double threshold = singular.size() ? 1e-10 * singular(0) : 0.0;
      int rank = 0;
      for (Eigen::Index k = 0; k < singular.size(); ++k) rank += singular(k) > threshold;
      kernel_dimension = static_cast<int>(system.cols()) - rank;
    }

    if (!result.success)
      throw NumericalFailure(source + ": " + result.message +
                             (kernel_dimension >= 0 ? " (kernel dimension of the selected star rows: " +
                                                          std::to_string(kernel_dimension) + ", expected 2)"
                                                    : std::string()));

    scene.weights = result.weights;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    nlohmann::json report = {{"command", "weights-from-reciprocal"},
                             {"message", result.message},
                             {"reciprocal_source", field},
                             {"consistent", result.consistent},
                             {"num_equations", result.num_equations},
                             {"num_unknowns", result.num_unknowns},
                             {"rank", result.rank},
                             {"closure_rule_rank", result.selected_rank},
                             {"used_all_interior_edges", result.used_all_interior_edges},
                             {"solve_residual", result.solve_residual},
                             {"max_edge_residual", result.max_edge_residual},
                             {"worst_edge", result.worst_edge},
                             {"closure_residual", result.max_closure_residual},
                             {"solver_seconds", result.seconds},
                             {"seconds", seconds}};
    report["kernel_dimension"] = kernel_dimension >= 0 ? nlohmann::json(kernel_dimension) : nlohmann::json(nullptr);
    if (field == "force_diagram") {
      report["max_angle_degrees"] = worst_angle;
      report["max_angle_edge"] = worst_angle_edge;
    }
    scene.report = report;
    write_scene(scene, args->output);
    std::cout << "weights-from-reciprocal: " << num_vertices << " vertices, " << result.num_equations
              << " equations, rank " << result.rank << " of " << result.num_unknowns << ", kernel dimension "
              << (kernel_dimension >= 0 ? std::to_string(kernel_dimension) : std::string("not checked"))
              << ", max edge residual " << result.max_edge_residual << ", closure residual "
              << result.max_closure_residual;
    if (field == "force_diagram") std::cout << ", max angle " << worst_angle << " deg";
    std::cout << ", " << seconds << " s" << (result.consistent ? "" : " (NOT a reciprocal diagram within tolerance)")
              << "\nwrote " << args->output << "\n";
  });
}

}  // namespace voussoir::cli
