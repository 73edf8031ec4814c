// The OFF reader (core/bestfit/off_mesh.h): meshes as written by other tools
// read exactly; every count and index that does not fit the file is refused
// with the file and the line named (the cases fuzz_target_readers found in
// OpenMesh's reader among them).

#include "core/bestfit/off_mesh.h"

#include <gtest/gtest.h>


#include "tests/support/mesh_file_read.h"

namespace voussoir {
namespace {

test_support::MeshRead read_text(const std::string& name, const std::string& bytes) {
  return test_support::read_mesh_bytes(read_off_mesh, name, bytes);
}

TEST(OffMesh, ReadsCountsOnEitherLineCommentsAndExtraColumns) {
  const test_support::MeshRead plain = read_text("plain.off", "OFF\n4 1 0\n0 0 0\n1 0 1\n1 1 3\n0 1 2\n4 0 1 2 3\n");
  ASSERT_EQ(plain.error, "");
  ASSERT_EQ(plain.vertices.rows(), 4);
  EXPECT_EQ(plain.vertices(2, 2), 3.0);
  EXPECT_EQ(plain.polygons, (std::vector<std::vector<int>>{{0, 1, 2, 3}}));
  // Counts on the keyword's line, comments, CRLF, a COFF's colours after x y z and after the corners.
  const test_support::MeshRead coloured = read_text("coloured.off",
                                     "COFF 3 1 3\r\n# a comment\r\n\r\n-1 -1 0.5 255 0 0 255\r\n1 -1 0 0 255 0 255\r\n"
                                     "0 1 1e-3 0 0 255 255\r\n3 2 0 1 0.5 0.5 0.5\r\n");
  ASSERT_EQ(coloured.error, "");
  EXPECT_EQ(coloured.vertices(0, 2), 0.5);
  EXPECT_EQ(coloured.vertices(2, 2), 1e-3);
  EXPECT_EQ(coloured.polygons, (std::vector<std::vector<int>>{{2, 0, 1}}));
}

TEST(OffMesh, RefusesWhatDoesNotFitTheFileNamingTheLine) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"OFF\x8a" "4 2\n" + std::string(60, '6') + "\n0 0 0\n", "line 1: begins with 'OFF?4'"},  // fuzz: 17 GB reserve
      {"OFF\x02" "5 2sinh \xcd 3\n", "not the OFF keyword"},  // fuzz: an uninitialised count
      {"OFF\n" + std::string(60, '6') + "\n0 0 0\n", "where the vertex count goes"},
      {"OFF\n99999 0 0\n0 0 0\n", "more than the file can hold"},
      {"OFF\n3.0 1 0\n", "'3.0' where the vertex count goes"},
      {"OFF\n-1 1 0\n", "'-1' where the vertex count goes"},
      {"OFF 0 0 0\n", ""},  // an empty mesh reads (the target then refuses it)
      {"OFF\n", "has no counts"},
      {"OFF BINARY\n", "is binary OFF"},
      {"4OFF\n1 0 0\n0 0 0 1\n", "not the OFF keyword"},
      {"OFF\n2 0 0\n0 0 0\n", "ends after 1 of its 2 vertices"},
      {"OFF\n1 0 0\n0 nan 0\n", "line 3: is not a vertex"},
      {"OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "ends after 1 of its 2 faces"},
      // fuzz: a corner count of -10, which OpenMesh took as 4 billion corners
      {"OFF\n4 4 0\n0 0 0\n1 0 0\n1 1 1\n0 1 0\n3 0 1 2 0\n-10 0\n1 1 1\n 0 2 3\n", "line 8: has '-10'"},
      {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", "more than the file can hold (2)"},
      {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n", "is a face of 2 corners"},
      {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 1\n", "the corner 1 twice"},
  };
  test_support::expect_reads_or_refusals(read_off_mesh, ".off", cases);
}

}  // namespace
}  // namespace voussoir
