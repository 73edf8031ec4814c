#include "core/power/scene_weights_from_reciprocal.h"

#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "core/edge_rows.h"
#include "core/input_error.h"
#include "core/power/hodge_star.h"
#include "core/scene_triangles.h"

namespace voussoir {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Everything the solve needs, read and checked before it runs.
struct ReciprocalSpec {
  Eigen::MatrixX2d plan;             // #V by 2
  Eigen::MatrixX3i triangles;        // #F by 3
  TriangleEdgeTopology topology;     // of the triangles
  Eigen::VectorXd force_densities;   // r_e on topology.edges
  WeightsFromReciprocalOptions solve;
  ReciprocalSource field = ReciprocalSource::ForceDensities;  // the one read (never Auto)
  double max_angle_degrees = 0;
  int max_angle_edge = -1;
};

Eigen::MatrixX3i primal_triangles(const Scene& scene, const std::string& source) {
  const Eigen::MatrixX3i triangles = scene_triangles(scene, source, "the primal diagram must be a triangulation",
                                                     "triangulate it (added edges get force density 0)");
  if (triangles.rows() == 0) throw InputError(source, "faces", "no triangle", "give the triangulated primal diagram");
  if (triangles.minCoeff() < 0 || triangles.maxCoeff() >= scene.num_vertices())
    throw InputError(source, "faces", "vertex index out of range", "");
  return triangles;
}

// r_e on the scene's edges from its force diagram (read and checked by
// core/scene_io.h: one dual edge per scene edge, indices in range), with the
// worst angle between e* and e in degrees.
Eigen::VectorXd force_densities_from_force_diagram(const Scene& scene, const std::string& source,
                                                   double& worst_angle_degrees, int& worst_angle_edge) {
  const Eigen::MatrixX2d& force_vertices = scene.force_diagram->vertices;
  const Eigen::MatrixX2i& force_edges = scene.force_diagram->edges;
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

// r_e on the scene's edges, from the field the options select.
Eigen::VectorXd scene_edge_force_densities(const Scene& scene, const std::string& source,
                                           const SceneWeightsFromReciprocalOptions& options, ReciprocalSpec& spec) {
  if (spec.field == ReciprocalSource::ForceDensities) {
    if (scene.force_densities.size() != scene.num_edges())
      throw InputError(source, "force_densities",
                       "has " + std::to_string(scene.force_densities.size()) + " values for " +
                           std::to_string(scene.num_edges()) + " edges",
                       "give one force density per edge, or a \"force_diagram\"");
    return scene.force_densities;
  }
  if (!scene.force_diagram)
    throw InputError(source, "force_diagram", "missing", "give \"force_diagram\" or use --reciprocal force_densities");
  Eigen::VectorXd densities =
      force_densities_from_force_diagram(scene, source, spec.max_angle_degrees, spec.max_angle_edge);
  if (spec.max_angle_degrees > options.angle_tolerance_degrees)
    throw InputError(source, "force_diagram.edges[" + std::to_string(spec.max_angle_edge) + "]",
                     "is at " + std::to_string(spec.max_angle_degrees) + " degrees to its primal edge (tolerance " +
                         std::to_string(options.angle_tolerance_degrees) + "): not a reciprocal diagram",
                     "make every dual edge parallel to its primal edge, or raise --angle-tolerance");
  return densities;
}

// The scene's r_e onto the triangles' own edges; every interior triangle edge
// must be a scene edge (and, from a force diagram, have its dual).
Eigen::VectorXd triangle_edge_force_densities(const Scene& scene, const std::string& source,
                                              const ReciprocalSpec& spec, const Eigen::VectorXd& scene_densities) {
  const TriangleEdgeTopology& topology = spec.topology;
  const std::vector<int> scene_edge = edge_rows_in(topology.edges, scene.edges, scene.num_vertices());
  Eigen::VectorXd densities = Eigen::VectorXd::Zero(topology.edges.rows());
  for (Eigen::Index e = 0; e < topology.edges.rows(); ++e) {
    const int row = scene_edge[static_cast<size_t>(e)];
    if (row >= 0) {
      densities(e) = scene_densities(row);
      if (spec.field == ReciprocalSource::ForceDiagram && !topology.is_boundary(e) && scene.force_diagram->edges(row, 0) < 0)
        throw InputError(source, "force_diagram.edges[" + std::to_string(row) + "]",
                         "an interior edge has no dual edge", "give its dual edge (a zero-length one for r = 0)");
    } else if (!topology.is_boundary(e)) {
      throw InputError(source, "edges",
                       "the interior triangle edge (" + std::to_string(topology.edges(e, 0)) + ", " +
                           std::to_string(topology.edges(e, 1)) + ") is not in \"edges\"",
                       "leave out \"edges\" or list every triangle edge");
    }
  }
  return densities;
}

ReciprocalSpec read_reciprocal_spec(const Scene& scene, const std::string& source,
                                    const SceneWeightsFromReciprocalOptions& options) {
  ReciprocalSpec spec;
  spec.triangles = primal_triangles(scene, source);
  spec.field = options.reciprocal != ReciprocalSource::Auto ? options.reciprocal
               : scene.force_diagram                        ? ReciprocalSource::ForceDiagram
                                                            : ReciprocalSource::ForceDensities;
  const Eigen::VectorXd scene_densities = scene_edge_force_densities(scene, source, options, spec);
  try {
    spec.topology = triangle_edge_topology(spec.triangles, scene.num_vertices());
  } catch (const std::invalid_argument& error) {
    throw InputError(source, "faces", error.what(), "give a manifold, consistently counter-clockwise triangulation");
  }
  spec.force_densities = triangle_edge_force_densities(scene, source, spec, scene_densities);

  WeightsFromReciprocalOptions& solve = spec.solve;
  solve.fixed_vertex = options.fixed_vertex;
  solve.fixed_weight = options.fixed_weight;
  solve.fixed_triangle = options.fixed_triangle;
  solve.consistency_tolerance = options.consistency_tolerance;
  if (options.fixed_vertex < 0 || options.fixed_vertex >= scene.num_vertices())
    throw InputError(source, "--fixed-vertex", "is " + std::to_string(options.fixed_vertex) + ", out of range",
                     "give a vertex index from 0 to " + std::to_string(scene.num_vertices() - 1));
  if (options.fixed_triangle < 0 || options.fixed_triangle >= spec.triangles.rows())
    throw InputError(source, "--fixed-triangle", "out of range", "give a face index");
  if (options.circumcenter && !options.circumcenter->allFinite())
    throw InputError(source, "--circumcenter", "is not two finite numbers", "give X Y in plan coordinates");
  if (options.circumcenter) {
    solve.fixed_circumcenter = *options.circumcenter;
  } else if (spec.field == ReciprocalSource::ForceDiagram && options.fixed_triangle < scene.force_diagram->vertices.rows()) {
    // The first #F force-diagram vertices are the faces' duals; (X, Y) = (-y, x) undone.
    const Eigen::RowVector2d dual = scene.force_diagram->vertices.row(options.fixed_triangle);
    solve.fixed_circumcenter << dual.y(), -dual.x();
  }
  spec.plan = scene.vertices.leftCols<2>();
  return spec;
}

// The paper's conjecture: the selected rows without the circumcentre rows
// have a two-dimensional kernel (dense SVD: small diagrams only).
int selected_system_kernel_dimension(const ReciprocalSpec& spec, const WeightsFromReciprocalResult& result) {
  const Eigen::SparseMatrix<double> system =
      selected_hodge_star_system(spec.plan, spec.triangles, spec.topology, result.selected_edges, spec.solve.fixed_vertex);
  const Eigen::MatrixXd dense = Eigen::MatrixXd(system);
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(dense.transpose());
  const Eigen::VectorXd singular = svd.singularValues();
  const double threshold = singular.size() ? 1e-10 * singular(0) : 0.0;
  int rank = 0;
  for (Eigen::Index k = 0; k < singular.size(); ++k) rank += singular(k) > threshold;
  return static_cast<int>(system.cols()) - rank;
}

nlohmann::json report_of(const SceneWeightsFromReciprocalResult& job) {
  const WeightsFromReciprocalResult& result = job.solve;
  nlohmann::json report = {{"command", "weights-from-reciprocal"},
                           {"method", weights_method_name(job.method)},
                           {"message", result.message},
                           {"reciprocal_source", reciprocal_source_name(job.reciprocal_source)},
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
                           {"seconds", job.seconds}};
  report["kernel_dimension"] =
      job.kernel_dimension >= 0 ? nlohmann::json(job.kernel_dimension) : nlohmann::json(nullptr);
  if (job.reciprocal_source == ReciprocalSource::ForceDiagram) {
    report["max_angle_degrees"] = job.max_angle_degrees;
    report["max_angle_edge"] = job.max_angle_edge;
  }
  return report;
}

// The integrate method (core/power/weights_from_force_diagram.h) on the
// scene's faces, edges and force diagram.
SceneWeightsFromReciprocalResult integrate_scene_weights(const Scene& scene, const std::string& source,
                                                         const SceneWeightsFromReciprocalOptions& options) {
  if (!scene.force_diagram)
    throw InputError(source, "force_diagram", "missing (--method integrate reads the force diagram)",
                     "run bestfit first, or use --method hodge-star with force_densities");
  if (options.reciprocal == ReciprocalSource::ForceDensities)
    throw InputError(source, "--reciprocal", "force_densities cannot be integrated (no dual positions)",
                     "use --reciprocal force_diagram or --method hodge-star");
  if (scene.faces.empty()) throw InputError(source, "faces", "no face", "give the form diagram's faces");
  if (options.fixed_vertex < 0 || options.fixed_vertex >= scene.num_vertices())
    throw InputError(source, "--fixed-vertex", "is " + std::to_string(options.fixed_vertex) + ", out of range",
                     "give a vertex index from 0 to " + std::to_string(scene.num_vertices() - 1));
  WeightsFromForceDiagramOptions solve;
  solve.fixed_vertex = options.fixed_vertex;
  solve.fixed_weight = options.fixed_weight;
  SceneWeightsFromReciprocalResult job;
  job.method = WeightsMethod::Integrate;
  job.reciprocal_source = ReciprocalSource::ForceDiagram;
  try {
    job.integrated = weights_from_force_diagram(scene.vertices.leftCols<2>(), scene.faces, scene.edges,
                                                scene.force_diagram->vertices, scene.force_diagram->edges, solve);
  } catch (const InputError& error) {
    throw error.in(source);
  }
  job.solve.consistent = job.integrated.max_vertex_distance <= options.consistency_tolerance;
  job.solve.success = true;
  return job;
}

nlohmann::json integrated_report_of(const SceneWeightsFromReciprocalResult& job) {
  const WeightsFromForceDiagramResult& result = job.integrated;
  return {{"command", "weights-from-reciprocal"},
          {"method", weights_method_name(job.method)},
          {"reciprocal_source", reciprocal_source_name(job.reciprocal_source)},
          {"consistent", job.solve.consistent},
          {"num_equations", result.num_equations},
          {"num_unknowns", result.num_unknowns},
          {"components", result.num_components},
          {"max_vertex_distance", result.max_vertex_distance},
          {"worst_face", result.worst_face},
          {"max_angle_degrees", result.max_angle_degrees},
          {"max_angle_edge", result.worst_edge},
          {"zero_force_edges", result.zero_force_edges},
          {"iterations", result.iterations},
          {"l1_converged", result.l1_converged},
          {"loose_vertices", result.loose_vertices},
          {"split_vertices", result.split_vertices},
          {"split_faces", result.split_faces},
          {"max_split_distance", result.max_split_distance},
          {"unconstrained_faces", result.unconstrained_faces},
          {"diagram_size", result.diagram_size},
          {"solver_seconds", result.seconds},
          {"seconds", job.seconds}};
}

}  // namespace

const char* weights_method_name(WeightsMethod method) {
  static const char* const names[] = {"auto", "hodge-star", "integrate"};  // enum order
  return names[static_cast<int>(method)];
}

bool has_bestfit_force_diagram(const Scene& scene) {
  return scene.force_diagram && scene.force_diagram->edges.rows() == scene.num_edges() &&
         scene.extra.contains("bestfit") && scene.extra["bestfit"].is_object();
}

const char* reciprocal_source_name(ReciprocalSource source) {
  static const char* const names[] = {"auto", "force_diagram", "force_densities"};  // enum order
  return names[static_cast<int>(source)];
}

SceneWeightsFromReciprocalResult solve_scene_weights_from_reciprocal(Scene& scene, const std::string& source,
                                                                     const SceneWeightsFromReciprocalOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const bool integrate = options.method == WeightsMethod::Integrate ||
                         (options.method == WeightsMethod::Auto && has_bestfit_force_diagram(scene));
  if (integrate) {
    SceneWeightsFromReciprocalResult job = integrate_scene_weights(scene, source, options);
    scene.weights = job.integrated.weights;
    job.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    scene.report = integrated_report_of(job);
    return job;
  }
  const ReciprocalSpec spec = read_reciprocal_spec(scene, source, options);
  SceneWeightsFromReciprocalResult job;
  job.reciprocal_source = spec.field;
  job.max_angle_degrees = spec.max_angle_degrees;
  job.max_angle_edge = spec.max_angle_edge;
  try {
    job.solve = weights_from_reciprocal(spec.plan, spec.triangles, spec.force_densities, spec.solve);
  } catch (const InputError& error) {
    throw error.in(source);
  }
  if (scene.num_vertices() <= options.kernel_check_max_vertices)
    job.kernel_dimension = selected_system_kernel_dimension(spec, job.solve);
  if (!job.solve.success)
    throw NumericalFailure(source + ": " + job.solve.message +
                           (job.kernel_dimension >= 0 ? " (kernel dimension of the selected star rows: " +
                                                            std::to_string(job.kernel_dimension) + ", expected 2)"
                                                      : std::string()));
  scene.weights = job.solve.weights;
  job.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  scene.report = report_of(job);
  return job;
}

}  // namespace voussoir
