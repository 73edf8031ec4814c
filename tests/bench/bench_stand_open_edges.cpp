// Panozzo et al. 2013 Fig. 10 in figures: how hard must one push a block at
// an open edge, outwards, before the assembly no longer stands (the rigid-
// block LP's load factor, core/stability/rigid_block_margins.h)? Per block
// scene given (e.g. `blocks` with the staggered pattern and with
// `--pattern quads` from the same surface): the least friction, then for
// every free block with an exposed side face (a face with points on both
// the intrados and the extrados that no interface covers: the open edges)
// the largest factor on a horizontal load of the block's own weight along
// the exposed faces' outward normal, at its centroid.
// Usage: bench_stand_open_edges [--friction MU] [--inscribed] SCENE.json ...
// (--inscribed: the friction pyramid inside Coulomb's cone, RigidBlockOptions).
// Prints a table row per scene and, with BENCH_STAND_EDGE_BLOCKS=1, a line
// per loaded block; BENCH_STAND_DOWN=1 adds the factor on a downward load of
// each free block's own weight (Panozzo Fig. 13).

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

#include "core/scene_io.h"
#include "core/stability/block_geometry.h"
#include "core/stability/rigid_block_equilibrium.h"
#include "core/stability/rigid_block_margins.h"

using namespace voussoir;

namespace {

struct EdgeBlock {
  int block = -1;
  Eigen::Vector3d outward = Eigen::Vector3d::Zero();
};

// Free blocks with an exposed side face, and the horizontal outward
// direction of those faces.
std::vector<EdgeBlock> open_edge_blocks(const BlockAssembly& assembly) {
  const int half = static_cast<int>(assembly.points.rows() / 2);
  std::vector<std::vector<std::set<int>>> covers(assembly.blocks.size());
  for (const auto& interface : assembly.interfaces) {
    const std::set<int> points(interface.polygon.begin(), interface.polygon.end());
    covers[interface.a].push_back(points);
    covers[interface.b].push_back(points);
  }
  std::vector<EdgeBlock> result;
  for (int b = 0; b < static_cast<int>(assembly.blocks.size()); ++b) {
    if (assembly.blocks[b].support) continue;
    Eigen::Vector3d outward = Eigen::Vector3d::Zero();
    for (const auto& face : assembly.blocks[b].faces) {
      const bool intrados = std::any_of(face.begin(), face.end(), [&](int p) { return p < half; });
      const bool extrados = std::any_of(face.begin(), face.end(), [&](int p) { return p >= half; });
      if (!intrados || !extrados) continue;
      const bool covered = std::any_of(covers[b].begin(), covers[b].end(), [&](const std::set<int>& points) {
        return std::all_of(face.begin(), face.end(), [&](int p) { return points.count(p) > 0; });
      });
      if (!covered) outward += polygon_area_vector(assembly.points, face);
    }
    outward.z() = 0;
    if (outward.norm() > 0) result.push_back({b, outward.normalized()});
  }
  return result;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IONBF, 0);
  RigidBlockOptions options;
  std::vector<std::string> scenes;
  for (int k = 1; k < argc; ++k) {
    if (std::string(argv[k]) == "--friction" && k + 1 < argc) options.friction = std::atof(argv[++k]);
    else if (std::string(argv[k]) == "--inscribed") options.inscribed_pyramid = true;
    else scenes.push_back(argv[k]);
  }
  std::printf("| scene | pattern | blocks | stands (mu %.2f, %s pyramid) | least mu | open-edge blocks | factor min | "
              "median | max | blocks with factor < 1 | seconds |\n|---|---|---|---|---|---|---|---|---|---|---|\n",
              options.friction, options.inscribed_pyramid ? "inscribed" : "circumscribed");
  for (const std::string& path : scenes) {
    const auto start = std::chrono::steady_clock::now();
    const Scene scene = read_scene(path);
    if (!scene.blocks) continue;
    const BlockAssembly& assembly = *scene.blocks;
    const RigidBlockSystem system = precompute_rigid_blocks(assembly, options.gravity, path);
    const RigidBlockResult lp = solve_rigid_block_equilibrium(system, options);
    FrictionMarginOptions margin;
    margin.known_friction = options.friction;
    margin.known_stands = lp.stands;
    const FrictionMarginResult friction = smallest_friction(system, options, margin);
    std::vector<double> factors;
    const std::vector<EdgeBlock> edge = open_edge_blocks(assembly);
    if (lp.stands)
      for (const EdgeBlock& e : edge) {
        PointLoad load;
        load.block = e.block;
        load.force = assembly.blocks[e.block].mass * options.gravity * e.outward;
        const LoadMarginResult result = load_margin(system, load, options);
        factors.push_back(result.factor);
        if (std::getenv("BENCH_STAND_EDGE_BLOCKS"))
          std::printf("    block %d outward (%.3f, %.3f) factor %.4g %s\n", e.block, e.outward.x(), e.outward.y(),
                      result.factor, result.status.c_str());
      }
    // Panozzo Fig. 13: a downward load of its own weight at every free
    // block's centroid (BENCH_STAND_DOWN=1).
    std::vector<double> down;
    if (lp.stands && std::getenv("BENCH_STAND_DOWN"))
      for (int b : system.free_blocks) {
        PointLoad load;
        load.block = b;
        load.force = Eigen::Vector3d(0, 0, -assembly.blocks[b].mass * options.gravity);
        down.push_back(load_margin(system, load, options).factor);
      }
    if (!down.empty()) {
      std::sort(down.begin(), down.end());
      std::printf("    %s: downward own weight at %zu free blocks: factor min %.3f, median %.3f, %ld below 1\n",
                  path.c_str(), down.size(), down.front(), down[down.size() / 2],
                  static_cast<long>(std::count_if(down.begin(), down.end(), [](double f) { return f < 1; })));
    }
    std::vector<double> sorted = factors;
    std::sort(sorted.begin(), sorted.end());
    const auto below = std::count_if(sorted.begin(), sorted.end(), [](double f) { return f < 1; });
    std::string name = path.substr(path.find_last_of('/') + 1);
    if (sorted.empty())
      std::printf("| %s | %s | %zu | %s | %.4f | %zu | | | | | %.1f |\n", name.c_str(), assembly.pattern.c_str(),
                  assembly.blocks.size(), lp.stands ? "yes" : "no", friction.friction, edge.size(), seconds_since(start));
    else
      std::printf("| %s | %s | %zu | %s | %.4f | %zu | %.3f | %.3f | %.3f | %ld | %.1f |\n", name.c_str(),
                  assembly.pattern.c_str(), assembly.blocks.size(), lp.stands ? "yes" : "no", friction.friction,
                  edge.size(), sorted.front(), sorted[sorted.size() / 2], sorted.back(), static_cast<long>(below),
                  seconds_since(start));
  }
  return 0;
}
