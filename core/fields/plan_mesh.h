#pragma once
// A triangle mesh of a plan domain with its constraint chains: the dense
// mesh M on which a direction field is computed and from which a
// field-aligned form diagram is extracted (Panozzo et al. 2013 Sec. 4.2).

#include <Eigen/Core>
#include <vector>

namespace voussoir {

struct PlanTriangleMesh {
  // #V by 2 plan positions.
  Eigen::MatrixX2d vertices;
  // #T by 3 vertex indices, counter-clockwise in plan.
  Eigen::MatrixX3i triangles;
};

// InputError naming the first triangle of `mesh` whose corner is not a vertex
// index in [0, #V): what every reader of M checks before indexing by vertex.
void check_triangle_vertex_indices(const PlanTriangleMesh& mesh);

// What a constraint chain stands for (Panozzo Sec. 4.1 heuristics).
enum class ConstraintKind {
  OpenEdge,       // unsupported boundary: forces flow along it (hard direction constraint)
  SupportedEdge,  // supported boundary (or supported curve inside, boundary = false): removed from the form diagram (Panozzo Sec. 3)
  Feature,        // sharp feature of the target: a chain of edges must cover it
};

// A chain of mesh vertices joined by mesh edges, e.g. a stretch of boundary
// between two corners, or a sharp feature curve.
struct ConstraintChain {
  std::vector<int> vertices;
  ConstraintKind kind = ConstraintKind::OpenEdge;
  bool closed = false;  // the last vertex joins the first
  bool boundary = true;  // a stretch of the domain's boundary (false: a curve inside the domain)
};

}  // namespace voussoir
