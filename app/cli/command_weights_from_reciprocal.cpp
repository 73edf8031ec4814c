// voussoir weights-from-reciprocal IN.json -o OUT.json: power weights whose
// power diagram is a given reciprocal diagram (Liu et al. 2013 Sec. 3.4,
// "Computing power weights from a reciprocal diagram";
// core/power/scene_weights_from_reciprocal.h).

#include <iostream>
#include <memory>

#include "app/cli/commands.h"
#include "app/cli/option_checks.h"
#include "core/power/scene_weights_from_reciprocal.h"
#include "core/scene_io.h"

namespace voussoir::cli {
namespace {

void print_hodge_star(const Scene& scene, const SceneWeightsFromReciprocalResult& job) {
  const WeightsFromReciprocalResult& result = job.solve;
  std::cout << "weights-from-reciprocal: " << scene.num_vertices() << " vertices, " << result.num_equations
            << " equations, rank " << result.rank << " of " << result.num_unknowns << ", kernel dimension "
            << (job.kernel_dimension >= 0 ? std::to_string(job.kernel_dimension) : std::string("not checked"))
            << ", max edge residual " << result.max_edge_residual << ", closure residual "
            << result.max_closure_residual;
  if (job.reciprocal_source == ReciprocalSource::ForceDiagram) std::cout << ", max angle " << job.max_angle_degrees << " deg";
  std::cout << ", " << job.seconds << " s" << (result.consistent ? "" : " (NOT a reciprocal diagram within tolerance)")
            << "\n";
}

void print_integrated(const Scene& scene, const SceneWeightsFromReciprocalResult& job) {
  const WeightsFromForceDiagramResult& result = job.integrated;
  std::cout << "weights-from-reciprocal: integrated the force diagram over " << scene.num_vertices() << " vertices ("
            << result.num_equations << " edge equations, " << result.num_components
            << " components): power diagram vs force diagram, max vertex distance " << result.max_vertex_distance
            << " of the diagram size, max angle " << result.max_angle_degrees << " deg (" << result.zero_force_edges
            << " zero-force edges left out); " << result.split_faces << " faces at " << result.split_vertices
            << " vertices off their plane by up to " << result.max_split_distance << " (supports, seams), "
            << result.unconstrained_faces << " faces without a dual edge, " << job.seconds << " s"
            << (job.solve.consistent ? "" : " (the power diagram is NOT the force diagram within tolerance)") << "\n";
}

}  // namespace

void add_weights_from_reciprocal_command(CLI::App& app) {
  struct Arguments {
    std::string input, output, source = "auto", method = "auto";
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
      "seconds. On a best-fit scene (a \"bestfit\" block and its force_diagram: polygons, holes, supports in the "
      "plan) it integrates the stress potential along the edges instead (--method integrate) and reports the power "
      "diagram's disagreement with the force diagram. See docs/power-diagrams.md.");
  command->add_option("input", args->input, "Scene with vertices, triangle faces and force_densities or force_diagram")
      ->required()
      ->check(InputFile);
  command->add_option("-o,--output", args->output, "Output scene file (written atomically)")->required();
  command->add_option("--reciprocal", args->source,
                      "Where the reciprocal diagram is read: auto (force_diagram if present, else force_densities), "
                      "force_diagram, force_densities")
      ->check(CLI::IsMember({"auto", "force_diagram", "force_densities"}))
      ->capture_default_str();
  command->add_option("--method", args->method,
                      "auto (integrate on a best-fit scene, else hodge-star), hodge-star (Liu Sec. 3.4's square "
                      "system on a triangulated convex disk), integrate (the stress potential along the edges, from "
                      "the force_diagram)")
      ->check(CLI::IsMember({"auto", "hodge-star", "integrate"}))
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
    Scene scene = read_scene(args->input);
    SceneWeightsFromReciprocalOptions options;
    options.reciprocal = args->source == "force_diagram"     ? ReciprocalSource::ForceDiagram
                         : args->source == "force_densities" ? ReciprocalSource::ForceDensities
                                                             : ReciprocalSource::Auto;
    options.method = args->method == "hodge-star"  ? WeightsMethod::HodgeStar
                     : args->method == "integrate" ? WeightsMethod::Integrate
                                                   : WeightsMethod::Auto;
    options.fixed_vertex = args->fixed_vertex;
    options.fixed_weight = args->fixed_weight;
    options.fixed_triangle = args->fixed_triangle;
    if (args->circumcenter.size() == 2) options.circumcenter = Eigen::Vector2d(args->circumcenter[0], args->circumcenter[1]);
    options.angle_tolerance_degrees = args->angle_tolerance_degrees;
    options.consistency_tolerance = args->consistency_tolerance;
    options.kernel_check_max_vertices = args->kernel_check_max_vertices;
    const SceneWeightsFromReciprocalResult job = solve_scene_weights_from_reciprocal(scene, args->input, options);
    write_scene(scene, args->output);
    if (job.method == WeightsMethod::Integrate) print_integrated(scene, job);
    else print_hodge_star(scene, job);
    std::cout << "wrote " << args->output << "\n";
  });
}

}  // namespace voussoir::cli
