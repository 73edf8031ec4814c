// Panozzo et al. 2013 Fig. 10 and 13 in figures: how hard must one push a
// block at an open edge, outwards, before the assembly no longer stands (the
// rigid-block LP's load factor, core/stability/rigid_block_margins.h)? Per
// block scene given (e.g. `blocks` with the staggered pattern and with
// `--pattern quads` from the same surface): the least friction, then for
// every free block with an exposed side face (a face with points on both
// the intrados and the extrados that no interface covers: the open edges)
// the largest factor on a horizontal load of the block's own weight along
// the exposed faces' outward normal, at its centroid. A factor is bounded,
// or unbounded (the load alone, without weight, is carried: the LP reports
// that load path's free blocks and supports).
// Usage: bench_stand_open_edges [--friction MU] [--inscribed] SCENE.json ...
// (--inscribed: the friction pyramid inside Coulomb's cone, RigidBlockOptions).
// Prints a table row per scene and, with BENCH_STAND_EDGE_BLOCKS=1, a line
// per loaded block; BENCH_STAND_DOWN=1 adds a row per scene for a downward
// load of each free block's own weight (Panozzo Fig. 13). BENCH_STAND_PATH=B
// prints the load path of block B's push; BENCH_STAND_CLAMPED=1 counts the
// loads whose "unbounded" differs from "a self-stress clamps the block";
// BENCH_STAND_SELF_STRESS_MU=1 bisects the least mu with a self-stress.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

#include "core/scene_io.h"
#include "core/stability/block_geometry.h"
#include "core/stability/rigid_block_equilibrium.h"
#include "core/stability/rigid_block_lp.h"
#include "core/stability/rigid_block_margins.h"
#include "core/stability/rigid_block_self_stress.h"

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

// The factors of a set of loads: the bounded ones sorted, the unbounded
// ones' load paths (free blocks, supports).
struct LoadFactors {
  std::vector<double> bounded;
  std::vector<int> path_blocks, path_supports;
  int above_cap = 0;
  // Loads whose verdict "unbounded" differs from "a self-stress clamps the
  // loaded block" (rigid_block_self_stress with the block).
  int clamped_mismatch = 0;
  void add(const LoadMarginResult& result) {
    if (result.status == "bounded") bounded.push_back(result.factor);
    else if (result.status == "unbounded") {
      path_blocks.push_back(static_cast<int>(result.path_blocks.size()));
      path_supports.push_back(static_cast<int>(result.path_supports.size()));
    } else ++above_cap;
  }
  // "| bounded | min | median | max | below 1 | unbounded | path blocks (median, max) | supports (median) |"
  std::string cells(bool checked) {
    std::sort(bounded.begin(), bounded.end());
    std::sort(path_blocks.begin(), path_blocks.end());
    std::sort(path_supports.begin(), path_supports.end());
    char text[512];
    const long below = std::count_if(bounded.begin(), bounded.end(), [](double f) { return f < 1; });
    if (bounded.empty()) std::snprintf(text, sizeof text, " 0 | | | | |");
    else
      std::snprintf(text, sizeof text, " %zu | %.3f | %.3f | %.3f | %ld |", bounded.size(), bounded.front(),
                    bounded[bounded.size() / 2], bounded.back(), below);
    std::string cells = text;
    if (path_blocks.empty()) std::snprintf(text, sizeof text, " 0 | | |");
    else
      std::snprintf(text, sizeof text, " %zu | %d, %d | %d |", path_blocks.size(), path_blocks[path_blocks.size() / 2],
                    path_blocks.back(), path_supports[path_supports.size() / 2]);
    cells += text;
    if (above_cap > 0) cells += " (" + std::to_string(above_cap) + " above the cap)";
    cells += checked ? " " + std::to_string(clamped_mismatch) + " |" : " |";
    return cells;
  }
};

// BENCH_STAND_PATH=B: the least-compression forces that carry an outward
// push of block B's weight without any weight (the unbounded factor's
// ray), one line per interface that carries force.
void print_load_path(const RigidBlockSystem& system, const BlockAssembly& assembly, const PointLoad& load,
                     const RigidBlockOptions& options) {
  RigidBlockSystem weightless = system;
  const int g = system.equation_group[load.block];
  weightless.rhs.setZero();
  // The contact forces balance the load: A f = -P.
  weightless.rhs.segment<3>(6 * g) = -load.force / system.force_scale;
  RigidBlockLp lp;
  lp.method = RigidBlockLp::Method::BarrierCrossover;
  lp.friction = options.friction;
  lp.inscribed_pyramid = options.inscribed_pyramid;
  const RigidBlockLpSolution solution = solve_rigid_block_lp(weightless, lp);
  std::printf("    load path of block %d: status %d, sum f_n %.4g load weights\n", load.block, solution.status,
              solution.objective);
  if (solution.status != 0) return;
  Eigen::Vector3d reaction = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < system.frames.size(); ++i) {
    Eigen::Vector3d local = Eigen::Vector3d::Zero(), point = Eigen::Vector3d::Zero();
    for (int c = system.first_contact[i]; c < system.first_contact[i + 1]; ++c) {
      local += solution.x.segment<3>(3 * c);
      point += solution.x(3 * c) * system.contact_points.row(c).transpose();
    }
    if (!(local(0) > 1e-9 * solution.objective)) continue;
    const int a = system.interface_a[i], b = system.interface_b[i];
    const Eigen::Vector3d force = system.frames[i] * local;  // on b
    const double angle = std::atan2(local.tail<2>().norm(), local(0)) * 180 / M_PI;
    const bool support_a = assembly.blocks[a].support, support_b = assembly.blocks[b].support;
    if (support_a) reaction += force;
    if (support_b) reaction -= force;
    std::printf("      %d%s -> %d%s: f_n %.4g, |f_t|/f_n %.3f (%.1f deg), force (%.3f, %.3f, %.3f) at (%.3f, %.3f, "
                "%.3f), normal (%.3f, %.3f, %.3f)\n",
                a, support_a ? " (support)" : "", b, support_b ? " (support)" : "", local(0),
                local.tail<2>().norm() / local(0), angle, force.x(), force.y(), force.z(), point.x() / local(0),
                point.y() / local(0), point.z() / local(0), system.frames[i](0, 0), system.frames[i](1, 0),
                system.frames[i](2, 0));
  }
  std::printf("      supports' reaction on the free blocks (%.4f, %.4f, %.4f), the load (%.4f, %.4f, %.4f)\n",
              reaction.x(), reaction.y(), reaction.z(), load.force.x() / system.force_scale,
              load.force.y() / system.force_scale, load.force.z() / system.force_scale);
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
  std::printf("mu %.2f, %s pyramid; factors in the loaded block's own weight\n\n"
              "| scene | pattern | blocks | supports | stands | least mu | load | loads | bounded | min | median | "
              "max | below 1 | unbounded | free blocks on its path (median, max) | supports on it (median) | "
              "unbounded != clamped by a self-stress | seconds |\n"
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
              options.friction, options.inscribed_pyramid ? "inscribed" : "circumscribed");
  // BENCH_STAND_CLAMPED=1: per load, also whether a self-stress clamps the
  // loaded block (an LP each; proving there is none can take seconds).
  const bool check_clamped = std::getenv("BENCH_STAND_CLAMPED") != nullptr;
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
    const std::string name = path.substr(path.find_last_of('/') + 1);
    char head[512];
    std::snprintf(head, sizeof head, "| %s | %s | %zu | %zu | %s | %.4f |", name.c_str(), assembly.pattern.c_str(),
                  assembly.blocks.size(), assembly.blocks.size() - system.free_blocks.size(),
                  lp.stands ? "yes" : "no", friction.friction);
    LoadFactors outward;
    const std::vector<EdgeBlock> edge = open_edge_blocks(assembly);
    if (lp.stands)
      for (const EdgeBlock& e : edge) {
        PointLoad load;
        load.block = e.block;
        load.force = assembly.blocks[e.block].mass * options.gravity * e.outward;
        const LoadMarginResult result = load_margin(system, load, options);
        outward.add(result);
        // Is the block clamped by a self-stress (the cause of unbounded)?
        if (check_clamped && rigid_block_self_stress(system, options, e.block).exists != (result.status == "unbounded"))
          ++outward.clamped_mismatch;
        if (const char* path_block = std::getenv("BENCH_STAND_PATH"); path_block && std::atoi(path_block) == e.block)
          print_load_path(system, assembly, load, options);
        if (std::getenv("BENCH_STAND_EDGE_BLOCKS"))
          std::printf("    block %d outward (%.3f, %.3f) factor %.4g %s, path %zu blocks %zu supports\n", e.block,
                      e.outward.x(), e.outward.y(), result.factor, result.status.c_str(), result.path_blocks.size(),
                      result.path_supports.size());
      }
    std::printf("%s outward | %zu |%s %.1f |\n", head, edge.size(), outward.cells(check_clamped).c_str(), seconds_since(start));
    // The cause of unbounded factors: a self-stress (rigid_block_self_stress.h).
    const SelfStressResult self = rigid_block_self_stress(system, options);
    std::printf("    %s: self-stress at mu %.3f: %s", name.c_str(), options.friction, self.exists ? "yes" : "no");
    if (self.exists)
      std::printf(", on %zu free blocks and %zu supports, largest |f_t|/f_n %.3f", self.blocks.size(),
                  self.supports.size(), self.largest_friction_ratio);
    std::printf("\n");
    // BENCH_STAND_SELF_STRESS_MU=1: the least mu with a self-stress, by
    // bisection to 1e-3 between 0 and options.friction.
    if (self.exists && std::getenv("BENCH_STAND_SELF_STRESS_MU")) {
      double lo = 0, hi = options.friction;
      while (hi - lo > 1e-3) {
        RigidBlockOptions probe = options;
        probe.friction = (lo + hi) / 2;
        (rigid_block_self_stress(system, probe).exists ? hi : lo) = probe.friction;
      }
      std::printf("    %s: least mu with a self-stress %.4f (none at %.4f)\n", name.c_str(), hi, lo);
    }
    // Panozzo Fig. 13: a downward load of its own weight at every free
    // block's centroid (BENCH_STAND_DOWN=1).
    if (!lp.stands || !std::getenv("BENCH_STAND_DOWN")) continue;
    const auto down_start = std::chrono::steady_clock::now();
    LoadFactors down;
    for (int b : system.free_blocks) {
      PointLoad load;
      load.block = b;
      load.force = Eigen::Vector3d(0, 0, -assembly.blocks[b].mass * options.gravity);
      const LoadMarginResult result = load_margin(system, load, options);
      down.add(result);
      if (check_clamped && rigid_block_self_stress(system, options, b).exists != (result.status == "unbounded"))
        ++down.clamped_mismatch;
    }
    std::printf("%s downward | %zu |%s %.1f |\n", head, system.free_blocks.size(), down.cells(check_clamped).c_str(),
                seconds_since(down_start));
  }
  return 0;
}
