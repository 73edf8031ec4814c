// `voussoir weights-from-reciprocal` end to end (Liu et al. 2013 Sec. 3.4):
// from-weights -> strip the weights -> weights-from-reciprocal -> from-weights
// reproduces the faces and every z (within 1e-8 of the bounding-box
// diagonal), from the force diagram and from the force densities; the
// example file; and bad input (holes, concave boundary, a force diagram that
// is not parallel) exits with code 2 naming the element, without output.
// On a best-fit scene (issue 13's "Done when" sequence: bestfit, blocks,
// export, render) the weights are integrated from the fitted force diagram
// and the power diagram drawn beside the blocks is that diagram to the fit's
// tolerance.

#include <gtest/gtest.h>

#include <fstream>

#include "app/viewer/scene_geometry.h"
#include "app/viewer/view_builder.h"
#include "core/scene_io.h"
#include "tests/support/run_voussoir.h"
#include "tests/support/temp_folder.h"

namespace voussoir {
namespace {

using test_support::CommandRun;
CommandRun run(const std::string& arguments) { return test_support::run_voussoir(arguments); }

std::string temp_path(const std::string& name) { return voussoir::test_support::test_path(name); }
std::string example(const std::string& name) { return std::string(VOUSSOIR_SOURCE_DIR) + "/examples/power/" + name; }
std::string bestfit_example(const std::string& name) {
  return std::string(VOUSSOIR_SOURCE_DIR) + "/examples/bestfit/" + name;
}
bool exists(const std::string& path) { return std::ifstream(path).good(); }

double diagonal(const Scene& scene) {
  return (scene.vertices.colwise().maxCoeff() - scene.vertices.colwise().minCoeff()).norm();
}

// from-weights on `input`, then the same without weights (the reciprocal input).
std::string make_reciprocal_input(const std::string& input, const std::string& name, Scene& mesh) {
  const std::string mesh_path = temp_path(name + "_mesh.json");
  const CommandRun made = run("from-weights " + input + " -o " + mesh_path);
  EXPECT_EQ(made.exit_code, 0) << made.output;
  mesh = read_scene(mesh_path);
  Scene stripped = mesh;
  stripped.weights.resize(0);
  stripped.report = nlohmann::json::object();
  const std::string path = temp_path(name + "_reciprocal.json");
  write_scene(stripped, path);
  return path;
}

void expect_round_trip(const Scene& mesh, const std::string& reciprocal_input, const std::string& options,
                       const std::string& name) {
  const std::string weights_path = temp_path(name + "_weights.json");
  const std::string again_path = temp_path(name + "_again.json");
  std::remove(weights_path.c_str());
  const CommandRun solved = run("weights-from-reciprocal " + reciprocal_input + " " + options + " -o " + weights_path);
  ASSERT_EQ(solved.exit_code, 0) << solved.output;
  const Scene weighted = read_scene(weights_path);
  ASSERT_EQ(weighted.weights.size(), mesh.num_vertices());
  EXPECT_TRUE(weighted.report["consistent"].get<bool>());
  EXPECT_EQ(weighted.report["rank"].get<int>(), weighted.report["num_unknowns"].get<int>());
  EXPECT_LE(weighted.report["max_edge_residual"].get<double>(), 1e-10);
  EXPECT_LE(weighted.report["closure_residual"].get<double>(), 1e-10);
  EXPECT_LE(weighted.report["solve_residual"].get<double>(), 1e-10);
  EXPECT_GE(weighted.report["seconds"].get<double>(), 0.0);
  EXPECT_FALSE(weighted.report["kernel_dimension"].is_null());
  const CommandRun again = run("from-weights " + weights_path + " -o " + again_path);
  ASSERT_EQ(again.exit_code, 0) << again.output;
  const Scene reproduced = read_scene(again_path);
  EXPECT_EQ(reproduced.faces, mesh.faces);
  ASSERT_EQ(reproduced.num_vertices(), mesh.num_vertices());
  EXPECT_LE((reproduced.vertices.col(2) - mesh.vertices.col(2)).lpNorm<Eigen::Infinity>(), 1e-8 * diagonal(mesh));
}

TEST(CliWeightsFromReciprocal, RoundTripFromForceDiagramAndForceDensities) {
  Scene mesh;
  const std::string input = make_reciprocal_input(example("convex_vault.json"), "convex", mesh);
  ASSERT_TRUE(mesh.force_diagram.has_value());
  expect_round_trip(mesh, input, "", "convex_diagram");
  expect_round_trip(mesh, input, "--reciprocal force_densities", "convex_densities");
  // Another gauge (fixed vertex, weight, triangle and circumcentre) gives the same mesh.
  expect_round_trip(mesh, input, "--fixed-vertex 7 --fixed-weight 0.3 --fixed-triangle 11 --circumcenter 0.4 0.6",
                    "convex_gauge");
}

TEST(CliWeightsFromReciprocal, ExampleFileReproducesConvexVault) {
  const Scene example_scene = read_scene(example("reciprocal_input.json"));
  EXPECT_EQ(example_scene.weights.size(), 0);
  Scene mesh;
  make_reciprocal_input(example("convex_vault.json"), "example", mesh);
  expect_round_trip(mesh, example("reciprocal_input.json"), "", "example");
}

TEST(CliWeightsFromReciprocal, RejectsHolesConcaveBoundaryAndNonParallelDiagrams) {
  Scene mesh;
  const std::string output = temp_path("rejected.json");
  for (const char* name : {"vault_supported_hole.json", "vault_unsupported_concave_segment.json"}) {
    const std::string input = make_reciprocal_input(example(name), name, mesh);
    std::remove(output.c_str());
    const CommandRun rejected = run("weights-from-reciprocal " + input + " -o " + output);
    EXPECT_EQ(rejected.exit_code, 2) << name << ": " << rejected.output;
    EXPECT_NE(rejected.output.find(input), std::string::npos) << rejected.output;
    EXPECT_TRUE(rejected.output.find("hole") != std::string::npos ||
                rejected.output.find("concave") != std::string::npos ||
                rejected.output.find("disk") != std::string::npos)
        << rejected.output;
    EXPECT_FALSE(exists(output));
  }
  // Turn one dual edge away from parallel: moving a face's dual vertex
  // breaks the parallelism of its three dual edges.
  const std::string input = make_reciprocal_input(example("convex_vault.json"), "skewed", mesh);
  Scene skewed = read_scene(input);
  const int face = 100;
  skewed.force_diagram->vertices(face, 0) += 1e-3;
  const std::string skewed_path = temp_path("skewed_input.json");
  write_scene(skewed, skewed_path);
  std::remove(output.c_str());
  const CommandRun rejected = run("weights-from-reciprocal " + skewed_path + " -o " + output);
  EXPECT_EQ(rejected.exit_code, 2) << rejected.output;
  EXPECT_NE(rejected.output.find("force_diagram.edges["), std::string::npos) << rejected.output;
  EXPECT_NE(rejected.output.find("degrees"), std::string::npos) << rejected.output;
  EXPECT_FALSE(exists(output));
  // Inconsistent force densities: solved, but reported as not reciprocal.
  Scene perturbed = read_scene(input);
  perturbed.force_diagram.reset();
  for (Eigen::Index e = 0; e < perturbed.force_densities.size(); e += 7) perturbed.force_densities(e) *= 1.1;
  const std::string perturbed_path = temp_path("perturbed_input.json");
  write_scene(perturbed, perturbed_path);
  const CommandRun inconsistent = run("weights-from-reciprocal " + perturbed_path + " -o " + output);
  ASSERT_EQ(inconsistent.exit_code, 0) << inconsistent.output;
  const Scene reported = read_scene(output);
  EXPECT_FALSE(reported.report["consistent"].get<bool>());
  EXPECT_GT(reported.report["max_edge_residual"].get<double>(), 1e-4);
}

// The form view's power diagram: its number of edges and the view's title.
const viewer::CurveNetwork* power_network(const std::vector<viewer::ViewContents>& views) {
  for (const viewer::CurveNetwork& network : views[viewer::kFormView].networks)
    if (network.name == "power diagram") return &network;
  return nullptr;
}

TEST(CliWeightsFromReciprocal, BestFitTeaserDoneWhenSequenceDrawsItsPowerDiagram) {
  const std::string fitted = temp_path("t.json"), blocks = temp_path("b.json"), glb = temp_path("b.glb"),
                    png = temp_path("b.png"), weighted = temp_path("w.json");
  for (const std::string& arguments :
       {"bestfit " + bestfit_example("teaser.json") + " -o " + fitted, "blocks " + fitted + " -o " + blocks,
        "export " + blocks + " -o " + glb, "render " + blocks + " -o " + png + " --size 480x135"}) {
    const CommandRun step = run(arguments);
    ASSERT_EQ(step.exit_code, 0) << arguments << ": " << step.output;
  }
  EXPECT_TRUE(exists(glb));
  EXPECT_TRUE(exists(png));
  const Scene scene = read_scene(blocks);
  ASSERT_TRUE(scene.blocks.has_value());
  ASSERT_TRUE(scene.force_diagram.has_value());
  EXPECT_EQ(scene.weights.size(), 0);  // best-fit writes no weights: the viewer integrates them

  // The viewer's (and render's) form pane: the power diagram from the force diagram.
  const viewer::SceneGeometry geometry = viewer::build_scene_geometry(scene, blocks);
  EXPECT_TRUE(geometry.power_from_force_diagram);
  const double fit_tolerance = 1.7e-4;  // 0.01 degree, the least-squares reciprocal's tolerance, in radians
  EXPECT_LE(geometry.power_disagreement, fit_tolerance);
  const std::vector<viewer::ViewContents> views = viewer::build_views(geometry, viewer::DisplayOptions{});
  const viewer::CurveNetwork* power = power_network(views);
  ASSERT_NE(power, nullptr);
  // Every edge of Gamma between two faces (supported edges have no dual, open edges one face).
  int dual_edges_between_faces = 0;
  for (int e = 0; e < scene.num_edges(); ++e)
    dual_edges_between_faces += scene.force_diagram->edges(e, 0) >= 0 &&
                                scene.force_diagram->edges(e, 0) < static_cast<int>(scene.faces.size()) &&
                                scene.force_diagram->edges(e, 1) < static_cast<int>(scene.faces.size());
  EXPECT_EQ(static_cast<int>(power->edges.size()), dual_edges_between_faces);
  EXPECT_NE(views[viewer::kFormView].title.find("power diagram"), std::string::npos);
  EXPECT_NE(views[viewer::kFormView].title.find("onto the plan"), std::string::npos);
  // Drawn over the plan: one similarity of the integrated diagram (scale and shift) in the plan's box.
  const Eigen::RowVector2d plan_lo = scene.vertices.leftCols(2).colwise().minCoeff();
  const Eigen::RowVector2d plan_hi = scene.vertices.leftCols(2).colwise().maxCoeff();
  const double slack = 1e-5 * (plan_hi - plan_lo).norm();
  ASSERT_EQ(static_cast<Eigen::Index>(power->nodes.size()), geometry.power_vertices.rows());
  ASSERT_TRUE(geometry.power_vertices.row(0).allFinite());
  std::vector<double> scales;  // |drawn_i - drawn_0| / |integrated_i - integrated_0|
  for (size_t i = 0; i < power->nodes.size(); ++i) {
    if (!geometry.power_vertices.row(i).allFinite()) continue;
    const glm::vec3& p = power->nodes[i];
    EXPECT_GE(p.x, plan_lo.x() - slack);
    EXPECT_LE(p.x, plan_hi.x() + slack);
    EXPECT_GE(p.y, plan_lo.y() - slack);
    EXPECT_LE(p.y, plan_hi.y() + slack);
    const double integrated = (geometry.power_vertices.row(i) - geometry.power_vertices.row(0)).norm();
    if (integrated > 1.0) scales.push_back(double(glm::length(p - power->nodes[0])) / integrated);
  }
  ASSERT_FALSE(scales.empty());
  for (double s : scales) EXPECT_NEAR(s, scales.front(), 1e-4 * scales.front());

  // A height edit changes nothing the integration reads: the same diagram, from the cache.
  // A marked cache entry comes back: no integration ran.
  viewer::SceneGeometry updated = geometry;
  updated.power_from_force_cache.power_vertices(0, 0) = 12345.0;
  Scene raised = scene;
  raised.vertices.col(2) *= 2.0;
  viewer::update_scene_geometry(raised, updated, blocks);
  ASSERT_TRUE(updated.power_from_force_diagram);
  EXPECT_EQ(updated.power_from_force_cache.connectivity_id, geometry.connectivity_id);
  EXPECT_EQ(updated.power_vertices(0, 0), 12345.0);
  EXPECT_TRUE(updated.power_vertices.bottomRows(updated.power_vertices.rows() - 1) ==
              geometry.power_vertices.bottomRows(geometry.power_vertices.rows() - 1));
  // A force diagram twice as large (the same network at another horizontal scale) is integrated again.
  Scene rescaled = scene;
  rescaled.force_diagram->vertices *= 2.0;
  viewer::update_scene_geometry(rescaled, updated, blocks);
  ASSERT_TRUE(updated.power_from_force_diagram);
  ASSERT_EQ(updated.power_vertices.rows(), geometry.power_vertices.rows());
  EXPECT_FALSE(updated.power_vertices == geometry.power_vertices);
  EXPECT_LE(updated.power_disagreement, fit_tolerance);

  // weights-from-reciprocal integrates the same weights (auto: a best-fit scene).
  const CommandRun solved = run("weights-from-reciprocal " + blocks + " -o " + weighted);
  ASSERT_EQ(solved.exit_code, 0) << solved.output;
  const Scene with_weights = read_scene(weighted);
  ASSERT_EQ(with_weights.weights.size(), scene.num_vertices());
  EXPECT_TRUE(with_weights.weights.allFinite());
  EXPECT_TRUE(with_weights.blocks.has_value());
  const nlohmann::json& report = with_weights.report;
  EXPECT_EQ(report["method"], "integrate");
  EXPECT_TRUE(report["consistent"].get<bool>()) << report.dump();
  EXPECT_LE(report["max_vertex_distance"].get<double>(), fit_tolerance);
  EXPECT_LE(report["max_angle_degrees"].get<double>(), 0.01);
  EXPECT_DOUBLE_EQ(report["max_vertex_distance"].get<double>(), geometry.power_disagreement);
  // The Teaser's two support curves inside the plan split their middle vertices.
  EXPECT_GT(report["split_vertices"].get<int>(), 0);
  EXPECT_EQ(with_weights.weights(0), 0.0);  // the gauge: --fixed-vertex 0 --fixed-weight 0
  // Drawn from the written weights, the power diagram is the same.
  const viewer::SceneGeometry weighted_geometry = viewer::build_scene_geometry(with_weights, weighted);
  EXPECT_FALSE(weighted_geometry.power_from_force_diagram);
  ASSERT_EQ(weighted_geometry.power_vertices.rows(), geometry.power_vertices.rows());
  EXPECT_LE((weighted_geometry.power_vertices - geometry.power_vertices).cwiseAbs().maxCoeff(), 1e-9);

  // The Sec. 3.4 square system refuses it, and says why.
  std::remove(weighted.c_str());
  const CommandRun hodge = run("weights-from-reciprocal " + blocks + " --method hodge-star -o " + weighted);
  EXPECT_EQ(hodge.exit_code, 2) << hodge.output;
  EXPECT_FALSE(exists(weighted));
}

}  // namespace
}  // namespace voussoir
