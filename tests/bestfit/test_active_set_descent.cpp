// The active-set descent (Panozzo et al. 2013 Sec. 5.2, Eq. 18-19): with
// the L-BFGS pairs kept across held edges (keep_pairs_from_vertices), the
// periodic release of held edges (release_every), the loads following the
// heights within a step (consistent_loads_from_vertices) or steps that bend
// at edges reaching zero force (bend_from_vertices) every iterate stays
// reciprocal and compressive, as with the defaults.

#include "core/bestfit/active_set_descent.h"

#include <gtest/gtest.h>

#include <climits>

#include "core/bestfit/bestfit.h"
#include "tests/support/bumps_problem.h"

namespace voussoir {
namespace {

TEST(ActiveSetDescent, KeptPairsAndReleasesKeepEveryIterateReciprocalAndCompressive) {
  // Its concave skirts drive edges to zero force, so edges are held.
  const test_support::BumpsProblem bumps(0.1);
  struct Variant {
    int keep_pairs_from_vertices, release_every, consistent_loads_from_vertices, bend_from_vertices;
  };
  for (const Variant variant : {Variant{0, 0, INT_MAX, INT_MAX}, Variant{INT_MAX, 0, INT_MAX, INT_MAX},
                                Variant{0, 25, INT_MAX, INT_MAX}, Variant{0, 0, 0, INT_MAX},
                                Variant{0, 0, INT_MAX, 0}}) {
    SCOPED_TRACE(testing::Message() << "keep pairs from " << variant.keep_pairs_from_vertices << ", release every "
                                    << variant.release_every << ", consistent loads from "
                                    << variant.consistent_loads_from_vertices << ", bends from "
                                    << variant.bend_from_vertices);
    BestFitOptions options;
    options.method = DescentMethod::ReciprocalLBFGS;
    options.max_iterations = 400;
    options.active_set.keep_pairs_from_vertices = variant.keep_pairs_from_vertices;
    options.active_set.release_every = variant.release_every;
    options.active_set.consistent_loads_from_vertices = variant.consistent_loads_from_vertices;
    options.active_set.bend_from_vertices = variant.bend_from_vertices;
    const BestFitResult result = best_fit(bumps.input, options);
    ASSERT_TRUE(result.success) << result.message;
    EXPECT_GT(result.active_set.changes, 0) << "no edge was held: the test does not exercise the pairs";
    EXPECT_LT(result.final_energy, 0.5 * result.initial_energy);
    EXPECT_LT(result.reciprocal_max_angle_deg, 1e-6);
    EXPECT_LT(result.max_relative_residual, 1e-9);
    EXPECT_GE(result.force_densities.minCoeff(), 0.0);
    EXPECT_TRUE(result.vertices.allFinite());
  }
}

}  // namespace
}  // namespace voussoir
