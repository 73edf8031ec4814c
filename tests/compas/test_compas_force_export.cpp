// Writing a scene's force diagram as a compas_tna ForceDiagram: scene ->
// COMPAS form and force -> scene gives the same force_diagram bit for bit,
// compas_tna's pairing holds (each form edge's dual joins the faces left and
// right of it, turned by -90 degrees), chains of open edges get the unloaded
// face update_boundaries would add, and a scene without a force diagram or
// with one of another form is refused with the element named.

#include "core/compas/compas_force_export.h"

#include <gtest/gtest.h>

#include "core/bestfit/force_diagram.h"
#include "core/compas/compas_force_import.h"
#include "core/compas/compas_form_import.h"
#include "core/compas/form_pattern.h"
#include "core/input_error.h"
#include "core/scene_io.h"

namespace voussoir {
namespace {

using nlohmann::json;

// A pattern with Gamma*'s start (Panozzo Sec. 5.1) as its force diagram,
// nudged so no two vertices share a coordinate by construction.
Scene pattern_with_force(PatternKind kind, PatternSupports supports) {
  FormPatternOptions options;
  options.kind = kind;
  options.ortho.nx = 4;
  options.ortho.ny = 3;
  options.ortho.supports = supports;
  options.fan.n_fans = 4;
  options.fan.n_hoops = 4;
  options.fan.supports = supports;
  Scene scene = form_pattern_scene(options);
  const ForceDiagramTopology topology =
      force_diagram_topology(scene.num_vertices(), scene.faces, scene.edges, scene.supported_mask());
  Eigen::MatrixX2d dual = initial_force_diagram(topology, scene.vertices.leftCols<2>(), scene.faces, scene.edges);
  for (Eigen::Index d = 0; d < dual.rows(); ++d) dual.row(d) += Eigen::RowVector2d(1e-3 * d, -0.7e-3 * d);
  scene.force_diagram = force_diagram_field(topology, dual);
  return scene;
}

Scene through_compas_force_diagram(const Scene& scene, CompasForceExportSummary* summary = nullptr) {
  const CompasFormAndForceTexts texts = compas_texts_with_force(scene, "scene.json", nullptr, summary);
  Scene back = scene_from_compas_json(parse_json_text(texts.form, "form.json"), "form.json");
  back.force_diagram = force_diagram_from_compas_json(back, parse_json_text(texts.force, "force.json"), "force.json");
  return back;
}

void expect_same_force_diagram(const Scene& a, const Scene& b) {
  ASSERT_TRUE(a.force_diagram && b.force_diagram);
  ASSERT_EQ(a.force_diagram->vertices.rows(), b.force_diagram->vertices.rows());
  EXPECT_TRUE(a.force_diagram->vertices == b.force_diagram->vertices);  // bit for bit
  EXPECT_TRUE(a.force_diagram->edges == b.force_diagram->edges);
}

TEST(CompasForceExport, RoundTripIsExactWithChainsOfOpenEdges) {
  for (PatternKind kind : {PatternKind::Ortho, PatternKind::Fan}) {
    const Scene scene = pattern_with_force(kind, PatternSupports::Corners);
    CompasForceExportSummary summary;
    const Scene back = through_compas_force_diagram(scene, &summary);
    EXPECT_EQ(summary.boundary_faces, 4) << pattern_kind_name(kind);  // one per side between corners
    EXPECT_EQ(back.compas->other_faces.size(), 4u);
    expect_same_force_diagram(scene, back);
    EXPECT_TRUE(back.edges == scene.edges);
    EXPECT_EQ(back.faces, scene.faces);
    // A second trip reuses the boundary faces, adds none.
    CompasForceExportSummary again;
    expect_same_force_diagram(scene, through_compas_force_diagram(back, &again));
    EXPECT_EQ(again.boundary_faces, 0);
  }
}

TEST(CompasForceExport, RoundTripIsExactWithTheBoundarySupported) {
  const Scene scene = pattern_with_force(PatternKind::Ortho, PatternSupports::All);
  CompasForceExportSummary summary;
  expect_same_force_diagram(scene, through_compas_force_diagram(scene, &summary));
  EXPECT_EQ(summary.boundary_faces, 0);
  EXPECT_EQ(summary.faces, 3 * 2);  // the interior vertices of a 4 x 3 grid
  EXPECT_EQ(summary.vertices, 12);  // every face is beside an interior edge
}

TEST(CompasForceExport, ForceEdgesJoinTheFacesBesideTheirFormEdge) {
  const Scene scene = pattern_with_force(PatternKind::Ortho, PatternSupports::Corners);
  const CompasFormAndForceTexts texts = compas_texts_with_force(scene, "scene.json");
  const json form = parse_json_text(texts.form, "form.json"), force = parse_json_text(texts.force, "force.json");
  EXPECT_EQ(force["dtype"], "compas_tna.diagrams/ForceDiagram");
  // Face left of u -> v (halfedge[u][v]) for every directed side of the form.
  std::map<std::pair<long long, long long>, long long> face_of_side;
  for (auto it = form["data"]["face"].begin(); it != form["data"]["face"].end(); ++it) {
    const auto& v = it.value();
    for (size_t k = 0; k < v.size(); ++k)
      face_of_side[{v[k].get<long long>(), v[(k + 1) % v.size()].get<long long>()}] = std::stoll(it.key());
  }
  int checked = 0;
  const auto& xy = force["data"]["vertex"];
  for (int e = 0; e < scene.num_edges(); ++e) {
    const long long u = scene.edges(e, 0), v = scene.edges(e, 1);
    if (scene.supported_mask()[u] && scene.supported_mask()[v]) continue;
    const std::string f1 = std::to_string(face_of_side.at({u, v})), f2 = std::to_string(face_of_side.at({v, u}));
    ASSERT_TRUE(xy.contains(f1) && xy.contains(f2)) << "edge " << e;
    // compas_tna's force vector f1 -> f2, turned +90 degrees, is Voussoir's dual of u -> v.
    const double dx = xy[f2]["x"].get<double>() - xy[f1]["x"].get<double>();
    const double dy = xy[f2]["y"].get<double>() - xy[f1]["y"].get<double>();
    const Eigen::RowVector2d dual =
        scene.force_diagram->vertices.row(scene.force_diagram->edges(e, 1)) -
        scene.force_diagram->vertices.row(scene.force_diagram->edges(e, 0));
    EXPECT_EQ(-dy, dual(0));
    EXPECT_EQ(dx, dual(1));
    ++checked;
  }
  EXPECT_EQ(checked, 31);  // a 4 x 3 grid has 31 edges, none between two corners
}

TEST(CompasForceExport, RefusesAMissingOrStaleForceDiagram) {
  Scene scene = pattern_with_force(PatternKind::Ortho, PatternSupports::All);
  Scene without = scene;
  without.force_diagram.reset();
  try {
    compas_texts_with_force(without, "scene.json");
    FAIL() << "no force diagram accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("force_diagram"), std::string::npos);
    EXPECT_NE(std::string(error.what()).find("voussoir horizontal"), std::string::npos);
  }
  std::swap(scene.force_diagram->edges(5, 0), scene.force_diagram->edges(5, 1));
  try {
    compas_texts_with_force(scene, "scene.json");
    FAIL() << "a reversed dual edge accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("force_diagram.edges[5]"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace voussoir
