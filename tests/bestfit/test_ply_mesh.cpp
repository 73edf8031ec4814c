// The PLY reader (core/bestfit/ply_mesh.h): ASCII and both binary byte orders
// read exactly in double precision, other elements and properties read past;
// every count, length and index that does not fit the file refused with the
// file and the element named.

#include "core/bestfit/ply_mesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>

#include "tests/support/mesh_file_read.h"

namespace voussoir {
namespace {

test_support::MeshRead read_bytes(const std::string& name, const std::string& bytes) {
  return test_support::read_mesh_bytes(read_ply_mesh, name, bytes);
}

// `value`'s bytes in little- or big-endian order.
template <typename T>
std::string bytes_of(T value, bool big_endian) {
  std::string bytes(sizeof(T), '\0');
  std::memcpy(bytes.data(), &value, sizeof(T));
  const std::uint16_t probe = 1;
  const bool host_little = *reinterpret_cast<const unsigned char*>(&probe) == 1;
  if (host_little == big_endian) std::reverse(bytes.begin(), bytes.end());
  return bytes;
}

TEST(PlyMesh, ReadsAsciiWithOtherPropertiesAndElementsExactly) {
  // Normals before x, a colour list on each vertex, an edge element between
  // vertex and face, a material element after, comments and CRLF.
  const std::string text =
      "ply\r\nformat ascii 1.0\r\ncomment made by hand\r\nelement vertex 4\r\nproperty float nx\r\n"
      "property double x\r\nproperty double y\r\nproperty list uchar uchar rgb\r\nproperty double z\r\n"
      "element edge 1\r\nproperty list uchar int pair\r\nelement face 2\r\nproperty uchar flags\r\n"
      "property list uchar uint vertex_indices\r\nelement material 1\r\nproperty float shine\r\nend_header\r\n"
      "0 0.1 0.2 3 1 2 3 0.30000000000000004\r\n0 1 0 0 1\r\n0 1 1 1 9 3\r\n0 0 1 2 8 8 2\r\n"
      "2 0 2\r\n7 3 0 1 2\r\n7 3 0 2 3\r\n0.5\r\n";
  const test_support::MeshRead read = read_bytes("ascii.ply", text);
  ASSERT_EQ(read.error, "");
  ASSERT_EQ(read.vertices.rows(), 4);
  EXPECT_EQ(read.vertices(0, 0), 0.1);
  EXPECT_EQ(read.vertices(0, 1), 0.2);
  EXPECT_EQ(read.vertices(0, 2), 0.30000000000000004);  // double precision kept
  EXPECT_EQ(read.vertices(2, 2), 3.0);
  EXPECT_EQ(read.polygons, (std::vector<std::vector<int>>{{0, 1, 2}, {0, 2, 3}}));
}

// The same mesh in both byte orders, with mixed property types, reads to the
// same exact values.
TEST(PlyMesh, ReadsBinaryInBothByteOrders) {
  for (const bool big : {false, true}) {
    std::string bytes = std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
                        " 1.0\nelement vertex 3\nproperty double x\nproperty float y\nproperty short z\n"
                        "property uchar quality\nelement face 1\nproperty list uint short vertex_index\nend_header\n";
    const double xs[3] = {0.1, 1.0 / 3.0, -7.25};
    const float ys[3] = {0.5f, -1.5f, 2.0f};
    const std::int16_t zs[3] = {-3, 0, 300};
    for (int v = 0; v < 3; ++v)
      bytes += bytes_of(xs[v], big) + bytes_of(ys[v], big) + bytes_of(zs[v], big) + bytes_of<std::uint8_t>(9, big);
    bytes += bytes_of<std::uint32_t>(3, big) + bytes_of<std::int16_t>(2, big) + bytes_of<std::int16_t>(0, big) +
             bytes_of<std::int16_t>(1, big);
    const test_support::MeshRead read = read_bytes(big ? "big.ply" : "little.ply", bytes);
    ASSERT_EQ(read.error, "") << big;
    for (int v = 0; v < 3; ++v) {
      EXPECT_EQ(read.vertices(v, 0), xs[v]);
      EXPECT_EQ(read.vertices(v, 1), static_cast<double>(ys[v]));
      EXPECT_EQ(read.vertices(v, 2), zs[v]);
    }
    EXPECT_EQ(read.polygons, (std::vector<std::vector<int>>{{2, 0, 1}}));
  }
}

TEST(PlyMesh, RefusesWhatDoesNotFitTheFileNamingTheElement) {
  const std::string head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n";
  const std::string faces = "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const std::string points = "0 0 0\n1 0 0\n0 1 0\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {head + faces + points + "3 0 1 2\n", ""},
      {head + faces + "0 0 1e-320\n1 0 0\n0 1 0\n3 0 1 2\n", ""},  // a subnormal is a number
      {"ply\nelement vertex 0\nend_header\n", "has no format line"},
      {"ply\nformat ascii 1.0\nformat ascii 1.0\nend_header\n", "header line 3: is not \"format"},
      {"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nend_header\n0 0\n1 0\n0 1\n",
       "element vertex: has no scalar property z"},
      {"ply\nformat ascii 1.0\nelement face 0\nend_header\n", "has no element \"vertex\""},
      {head + "element face 1\nproperty list uchar float vertex_indices\nend_header\n" + points + "3 0 1 2\n",
       "element face: has no list of whole numbers"},
      {head + "element vertex 1\nproperty float x\nend_header\n", "declares the element 'vertex' twice"},
      {head + "element face 4294967296\nend_header\n", "announces elements needing at least 4294967305 bytes"},
      {head + "element face 99999999999999999999\nend_header\n", "header line 7: is not \"element NAME COUNT\""},
      {head + "element face -1\nend_header\n", "header line 7: is not \"element NAME COUNT\""},
      {head + "property list float int vertex_indices\nend_header\n", "header line 7: is not \"property TYPE NAME\""},
      {head + faces + "0 0 0\n1 0 0\n", "vertex 2: is cut short"},
      {head + faces + "0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n", "vertex 1: has 'x' where a number goes"},
      {head + faces + "0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n", "vertex 1: has a value that is not a finite number"},
      {head + faces + points + "3 0 1 3\n", "face 0: has the corner 3, not a vertex index in [0, 3)"},
      {head + faces + points + "3 0 1 1.5\n", "face 0: has '1.5' where a whole number goes"},
      {head + faces + points + "2 0 1\n", "face 0: has 2 corners"},
      {head + faces + points + "4 0 1 2 0\n", "face 0: has a list of 4 items, outside [0, 3]"},
      {head + faces + points + "3 0 1 1\n", "face 0: has the corner 1 twice"},
      {head + faces + points + "-1 0 1 2\n", "face 0: has a list of -1 items"},
      {"ply\nformat binary_little_endian 1.0\nelement vertex 100\nproperty double x\nproperty double y\n"
       "property double z\nend_header\n" + std::string(200, '\0'),
       "announces elements needing at least 2400 bytes"},
      {"ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty double x\nproperty double y\n"
       "property double z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n" +
           std::string(24, '\0'),
       "face 0: is cut short"},
  };
  test_support::expect_reads_or_refusals(read_ply_mesh, ".ply", cases);
}

}  // namespace
}  // namespace voussoir
