// Support reactions against compas_tna's own: a FormDiagram solved by
// compas_tna stores at each support the reaction (_rx, _ry, _rz) with the
// opposite sign (the force on the support); Voussoir's R_i
// (core/support_reactions.h) from the imported q, heights and loads equals
// its negation to round-off on every support.

#include <gtest/gtest.h>

#include "core/compas/compas_form_import.h"
#include "core/support_reactions.h"

namespace voussoir {
namespace {

TEST(CompasReactions, EqualCompasTnaStoredReactionsNegated) {
  for (const char* name : {"grid_solved.json", "dome_oculus_solved.json", "arch_solved.json"}) {
    SCOPED_TRACE(name);
    const Scene scene = read_compas_form_diagram(std::string(VOUSSOIR_SOURCE_DIR) + "/tests/data/compas/" + name);
    ASSERT_TRUE(scene.compas);
    const SupportReactionsResult result =
        support_reactions(scene.vertices, scene.edges, scene.force_densities, scene.loads, scene.supported_mask());
    ASSERT_GT(result.num_supports, 0);
    const double scale = result.reactions.cwiseAbs().maxCoeff();
    ASSERT_GT(scale, 0);
    int compared = 0;
    for (int v : scene.supports) {
      const auto found = scene.compas->vertex_attributes.find(std::to_string(scene.compas->vertex_keys[v]));
      if (found == scene.compas->vertex_attributes.end() || !found->contains("_rz")) continue;
      const char* axes[3] = {"_rx", "_ry", "_rz"};
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(result.reactions(v, c), -found->value(axes[c], 0.0), 1e-9 * scale) << "vertex " << v << axes[c];
      ++compared;
    }
    EXPECT_GE(compared, 2);
  }
}

}  // namespace
}  // namespace voussoir
