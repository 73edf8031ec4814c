// The Lawson flip engine (core/power/lawson_flips.h) under both local tests
// and orders: no flippable non-regular edge is left (every interior Hodge star
// >= 0 when nothing is blocked), the triangles stay CCW and cover the same
// area, Euler's count of a disk holds, the kept adjacency is that of the
// triangles, a second run flips nothing, the budget is obeyed, co-circular
// quadrilaterals are left alone; and both callers' results are the ones their
// former engines gave (figures recorded from them).

#include "core/power/lawson_flips.h"

#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/power/hodge_star.h"
#include "core/power/locally_regular_triangulation.h"
#include "core/power/triangle_edge_topology.h"
#include "tests/support/plan_lattice.h"

namespace voussoir {
namespace {

using test_support::Domain;

struct Policy {
  LawsonLocalTest test;
  LawsonOrder order;
  const char* name;
};

const Policy kPolicies[] = {
    {LawsonLocalTest::lifted_rows(), LawsonOrder::edge_stack, "lifted_rows/edge_stack"},
    {LawsonLocalTest::quad_side(), LawsonOrder::triangle_stack, "quad_side/triangle_stack"},
};

struct Case {
  test_support::PlanMesh mesh;
  Eigen::VectorXd w;
  double cell = 0;
};

// Odd seeds: a hexagon lattice of 5 rings (spacing 0.1); even: a 9 x 9 square
// grid of the unit square. Random weights of amplitude x cell^2.
Case make_case(unsigned seed, double jitter, double amplitude) {
  std::mt19937 random(seed);
  Case c;
  c.mesh = seed % 2 ? test_support::lattice(Domain::Hexagon, 5, 0.1, jitter, random)
                    : test_support::square_grid(9, 1.0, jitter, random);
  c.cell = seed % 2 ? 0.1 : 1.0 / 9;
  std::uniform_real_distribution<double> u(-1, 1);
  c.w.resize(c.mesh.V.rows());
  for (Eigen::Index i = 0; i < c.w.size(); ++i) c.w(i) = amplitude * c.cell * c.cell * u(random);
  return c;
}

double signed_area(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F, Eigen::Index f) {
  const Eigen::Vector2d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
  return 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
}

unsigned long long fnv(const Eigen::MatrixX3i& F) {
  unsigned long long hash = 1469598103934665603ull;
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int c = 0; c < 3; ++c) hash = (hash ^ static_cast<unsigned long long>(F(f, c))) * 1099511628211ull;
  return hash;
}

// One run of the engine from every edge; flips counted into `flips`.
LawsonRun run_once(LawsonFlipMesh& mesh, const Policy& policy, long long budget, long long& flips) {
  mesh.push_all_edges();
  flips = 0;
  return mesh.run(policy.order, budget, flips);
}

TEST(LawsonFlips, BothPoliciesReachLocalRegularity) {
  for (unsigned seed = 0; seed < 8; ++seed)
    for (double amplitude : {0.02, 0.3, 1.5})
      for (const Policy& policy : kPolicies) {
        const Case c = make_case(seed, 0.3, amplitude);
        const Eigen::MatrixX2d& V = c.mesh.V;
        const std::string where = std::string(policy.name) + " seed " + std::to_string(seed) + " amplitude " +
                                  std::to_string(amplitude);
        LawsonFlipMesh mesh(V, c.w, c.mesh.F, policy.test);
        long long flips = 0;
        const LawsonRun run = run_once(mesh, policy, 1000000, flips);
        ASSERT_FALSE(run.budget_ran_out) << where;
        // No edge is left that the engine could still flip.
        for (int h = 0; h < mesh.halfedge_count(); ++h)
          if (mesh.twin(h) >= 0) EXPECT_FALSE(mesh.non_regular(h) && mesh.convex_quad(h)) << where;
        const Eigen::MatrixX3i F = mesh.triangles();
        ASSERT_EQ(F.rows(), c.mesh.F.rows()) << where;
        double area_before = 0, area_after = 0;
        for (Eigen::Index f = 0; f < F.rows(); ++f) {
          EXPECT_GT(signed_area(V, F, f), 0) << where;
          area_before += signed_area(V, c.mesh.F, f);
          area_after += signed_area(V, F, f);
        }
        EXPECT_NEAR(area_after, area_before, 1e-12 * area_before) << where;
        // A disk: V - E + F = 1; the kept adjacency is the triangles' own.
        const TriangleEdgeTopology topology = triangle_edge_topology(F, static_cast<int>(V.rows()));
        EXPECT_EQ(V.rows() - topology.edges.rows() + F.rows(), 1) << where;
        EXPECT_EQ(mesh.neighbors(), LawsonFlipMesh(V, c.w, F, policy.test).neighbors()) << where;
        // Nothing blocked: every interior Hodge star (Liu Eq. 5) is >= 0.
        if (mesh.non_regular_edges().empty()) {
          const Eigen::VectorXd star = hodge_star_cotan(V, F, c.w, topology);
          for (Eigen::Index e = 0; e < star.size(); ++e)
            if (!topology.is_boundary(e)) EXPECT_GE(star(e), -1e-9) << where;
        } else {
          EXPECT_TRUE(run.any_blocked) << where;
        }
        // A second run from the result flips nothing and changes nothing.
        LawsonFlipMesh again(V, c.w, F, mesh.neighbors(), policy.test);
        long long more = 0;
        run_once(again, policy, 1000000, more);
        EXPECT_EQ(more, 0) << where;
        EXPECT_EQ(again.triangles(), F) << where;
      }
}

// Runs every policy on c within the budget: `expected` flips, and whether the
// budget ran out; a run of no flips leaves nothing blocked and F as it was.
void expect_flips(const Case& c, long long budget, long long expected, bool ran_out) {
  for (const Policy& policy : kPolicies) {
    LawsonFlipMesh mesh(c.mesh.V, c.w, c.mesh.F, policy.test);
    long long flips = 0;
    const LawsonRun run = run_once(mesh, policy, budget, flips);
    EXPECT_EQ(run.budget_ran_out, ran_out) << policy.name;
    EXPECT_EQ(flips, expected) << policy.name;
    if (expected > 0) continue;
    EXPECT_FALSE(run.any_blocked) << policy.name;
    EXPECT_EQ(mesh.triangles(), c.mesh.F) << policy.name;
  }
}

// Unjittered square grid, equal weights: every quadrilateral is co-circular.
TEST(LawsonFlips, CoCircularQuadrilateralsAreNotFlipped) { expect_flips(make_case(0, 0.0, 0.0), 1000000, 0, false); }

TEST(LawsonFlips, BudgetIsObeyed) { expect_flips(make_case(2, 0.3, 0.3), 3, 3, true); }

// Figures recorded from the two former engines on the same inputs
// (docs/power-diagrams.md, "The flip engine"), in tests/data/lawson_flips_recorded.txt:
// per line seed, jitter, amplitude, then for locally_regular_triangulation the
// flips, removed vertices and a hash of the output triangles (rows and corner
// order included), then for flip_to_locally_regular the flips, the blocked
// edges and the hash.
struct Recorded {
  unsigned seed = 0;
  double jitter = 0, amplitude = 0;
  long long lrt_flips = 0;
  size_t lrt_removed = 0;
  unsigned long long lrt_hash = 0;
  long long wef_flips = 0;
  size_t wef_blocked = 0;
  unsigned long long wef_hash = 0;
};

std::vector<Recorded> read_recorded() {
  std::ifstream file(std::string(VOUSSOIR_SOURCE_DIR) + "/tests/data/lawson_flips_recorded.txt");
  std::vector<Recorded> rows;
  std::string line;
  while (std::getline(file, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream in(line);
    Recorded r;
    in >> r.seed >> r.jitter >> r.amplitude >> r.lrt_flips >> r.lrt_removed >> r.lrt_hash >> r.wef_flips >>
        r.wef_blocked >> r.wef_hash;
    if (in) rows.push_back(r);
  }
  return rows;
}

TEST(LawsonFlips, CallersKeepTheirFormerResults) {
  const std::vector<Recorded> recorded = read_recorded();
  ASSERT_EQ(recorded.size(), 3u);
  for (const Recorded& r : recorded) {
    const Case c = make_case(r.seed, r.jitter, r.amplitude);
    const std::string where = "seed " + std::to_string(r.seed);
    const LocallyRegularResult regular = locally_regular_triangulation(c.mesh.V, c.w, c.mesh.F);
    ASSERT_TRUE(regular.success) << where;
    EXPECT_EQ(regular.edge_flips, r.lrt_flips) << where;
    EXPECT_EQ(regular.removed_vertices.size(), r.lrt_removed) << where;
    EXPECT_EQ(fnv(regular.triangles), r.lrt_hash) << where;
    // flip_to_locally_regular's engine run (core/processing/weighted_edge_flips.cpp).
    LawsonFlipMesh mesh(c.mesh.V, c.w, c.mesh.F, LawsonLocalTest::quad_side(1e-12));
    long long flips = 0;
    mesh.run(LawsonOrder::triangle_stack, 50 * c.mesh.F.rows() + 1000, flips);
    EXPECT_EQ(flips, r.wef_flips) << where;
    EXPECT_EQ(mesh.non_regular_edges().size(), r.wef_blocked) << where;
    EXPECT_EQ(fnv(mesh.triangles()), r.wef_hash) << where;
  }
}

}  // namespace
}  // namespace voussoir
