#pragma once
// The closed-block checks of the `voussoir blocks` job's result (Panozzo et
// al. 2013 Sec. 6; issue 13 item 3), shared by the blocks tests: every block
// a closed, consistently oriented 2-manifold of positive volume without
// self-intersection, every interface shared exactly, volumes adding up to
// the shell's within 1 %.

#include <gtest/gtest.h>

#include "core/blocks/scene_blocks.h"

namespace voussoir::test {

inline void expect_closed_blocks(const BlockValidation& v) {
  EXPECT_TRUE(v.valid) << v.first_problem;
  EXPECT_EQ(v.non_manifold_blocks, 0);
  EXPECT_EQ(v.non_positive_volume_blocks, 0);
  EXPECT_EQ(v.self_intersecting_blocks, 0);
  EXPECT_EQ(v.unmatched_interfaces, 0);
  EXPECT_NEAR(v.volume_ratio, 1.0, 0.01);
}

inline void expect_valid_blocks(const SceneBlocksResult& result, const Scene& scene) {
  expect_closed_blocks(result.validation);
  ASSERT_TRUE(scene.blocks.has_value());
  EXPECT_EQ(static_cast<int>(scene.blocks->blocks.size()), result.validation.num_blocks);
  for (const auto& block : scene.blocks->blocks) EXPECT_GT(block.volume, 0);
}

}  // namespace voussoir::test
