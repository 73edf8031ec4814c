#include "core/fields/form_diagram_field.h"

#include <chrono>

#include "core/parallel_jobs.h"

namespace voussoir {

FormDiagramField compute_form_diagram_field(const PlanDomain& domain, const HeightTarget& target,
                                            const PlanMeshConstraints& constraints, const FormDiagramFieldOptions& options,
                                            const std::function<void(const FormDiagramField&)>& beside_solve) {
  const auto start = std::chrono::steady_clock::now();
  FormDiagramField result;
  PlanMeshResult meshed = plan_mesh_of_domain(domain, constraints, options.mesh);
  result.mesh = std::move(meshed.mesh);
  result.chains = std::move(meshed.chains);
  result.boundary_loops = std::move(meshed.boundary_loops);
  result.supported = std::move(meshed.supported);
  const auto meshed_at = std::chrono::steady_clock::now();
  result.edges = mesh_edges(result.mesh.triangles, result.mesh.vertices.rows());
  const auto edges_at = std::chrono::steady_clock::now();

  ForceFlowOptions heuristics = options.heuristics;
  heuristics.symmetry = options.field.symmetry;
  if (heuristics.source == ForceFlowOptions().source) heuristics.source = constraints.source;
  // The solve's ordering and symbolic analysis need only the hard triangles:
  // made on the second core while the curvature is computed (it keeps both
  // busy, but is shorter than the serial analysis after it).
  NRosyPatternPtr pattern;
  auto analyse = [&](const FieldConstraints& hard) {
    try {
      pattern = analyse_nrosy_pattern(result.mesh, result.edges, hard.hard_triangles, options.field);
    } catch (...) {
      pattern = nullptr;  // the solve analyses its system itself
    }
  };
  ForceFlowConstraints flow =
      force_flow_constraints(result.mesh, result.edges, result.chains, target, heuristics, analyse);
  result.constraints = std::move(flow.constraints);
  result.detected_features = std::move(flow.detected_features);
  const auto constrained_at = std::chrono::steady_clock::now();

  if (beside_solve) {
    // The solve as the first job, so that its error is the one thrown (on
    // most meshes Eigen's LDLT on one core; CHOLMOD above supernodal_above).
    const double cost = static_cast<double>(result.mesh.triangles.rows());
    DirectionField field;
    run_parallel_jobs({[&] {
                         field = solve_nrosy_field(result.mesh, result.edges, result.constraints, options.field,
                                                   pattern.get());
                       },
                       [&] { beside_solve(result); }},
                      {cost, cost});
    result.field = std::move(field);
  } else {
    result.field = solve_nrosy_field(result.mesh, result.edges, result.constraints, options.field, pattern.get());
  }
  const auto end = std::chrono::steady_clock::now();

  FormDiagramField::Report& r = result.report;
  r.vertices = static_cast<int>(result.mesh.vertices.rows());
  r.triangles = static_cast<int>(result.mesh.triangles.rows());
  r.chains = static_cast<int>(result.chains.size());
  r.hard = result.field.hard;
  r.soft = result.field.soft;
  r.open_edge_triangles = flow.open_edge_triangles;
  r.feature_triangles = flow.feature_triangles;
  r.corners_left_free = flow.corners_left_free;
  r.supported_edge_triangles = flow.supported_edge_triangles;
  r.anticlastic_parts = flow.anticlastic_parts;
  r.anticlastic_parts_left_free = flow.anticlastic_parts_left_free;
  r.singularities = static_cast<int>(result.field.singularities.size());
  for (const auto& s : result.field.singularities) r.index_sum_numerator += s.index_numerator;
  r.energy = result.field.energy;
  r.mesh_seconds = std::chrono::duration<double>(meshed_at - start).count();
  r.mesh_passes = meshed.passes;
  r.edges_seconds = std::chrono::duration<double>(edges_at - meshed_at).count();
  r.curvature_seconds = flow.curvature.seconds;
  r.constraint_seconds = std::chrono::duration<double>(constrained_at - meshed_at).count();
  r.field_seconds = std::chrono::duration<double>(end - constrained_at).count();
  r.seconds = std::chrono::duration<double>(end - start).count();
  return result;
}

DirectionFieldSamples direction_field_samples(const PlanTriangleMesh& mesh, const DirectionField& field) {
  DirectionFieldSamples samples;
  samples.symmetry = field.symmetry;
  const Eigen::Index T = mesh.triangles.rows();
  samples.points.resize(T, 2);
  for (Eigen::Index t = 0; t < T; ++t)
    samples.points.row(t) = (mesh.vertices.row(mesh.triangles(t, 0)) + mesh.vertices.row(mesh.triangles(t, 1)) +
                             mesh.vertices.row(mesh.triangles(t, 2))) / 3;
  samples.angles = field.angles;
  for (const auto& s : field.singularities) {
    DirectionFieldSamples::Singularity singularity;
    singularity.point = s.position;
    singularity.index_numerator = s.index_numerator;
    samples.singularities.push_back(singularity);
  }
  return samples;
}

}  // namespace voussoir
