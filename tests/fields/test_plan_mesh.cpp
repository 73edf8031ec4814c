// check_triangle_vertex_indices (core/fields/plan_mesh.h): the first triangle
// with a corner outside [0, #V) is named; every index inside passes.

#include "core/fields/plan_mesh.h"

#include <gtest/gtest.h>

#include <string>

#include "core/input_error.h"

namespace voussoir {
namespace {

PlanTriangleMesh unit_square() {
  PlanTriangleMesh mesh;
  mesh.vertices.resize(4, 2);
  mesh.vertices << 0, 0, 1, 0, 1, 1, 0, 1;
  mesh.triangles.resize(2, 3);
  mesh.triangles << 0, 1, 2, 0, 2, 3;
  return mesh;
}

std::string index_refusal(const PlanTriangleMesh& mesh) {
  try {
    check_triangle_vertex_indices(mesh);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(PlanMesh, TriangleCornersOutsideTheVerticesAreNamed) {
  EXPECT_EQ(index_refusal(unit_square()), "");
  for (int bad : {4, -1}) {
    PlanTriangleMesh mesh = unit_square();
    mesh.triangles(1, 2) = bad;
    const std::string message = index_refusal(mesh);
    EXPECT_NE(message.find("triangles[1]"), std::string::npos) << bad << ": " << message;
    EXPECT_NE(message.find("out of range"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace voussoir
