// Benchmark of `voussoir stand` and `voussoir simulate`: a staggered barrel
// vault of ~1,200 voussoirs (core/stability/block_assembly_generators.h) and
// any block scenes given (e.g. the Table 1 examples after `voussoir blocks`).
// Table 1: the rigid-block LP (goal: within 1 s on the vault) and the least
// friction by bisection, per assembly. Table 2: the simulation's speed
// against real time on the vault (goal: at least 10x) per Bullet setting.
// Usage: bench_stand [RINGS [SIM_SECONDS [SCENE.json ...]]]   (24, 1)

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/scene_io.h"
#include "core/stability/block_assembly_generators.h"
#include "core/stability/rigid_block_equilibrium.h"
#include "core/stability/rigid_block_margins.h"
#include "core/stability/rigid_body_simulation.h"

using namespace voussoir;

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// What `voussoir stand` does: the LP, then the least friction knowing its verdict.
void stand_row(const std::string& name, const BlockAssembly& blocks) {
  auto start = std::chrono::steady_clock::now();
  const RigidBlockSystem system = precompute_rigid_blocks(blocks);
  const RigidBlockResult lp = solve_rigid_block_equilibrium(system);
  const double lp_seconds = seconds_since(start);
  start = std::chrono::steady_clock::now();
  FrictionMarginOptions margin;
  margin.known_friction = RigidBlockOptions{}.friction;
  margin.known_stands = lp.stands;
  const FrictionMarginResult friction = smallest_friction(system, {}, margin);
  const double margin_seconds = seconds_since(start);
  std::printf("%-22s %7zu %9d %-15s %8.3f %10.3f %6d %9.3f %10s\n", name.c_str(), blocks.blocks.size(), lp.variables,
              lp.stands ? "stands" : "does not stand", lp_seconds, margin_seconds, friction.lp_solves,
              lp_seconds + margin_seconds,
              friction.stands ? std::to_string(friction.friction).substr(0, 7).c_str() : "> 10");
  if (std::getenv("BENCH_STAND_PROBES"))
    for (const auto& p : friction.probes)
      std::printf("    probe mu %.6f %-6s %s %6d iterations %7.3f s\n", p.friction, p.stands ? "stands" : "fails",
                  p.warm ? "warm" : "cold", p.iterations, p.seconds);
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IONBF, 0);
  const int rings = argc > 1 ? std::atoi(argv[1]) : 24;
  const double sim_seconds = argc > 2 ? std::atof(argv[2]) : 1.0;
  const BlockAssembly vault = staggered_barrel_vault(rings, 50, 0.15);
  std::printf("staggered barrel vault: %zu blocks, %zu interfaces\n\n", vault.blocks.size(), vault.interfaces.size());

  std::printf("%-22s %7s %9s %-15s %8s %10s %6s %9s %10s\n", "stand (mu = 0.7)", "blocks", "unknowns", "verdict",
              "LP s", "margins s", "LPs", "total s", "least mu");
  if (!std::getenv("BENCH_STAND_NO_LP")) stand_row("barrel vault", vault);
  for (int k = 3; k < argc; ++k) {
    const Scene scene = read_scene(argv[k]);
    if (!scene.blocks) {
      std::printf("%-22s has no blocks\n", argv[k]);
      continue;
    }
    std::string name = argv[k];
    name = name.substr(name.find_last_of('/') + 1);
    stand_row(name.substr(0, name.find('.')), *scene.blocks);
  }
  if (sim_seconds <= 0) return 0;

  std::printf("\n%-38s %6s %9s %8s %8s %11s %-7s %6s %9s\n", "simulation of the vault", "steps", "simulated",
              "setup s", "wall s", "x real time", "verdict", "moved", "max/t");
  struct Setting {
    const char* name;
    double step;
    int iterations;
    bool polyhedral, sleeping, settle;
  };
  const Setting settings[] = {
      {"1/1000 s, 200 it., clipping", 1.0 / 1000, 200, true, false, false},
      {"1/240 s, 20 it., clipping", 1.0 / 240, 20, true, false, false},
      {"1/240 s, 20 it., GJK", 1.0 / 240, 20, false, false, false},
      {"1/120 s, 10 it., GJK", 1.0 / 120, 10, false, false, false},
      {"1/60 s, 10 it., GJK", 1.0 / 60, 10, false, false, false},
      {"1/120 s, 10 it., GJK, sleeping", 1.0 / 120, 10, false, true, false},
      {"1/120 s, 10 it., GJK, until settled", 1.0 / 120, 10, false, true, true},
  };
  const char* only = std::getenv("BENCH_STAND_SETTING");
  for (const Setting& s : settings) {
    if (only && std::string(only) != s.name) continue;
    RigidBodySimulationOptions options;
    options.time_step = s.step;
    options.solver_iterations = s.iterations;
    options.polyhedral_contacts = s.polyhedral;
    options.sleeping = s.sleeping;
    options.max_seconds = s.step < 1.0 / 500 ? std::min(sim_seconds, 0.05) : sim_seconds;
    if (!s.settle) options.settle_seconds = 1e9;  // time the full run
    const RigidBodySimulationResult sim = simulate_rigid_blocks(vault, options);
    double largest = 0;
    for (double d : sim.max_displacement) largest = std::max(largest, d);
    const double speed = sim.simulated_seconds / sim.wall_seconds;
    std::printf("  %-36s %6d %9.3f %8.3f %8.3f %11.2f %-7s %6d %9.3f\n", s.name, sim.steps, sim.simulated_seconds,
                sim.setup_seconds, sim.wall_seconds, speed, sim.stands ? "stands" : "falls", sim.moved_blocks,
                largest / sim.thickness);
  }
  return 0;
}
