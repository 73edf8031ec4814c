// Writes the families of reachable self-supporting targets (issue 17 item 1;
// tests/support/reachable_targets.h) as best-fit scenes, for
// scripts/reachable-table.sh to fit with one or two `voussoir` binaries:
// per target NAME.obj (the target surface), NAME_own.json (a: its own plan,
// starting from its own force densities) and NAME_gen.json (b: a generated
// diagram over its domain, at the target's resolution x GEN_FACTOR).
// Usage: bench_reachable_targets DIR [REFINE [SEEDS [GEN_FACTOR [RISE]]]]  (1, 1, 1, 0.35: the test's families;
//        RISE: the targets' highest z over the plan's extent, ReachableSpec::rise)
//        bench_reachable_targets --interpolant TARGET.obj FIT.json: d_H / diagonal of the
//        target's heights interpolated on the fit's plan (what any surface on that diagram can reach)
//        bench_reachable_targets --worst TARGET.obj FIT.json [SCENE.json]: where d_H is, for the fit and
//        for the interpolant on its plan (and, with SCENE.json, on the diagram it generates before the fit):
//        the farthest sample, the mesh it lies on, its plan distance to the target's boundary and
//        to the nearest support, and how far the fit's boundary left the target's

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "core/bestfit/bestfit_spec.h"
#include "core/scene_io.h"
#include "tests/support/reachable_targets.h"

using namespace voussoir::test_support;

namespace {

// One line: d_H / diagonal of `surface` against the target, and where its farthest sample is.
void print_worst(const char* what, const voussoir::TriangleMesh& surface, const voussoir::TriangleMesh& target,
                 const voussoir::PlanDomain& target_plan, const Eigen::MatrixX3d& supports) {
  voussoir::HausdorffWorst worst;
  const double d = voussoir::hausdorff_distance(surface, target, 0, nullptr, 400, &worst) /
                   voussoir::bounding_box_diagonal(target);
  const Eigen::Vector2d p = worst.sample.head<2>();
  double support = 1e300;
  for (Eigen::Index s = 0; s < supports.rows(); ++s) support = std::min(support, (supports.row(s).head<2>().transpose() - p).norm());
  std::printf("%-28s d_H %.4e at (%.4f, %.4f, %.4f) on the %s; to the target's boundary %.4f, to a support %.4f\n",
              what, d, p.x(), p.y(), worst.sample.z(), worst.on_first ? "surface" : "target",
              target_plan.boundary_distance(p), support);
}

int worst_report(const std::string& target_path, const std::string& fit_path, const std::string& scene_path) {
  voussoir::TriangleMesh target;
  voussoir::read_height_field_mesh(target_path, target.vertices, target.triangles);
  std::vector<std::vector<int>> target_faces;
  for (Eigen::Index t = 0; t < target.triangles.rows(); ++t)
    target_faces.push_back({target.triangles(t, 0), target.triangles(t, 1), target.triangles(t, 2)});
  const voussoir::PlanDomain target_plan = boundary_polygons(target.vertices, target_faces);
  const voussoir::Scene fit = voussoir::read_scene(fit_path);
  Eigen::MatrixX3d supports(static_cast<Eigen::Index>(fit.supports.size()), 3);
  for (size_t s = 0; s < fit.supports.size(); ++s) supports.row(static_cast<Eigen::Index>(s)) = fit.vertices.row(fit.supports[s]);
  print_worst("fit", voussoir::triangle_mesh(fit.vertices, fit.faces), target, target_plan, supports);
  print_worst("interpolant on the fit", interpolant_surface(target, fit.vertices, fit.faces), target, target_plan, supports);
  std::printf("boundary gap: fit's to the target's %.4f, target's to the fit's %.4f\n",
              boundary_gap(fit.vertices, fit.faces, target.vertices, target_faces),
              boundary_gap(target.vertices, target_faces, fit.vertices, fit.faces));
  if (scene_path.empty()) return 0;
  const voussoir::Scene scene = voussoir::read_scene(scene_path);
  const nlohmann::json& block = voussoir::bestfit_block(scene, scene_path);
  const voussoir::FormDiagram generated = voussoir::build_lattice_form_diagram(
      voussoir::read_domain_spec(block, scene_path, voussoir::read_supports_spec(block, scene_path)));
  Eigen::MatrixX3d plan = Eigen::MatrixX3d::Zero(generated.vertices.rows(), 3);
  plan.leftCols<2>() = generated.vertices;
  print_worst("interpolant, generated", interpolant_surface(target, plan, generated.faces), target, target_plan, supports);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 4 && std::string(argv[1]) == "--interpolant") {
    Eigen::MatrixX3d vertices;
    Eigen::MatrixX3i triangles;
    voussoir::read_height_field_mesh(argv[2], vertices, triangles);
    const voussoir::Scene fit = voussoir::read_scene(argv[3]);
    std::printf("%.3e\n", interpolant_hausdorff(vertices, triangles, fit.vertices, fit.faces));
    return 0;
  }
  if ((argc == 4 || argc == 5) && std::string(argv[1]) == "--worst")
    return worst_report(argv[2], argv[3], argc == 5 ? argv[4] : "");
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_reachable_targets DIR [REFINE [SEEDS [GEN_FACTOR [RISE]]]]\n");
    return 1;
  }
  const std::string dir = argv[1];
  const double refine = argc > 2 ? std::atof(argv[2]) : 1.0;
  const int seeds = argc > 3 ? std::atoi(argv[3]) : 1;
  const double gen_factor = argc > 4 ? std::atof(argv[4]) : 1.0;
  const double rise = argc > 5 ? std::atof(argv[5]) : ReachableSpec().rise;
  for (ReachableSpec spec : reachable_families(refine, seeds)) {
    spec.rise = rise;
    const ReachableTarget target = make_reachable_target(spec);
    if (!target.valid) {
      std::printf("%s not generated: %s\n", target.name.c_str(), target.failure.c_str());
      continue;
    }
    write_reachable_obj(target, dir + "/" + target.name + ".obj");
    std::ofstream(dir + "/" + target.name + "_own.json") << reachable_own_plan_scene(target, target.name + ".obj").dump();
    std::ofstream(dir + "/" + target.name + "_gen.json") << reachable_generated_scene(target, target.name + ".obj", gen_factor).dump();
    std::printf("%s %d vertices\n", target.name.c_str(), static_cast<int>(target.vertices.rows()));
  }
  return 0;
}
