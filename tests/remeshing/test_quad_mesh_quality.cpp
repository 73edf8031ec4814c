// gamma_face_quads (core/remeshing/quad_mesh_quality.h): the quad share over
// the faces of Gamma, Gamma_+ without its supported edges (Panozzo Sec. 4.2):
// a cell with an edge whose two ends are supported is not a face; a cell that
// only touches a support, or has two supported vertices not joined by one of
// its edges, still is.

#include "core/remeshing/quad_mesh_quality.h"

#include <gtest/gtest.h>

namespace voussoir {
namespace {

// A 3 x 3 grid of quads on vertices (i, j) -> 4 j + i, with the lower right
// quad split into two triangles.
std::vector<std::vector<int>> grid_cells() {
  std::vector<std::vector<int>> cells;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) {
      const int a = 4 * j + i;
      if (i == 2 && j == 0) {
        cells.push_back({a, a + 1, a + 5});
        cells.push_back({a, a + 5, a + 4});
      } else {
        cells.push_back({a, a + 1, a + 5, a + 4});
      }
    }
  return cells;
}

TEST(GammaFaceQuads, CellsOnASupportedEdgeAreNotFaces) {
  // The bottom row supported: its two quads and the triangle on edge 2-3
  // open; the triangle 2, 7, 6 touches the support at 2 only and stays.
  const GammaFaceQuads bottom = gamma_face_quads(grid_cells(), {0, 1, 2, 3});
  EXPECT_EQ(bottom.faces, 7);
  EXPECT_EQ(bottom.quads, 6);
  EXPECT_DOUBLE_EQ(bottom.quad_share, 6.0 / 7.0);
  // Nothing supported: every cell is a face, 8 quads of 10.
  const GammaFaceQuads none = gamma_face_quads(grid_cells(), {});
  EXPECT_EQ(none.faces, 10);
  EXPECT_EQ(none.quads, 8);
  EXPECT_DOUBLE_EQ(none.quad_share, 0.8);
}

TEST(GammaFaceQuads, TouchingASupportIsNotEnough) {
  // Vertex 0 alone, and 0 with 5 (the diagonal of the first cell, no edge of it).
  EXPECT_EQ(gamma_face_quads(grid_cells(), {0}).faces, 10);
  EXPECT_EQ(gamma_face_quads(grid_cells(), {0, 5}).faces, 10);
  // 2 and 7: the diagonal of the split cell is an edge of both its triangles.
  const GammaFaceQuads diagonal = gamma_face_quads(grid_cells(), {2, 7});
  EXPECT_EQ(diagonal.faces, 8);
  EXPECT_EQ(diagonal.quads, 8);
}

}  // namespace
}  // namespace voussoir
