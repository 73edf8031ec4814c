// compas_tna's form-diagram patterns: closed-form counts of vertices, edges,
// faces and supports, counter-clockwise faces, scenes that read back, and the
// same vertices, edges and supports as the files compas_tna 0.9 wrote for the
// same parameters (tests/data/compas/pattern_*.json).

#include "core/compas/form_pattern.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/compas/compas_form_import.h"
#include "core/input_error.h"
#include "core/scene_io.h"

namespace voussoir {
namespace {

struct Counts {
  int vertices, edges, faces, supports;
};

Counts counts_of(const Scene& scene) {
  return {scene.num_vertices(), scene.num_edges(), static_cast<int>(scene.faces.size()),
          static_cast<int>(scene.supports.size())};
}

void expect_counts(const Scene& scene, Counts expected) {
  const Counts got = counts_of(scene);
  EXPECT_EQ(got.vertices, expected.vertices);
  EXPECT_EQ(got.edges, expected.edges);
  EXPECT_EQ(got.faces, expected.faces);
  EXPECT_EQ(got.supports, expected.supports);
}

double signed_area(const Scene& scene, const std::vector<int>& face) {
  double twice = 0;
  for (size_t k = 0; k < face.size(); ++k) {
    const int a = face[k], b = face[(k + 1) % face.size()];
    twice += scene.vertices(a, 0) * scene.vertices(b, 1) - scene.vertices(b, 0) * scene.vertices(a, 1);
  }
  return twice / 2;
}

// Faces CCW, each vertex once per face, the plan covered without overlap
// (the areas add up to the domain's), and the scene reads back to itself.
void expect_well_formed(const Scene& scene, double domain_area) {
  double total = 0;
  for (const auto& face : scene.faces) {
    EXPECT_GT(signed_area(scene, face), 0);
    total += signed_area(scene, face);
  }
  if (domain_area > 0) EXPECT_NEAR(total, domain_area, 1e-9 * domain_area);
  const std::string text = scene_to_json_text(scene);
  EXPECT_EQ(scene_to_json_text(parse_scene(text, "pattern.json")), text);
  EXPECT_EQ(scene.force_densities.size(), scene.num_edges());
  EXPECT_EQ(scene.force_densities.minCoeff(), 1.0);
}

Scene pattern(FormPatternOptions options) { return form_pattern_scene(options); }

TEST(FormPatterns, OrthoCountsInClosedForm) {
  for (auto [nx, ny] : {std::pair{1, 1}, {3, 2}, {10, 10}, {7, 4}}) {
    FormPatternOptions options;
    options.ortho.nx = nx;
    options.ortho.ny = ny;
    options.ortho.rectangle = {1, 4, -2, 3};
    const Scene corners = pattern(options);
    expect_counts(corners, {(nx + 1) * (ny + 1), nx * (ny + 1) + ny * (nx + 1), nx * ny, 4});
    expect_well_formed(corners, 15);
    options.ortho.supports = PatternSupports::All;
    EXPECT_EQ(pattern(options).supports.size(), static_cast<size_t>(2 * (nx + ny)));
  }
}

TEST(FormPatterns, CrossCountsInClosedForm) {
  for (int n : {2, 4, 10, 16}) {
    FormPatternOptions options;
    options.kind = PatternKind::Cross;
    options.cross.n = n;
    const Scene scene = pattern(options);
    // The grid, plus one diagonal in each of the 2n cells along the diagonals.
    expect_counts(scene, {(n + 1) * (n + 1), 2 * n * (n + 1) + 2 * n, n * n + 2 * n, 4});
    expect_well_formed(scene, 100);
  }
}

TEST(FormPatterns, FanCountsInClosedForm) {
  for (auto [fans, hoops] : {std::pair{2, 2}, {4, 6}, {10, 10}, {8, 4}}) {
    FormPatternOptions options;
    options.kind = PatternKind::Fan;
    options.fan.n_fans = fans;
    options.fan.n_hoops = hoops;
    options.fan.rectangle = {0, 8, 0, 6};
    const Scene scene = pattern(options);
    const int a = fans / 2, b = hoops / 2;
    const int vertices = 4 + 4 * (2 * a + 1) * (b - 1) + 4 * a + 1, faces = 8 * a * b;
    expect_counts(scene, {vertices, vertices + faces - 1, faces, 4});  // a disc: V - E + F = 1
    expect_well_formed(scene, 48);
  }
}

TEST(FormPatterns, CircularCountsInClosedForm) {
  for (auto [hoops, parallels] : {std::pair{1, 3}, {3, 6}, {8, 20}}) {
    for (double oculus : {0.0, 1.5})
      for (auto spacing : {CircularPatternOptions::Spacing::Plan, CircularPatternOptions::Spacing::Sphere}) {
        FormPatternOptions options;
        options.kind = PatternKind::Circular;
        options.circular.n_hoops = hoops;
        options.circular.n_parallels = parallels;
        options.circular.oculus_radius = oculus;
        options.circular.spacing = spacing;
        const Scene scene = pattern(options);
        const int rings = oculus > 0 ? hoops + 1 : hoops;
        expect_counts(scene, {rings * parallels + (oculus > 0 ? 0 : 1), (rings + hoops) * parallels,
                              hoops * parallels, parallels});
        // The faces cover the polygon of the rim minus that of the oculus.
        const double polygon = 0.5 * parallels * std::sin(2 * M_PI / parallels);
        expect_well_formed(scene, polygon * (25 - oculus * oculus));
      }
  }
}

TEST(FormPatterns, ArchIsAChainWithItsEndsSupported) {
  for (auto spacing : {ArchPatternOptions::Spacing::Circle, ArchPatternOptions::Spacing::Equal}) {
    FormPatternOptions options;
    options.kind = PatternKind::Arch;
    options.arch.n = 9;
    options.arch.spacing = spacing;
    const Scene scene = pattern(options);
    expect_counts(scene, {9, 8, 0, 2});
    EXPECT_EQ(scene.supports, (std::vector<int>{0, 8}));
    EXPECT_NEAR(scene.vertices(0, 0), 0.0, 1e-15);
    EXPECT_NEAR(scene.vertices(8, 0), 2.0, 1e-15);
    for (int i = 0; i + 1 < 9; ++i) EXPECT_GT(scene.vertices(i + 1, 0), scene.vertices(i, 0));
    expect_well_formed(scene, 0);
  }
  // Circle spacing: the plan of equal steps along the arc of rise 1 over span 2 (a semicircle).
  FormPatternOptions options;
  options.kind = PatternKind::Arch;
  options.arch.n = 5;
  const Scene scene = pattern(options);
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(scene.vertices(i, 0), 1 - std::cos(i * M_PI / 4), 1e-15);
}

// Our pattern and compas_tna's file for the same parameters: the same plan points,
// edges (as point pairs) and supported points, to round-off.
void expect_same_as_compas(const Scene& ours, const std::string& file) {
  SCOPED_TRACE(file);
  const std::string path = std::string(VOUSSOIR_SOURCE_DIR) + "/tests/data/compas/" + file;
  const Scene theirs = read_compas_form_diagram(path);
  ASSERT_EQ(ours.num_vertices(), theirs.num_vertices());
  EXPECT_EQ(ours.num_edges(), theirs.num_edges());
  EXPECT_EQ(ours.faces.size(), theirs.faces.size());
  std::vector<int> match(ours.num_vertices(), -1);
  for (int i = 0; i < ours.num_vertices(); ++i)
    for (int j = 0; j < theirs.num_vertices(); ++j)
      if ((ours.vertices.row(i).head<2>() - theirs.vertices.row(j).head<2>()).norm() < 1e-9) match[i] = j;
  for (int i = 0; i < ours.num_vertices(); ++i) ASSERT_GE(match[i], 0) << "vertex " << i << " has no twin";
  std::set<std::pair<int, int>> their_edges;
  for (int e = 0; e < theirs.num_edges(); ++e)
    their_edges.insert(std::minmax(theirs.edges(e, 0), theirs.edges(e, 1)));
  for (int e = 0; e < ours.num_edges(); ++e)
    EXPECT_TRUE(their_edges.count(std::minmax(match[ours.edges(e, 0)], match[ours.edges(e, 1)]))) << "edge " << e;
  std::set<int> supported;
  for (int s : ours.supports) supported.insert(match[s]);
  EXPECT_EQ(supported, std::set<int>(theirs.supports.begin(), theirs.supports.end()));
}

TEST(FormPatterns, SameAsCompasTnaForTheSameParameters) {
  FormPatternOptions options;
  options.ortho = {{0, 6, 1, 5}, 3, 2, PatternSupports::Corners};
  expect_same_as_compas(pattern(options), "pattern_ortho.json");
  options.ortho = {{0, 10, 0, 10}, 2, 3, PatternSupports::All};
  expect_same_as_compas(pattern(options), "pattern_ortho_all.json");
  options.kind = PatternKind::Cross;
  options.cross.n = 4;
  expect_same_as_compas(pattern(options), "pattern_cross.json");
  options.kind = PatternKind::Fan;
  options.fan = {{0, 8, 0, 6}, 4, 6, PatternSupports::Corners};
  expect_same_as_compas(pattern(options), "pattern_fan.json");
  options.kind = PatternKind::Circular;
  options.circular.n_hoops = 3;
  options.circular.n_parallels = 6;
  expect_same_as_compas(pattern(options), "pattern_circular.json");
  options.circular = {{1, 2}, 4.0, 3, 8, 1.5, CircularPatternOptions::Spacing::Sphere};
  expect_same_as_compas(pattern(options), "pattern_circular_sphere_oculus.json");
  options.kind = PatternKind::Arch;
  options.arch = {1.0, 3.0, 1.0, 5, ArchPatternOptions::Spacing::Equal};
  expect_same_as_compas(pattern(options), "pattern_arch_equal.json");
  options.arch = {1.0, 2.0, 0.0, 7, ArchPatternOptions::Spacing::Circle};
  expect_same_as_compas(pattern(options), "arch_solved.json");
}

TEST(FormPatterns, ParametersCompasTnaRefusesAreInputErrors) {
  auto error_of = [](FormPatternOptions options) -> std::string {
    try {
      form_pattern_scene(options);
    } catch (const InputError& error) {
      return error.what();
    }
    return "";
  };
  FormPatternOptions options;
  options.kind = PatternKind::Cross;
  options.cross.n = 5;
  EXPECT_NE(error_of(options).find("pattern cross: --n: is 5, which is odd"), std::string::npos);
  options.kind = PatternKind::Fan;
  options.fan.n_hoops = 7;
  EXPECT_NE(error_of(options).find("--hoops: is 7, which is odd"), std::string::npos);
  options.kind = PatternKind::Arch;
  options.arch.rise = 1.5;
  EXPECT_NE(error_of(options).find("--rise: is above half the span"), std::string::npos);
  options.kind = PatternKind::Circular;
  options.circular.oculus_radius = 5;
  EXPECT_NE(error_of(options).find("--oculus"), std::string::npos);
  options.kind = PatternKind::Ortho;
  options.ortho.nx = 100000;
  options.ortho.ny = 100000;
  EXPECT_NE(error_of(options).find("would make"), std::string::npos);
  options.ortho = {{0, 0, 0, 1}, 2, 2, PatternSupports::Corners};
  EXPECT_NE(error_of(options).find("the rectangle is empty"), std::string::npos);
}

}  // namespace
}  // namespace voussoir
