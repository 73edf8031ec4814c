// Benchmark: field-aligned quad-dominant remeshing (core/remeshing,
// Panozzo Sec. 4.2) of the test domains, M of about 10k vertices, default
// resolution (about 500 vertices). Prints a table: domain, M vertices,
// Gamma_+ vertices and faces, quad share, best of 5 wall-clock seconds and
// the tracing / arrangement parts of that run. Goal: about 0.15 s.

#include "core/remeshing/field_aligned_quads.h"
#include "core/remeshing/quad_mesh_quality.h"
#include "tests/remeshing/plan_domains.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

namespace {

using namespace voussoir;

void row(const std::string& name, const test_support::PlanDomain& domain,
         const std::function<double(Eigen::Vector2d)>& field) {
  const Eigen::VectorXd angles = test_support::field_angles(domain.mesh, field);
  FieldAlignedQuads best;
  best.seconds = 1e300;
  for (int run = 0; run < 5; ++run) {
    FieldAlignedQuads q = field_aligned_quads(domain.mesh, domain.chains, angles);
    if (q.seconds < best.seconds) best = std::move(q);
  }
  const QuadMeshQuality quality = quad_mesh_quality(best, domain.mesh, domain.chains, angles, {});
  std::printf("| %s | %ld | %ld | %zu | %.3f | %.4f | %.4f | %.4f | %s |\n", name.c_str(),
              static_cast<long>(domain.mesh.vertices.rows()), static_cast<long>(best.vertices.rows()),
              best.faces.size(), quality.quad_share, best.seconds, best.streamline_seconds, best.arrangement_seconds,
              best.status == QuadMeshStatus::Valid ? "valid" : "valid, merges undone");
  std::fflush(stdout);
}

}  // namespace

int main() {
  std::printf("| domain | M vertices | Gamma_+ vertices | faces | quad share | total (s) | tracing (s) | arrangement (s) | status |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---|\n");
  row("rectangle 2x1, field 0, open", test_support::rectangle(2, 1, ConstraintKind::OpenEdge),
      [](Eigen::Vector2d) { return 0.0; });
  row("rectangle 2x1, field 30 deg, supported", test_support::rectangle(2, 1, ConstraintKind::SupportedEdge),
      [](Eigen::Vector2d) { return M_PI / 6; });
  row("disk, concentric field, open", test_support::disk(1, 256, ConstraintKind::OpenEdge),
      [](Eigen::Vector2d c) { return std::atan2(c.y(), c.x()); });
  row("square with hole, field 0, open", test_support::square_with_hole(ConstraintKind::OpenEdge),
      [](Eigen::Vector2d) { return 0.0; });
  row("L-shape, field 0, open", test_support::l_shape(ConstraintKind::OpenEdge), [](Eigen::Vector2d) { return 0.0; });
  return 0;
}
