// Bowyer-Watson with the walk + breadth-first cavity search gives exactly the
// triangles of the original full scan (same triangles, same vertex order in
// each, same order of the list), on random, clustered, lattice (cocircular
// everywhere), regular-polygon, collinear and duplicated points at extreme
// scales, and on the generated form diagram of every best-fit example; at
// every insertion the searched cavity is the scanned one. The result is
// Delaunay (empty circumcircles) with CCW triangles covering the hull.

#include "core/bestfit/bowyer_watson.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <random>

#include "core/bestfit/scene_bestfit.h"
#include "core/scene_io.h"

namespace voussoir {
namespace {

double orientation(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
}

struct Totals {
  int inputs = 0;
  long long insertions = 0, full_scan_insertions = 0;
};

// Walk search == full scan, triangle for triangle, and no insertion differs.
void expect_same_as_full_scan(const std::vector<Eigen::Vector2d>& points, const std::string& label, Totals& totals) {
  BowyerWatsonOptions reference;
  reference.full_scan = true;
  BowyerWatsonOptions checked;
  checked.check_against_full_scan = true;
  const BowyerWatsonResult walked = bowyer_watson_delaunay(points);
  const BowyerWatsonResult scanned = bowyer_watson_delaunay(points, reference);
  const BowyerWatsonResult both = bowyer_watson_delaunay(points, checked);
  EXPECT_TRUE(walked.triangles == scanned.triangles) << label << ": " << walked.triangles.size() << " vs "
                                                     << scanned.triangles.size() << " triangles";
  EXPECT_EQ(both.cavity_mismatches, 0) << label;
  EXPECT_TRUE(both.success) << label << ": " << both.message;
  EXPECT_EQ(walked.full_scan_insertions, both.full_scan_insertions) << label;
  ++totals.inputs;
  totals.insertions += walked.insertions;
  totals.full_scan_insertions += walked.full_scan_insertions;
}

void expect_delaunay(const std::vector<Eigen::Vector2d>& points, const std::vector<std::array<int, 3>>& triangles,
                     const std::string& label) {
  for (const auto& t : triangles) {
    const Eigen::Vector2d a = points[t[0]], b = points[t[1]], c = points[t[2]];
    ASSERT_GT(orientation(a, b, c), 0) << label;
    const Eigen::Vector2d ba = b - a, ca = c - a;
    const double d = 2 * orientation(a, b, c);
    const Eigen::Vector2d centre = a + Eigen::Vector2d(ca.y() * ba.squaredNorm() - ba.y() * ca.squaredNorm(),
                                                       ba.x() * ca.squaredNorm() - ca.x() * ba.squaredNorm()) / d;
    const double radius2 = (a - centre).squaredNorm();
    for (const auto& p : points) EXPECT_GE((p - centre).squaredNorm(), radius2 * (1 - 1e-9)) << label;
  }
}

TEST(BowyerWatson, RandomAndClusteredPointsMatchTheFullScan) {
  std::mt19937 random(20261213);
  Totals totals;
  for (int set = 0; set < 60; ++set) {
    // Duplicates make the original algorithm build overlapping fans (every
    // later insertion then scans): keep those sets small.
    const int count = 10 + static_cast<int>(random() % (set % 4 == 2 ? 200 : 1500));
    const double scale = std::pow(10.0, static_cast<int>(random() % 13) - 6);  // 1e-6 .. 1e6
    const Eigen::Vector2d offset = scale * Eigen::Vector2d(1e3 * (set % 3), -7e2 * (set % 2));
    std::uniform_real_distribution<double> uniform(-1, 1);
    std::normal_distribution<double> normal(0, 0.05);
    std::vector<Eigen::Vector2d> points;
    for (int k = 0; k < count; ++k) {
      Eigen::Vector2d p(uniform(random), uniform(random));
      if (set % 4 == 1) p = Eigen::Vector2d(std::round(p.x() * 8) / 8, std::round(p.y() * 8) / 8) +
                            Eigen::Vector2d(normal(random), normal(random));  // clusters
      if (set % 4 == 2 && k % 7 == 0 && k > 0)
        points.push_back(points[k - 1 - static_cast<int>(random() % k)]);  // exact duplicates
      else
        points.push_back(offset + scale * p);
    }
    if (set % 5 == 3) std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) { return a.y() < b.y(); });
    const std::string label = "random set " + std::to_string(set);
    expect_same_as_full_scan(points, label, totals);
    if (set % 4 != 2 && count < 400) expect_delaunay(points, bowyer_watson_delaunay(points).triangles, label);
  }
  std::cout << totals.inputs << " random inputs, " << totals.insertions << " insertions, "
            << totals.full_scan_insertions << " handed to the full scan\n";
}

// Cocircular everywhere: exact square and triangular lattices (rows, the
// insertion order of the form diagrams, and shuffled), regular polygons and
// collinear runs, with and without the form diagrams' 1e-7 jitter.
TEST(BowyerWatson, LatticesAndCocircularPointsMatchTheFullScan) {
  std::mt19937 random(7);
  Totals totals;
  for (int variant = 0; variant < 24; ++variant) {
    const int side = 6 + 3 * variant;
    const double spacing = std::pow(10.0, variant % 5 - 2);
    const bool triangular = variant % 2, jittered = variant % 3 == 1, shuffled = variant % 4 == 3;
    std::vector<Eigen::Vector2d> points;
    // A boundary first (as triangulate_domain does): a regular polygon or a square's collinear samples.
    if (variant % 3 == 0)
      for (int k = 0; k < 4 * side; ++k) {
        const double angle = 2 * M_PI * k / (4 * side);
        points.emplace_back(spacing * side * (0.5 + 0.7 * std::cos(angle)), spacing * side * (0.5 + 0.7 * std::sin(angle)));
      }
    else
      for (int k = 0; k < side; ++k) {
        points.emplace_back(-spacing + spacing * k, -spacing);
        points.emplace_back(spacing * side, -spacing + spacing * k);
        points.emplace_back(spacing * side - spacing * k, spacing * side);
        points.emplace_back(-spacing, spacing * side - spacing * k);
      }
    for (int j = 0; j < side; ++j)
      for (int i = 0; i < side; ++i) {
        double x = spacing * (i + (triangular && j % 2 ? 0.5 : 0.0));
        double y = spacing * j * (triangular ? std::sqrt(3.0) / 2 : 1.0);
        if (jittered) {
          x += 1e-7 * spacing * std::sin(12.9898 * x + 78.233 * y);
          y += 1e-7 * spacing * std::cos(39.3468 * x + 11.135 * y);
        }
        points.emplace_back(x, y);
      }
    if (shuffled) std::shuffle(points.begin(), points.end(), random);
    expect_same_as_full_scan(points, "lattice variant " + std::to_string(variant), totals);
  }
  std::cout << totals.inputs << " lattice inputs, " << totals.insertions << " insertions, "
            << totals.full_scan_insertions << " handed to the full scan\n";
}

// The generated form diagram of every best-fit example (and at two other
// spacings): vertices and faces identical with the full scan, no insertion
// differs.
TEST(BowyerWatson, EveryBestFitExampleMatchesTheFullScan) {
  const std::filesystem::path folder = std::filesystem::path(VOUSSOIR_SOURCE_DIR) / "examples" / "bestfit";
  int examples = 0;
  long long insertions = 0, handed = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (entry.path().extension() != ".json") continue;
    const Scene scene = read_scene(entry.path().string());
    if (scene.num_vertices() > 0) continue;  // a given form diagram
    const double spacing = scene.extra["bestfit"]["domain"]["spacing"].get<double>();
    for (double factor : {1.0, 1.37, 0.83}) {
      const std::string label = entry.path().filename().string() + " x" + std::to_string(factor);
      BowyerWatsonOptions reference, checked;
      reference.full_scan = true;
      checked.check_against_full_scan = true;
      BowyerWatsonResult walked_counters, check_counters;
      const FormDiagram walked = generate_form_diagram(scene, label, spacing * factor, {}, &walked_counters);
      const FormDiagram scanned = generate_form_diagram(scene, label, spacing * factor, reference);
      generate_form_diagram(scene, label, spacing * factor, checked, &check_counters);
      ASSERT_EQ(walked.vertices.rows(), scanned.vertices.rows()) << label;
      EXPECT_TRUE(walked.vertices == scanned.vertices) << label;
      EXPECT_TRUE(walked.faces == scanned.faces) << label;
      EXPECT_TRUE(walked.boundary_loops == scanned.boundary_loops) << label;
      EXPECT_EQ(check_counters.cavity_mismatches, 0) << label;
      EXPECT_GT(walked_counters.insertions, 0) << label;
      insertions += walked_counters.insertions;
      handed += walked_counters.full_scan_insertions;
      if (factor == 1.0) ++examples;
    }
  }
  EXPECT_GE(examples, 7);
  std::cout << examples << " examples x 3 spacings, " << insertions << " insertions, " << handed
            << " handed to the full scan\n";
}

}  // namespace
}  // namespace voussoir
