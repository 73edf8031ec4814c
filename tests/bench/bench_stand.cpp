// Benchmark of `voussoir stand` and `voussoir simulate` on a staggered barrel
// vault of ~1,200 voussoirs (core/stability/block_assembly_generators.h):
// the rigid-block LP (goal: within 1 s) and the simulation's speed against
// real time (goal: at least 10x), printed as a table.

#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "core/stability/block_assembly_generators.h"
#include "core/stability/rigid_block_equilibrium.h"
#include "core/stability/rigid_body_simulation.h"

using namespace voussoir;

namespace {
double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IONBF, 0);
  const BlockAssembly vault = staggered_barrel_vault(argc > 1 ? std::atoi(argv[1]) : 24, 50, 0.15);
  std::printf("staggered barrel vault: %zu blocks, %zu interfaces\n\n", vault.blocks.size(), vault.interfaces.size());

  auto start = std::chrono::steady_clock::now();
  const RigidBlockSystem system = precompute_rigid_blocks(vault);
  const double precompute = seconds_since(start);
  start = std::chrono::steady_clock::now();
  const RigidBlockResult lp = solve_rigid_block_equilibrium(system);
  const double solve = seconds_since(start);
  std::printf("%-34s %10s %10s %10s %12s %8s\n", "rigid-block LP", "unknowns", "equations", "iterations", "seconds",
              "goal");
  std::printf("%-34s %10d %10d %10d %12.3f %8s\n", lp.stands ? "  precompute + solve (stands)" : "  (does not stand)",
              lp.variables, lp.equations, lp.iterations, precompute + solve, precompute + solve <= 1 ? "met" : "MISSED");
  std::printf("%-34s %10s %10s %10s %12.3f\n", "    of which precompute", "", "", "", precompute);

  std::printf("\n%-34s %10s %10s %12s %12s %8s\n", "simulation", "steps", "simulated", "wall s", "x real time",
              "goal");
  struct Setting {
    const char* name;
    double step;
    int iterations;
    double seconds;
  };
  for (const Setting& s : {Setting{"  default (1/1000 s, 200 it.)", 1.0 / 1000, 200, 0.05},
                           Setting{"  coarse (1/240 s, 20 it.)", 1.0 / 240, 20, 0.25}}) {
    RigidBodySimulationOptions options;
    options.time_step = s.step;
    options.solver_iterations = s.iterations;
    options.max_seconds = s.seconds;
    options.settle_seconds = 1e9;  // time the full run
    const RigidBodySimulationResult sim = simulate_rigid_blocks(vault, options);
    const double speed = sim.simulated_seconds / sim.wall_seconds;
    std::printf("%-34s %10d %10.3f %12.3f %12.2f %8s\n", s.name, sim.steps, sim.simulated_seconds, sim.wall_seconds,
                speed, speed >= 10 ? "met" : "MISSED");
  }
  return 0;
}
