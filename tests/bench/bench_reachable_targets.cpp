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

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "core/scene_io.h"
#include "tests/support/reachable_targets.h"

using namespace voussoir::test_support;

int main(int argc, char** argv) {
  if (argc == 4 && std::string(argv[1]) == "--interpolant") {
    Eigen::MatrixX3d vertices;
    Eigen::MatrixX3i triangles;
    voussoir::read_height_field_mesh(argv[2], vertices, triangles);
    const voussoir::Scene fit = voussoir::read_scene(argv[3]);
    std::printf("%.3e\n", interpolant_hausdorff(vertices, triangles, fit.vertices, fit.faces));
    return 0;
  }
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
