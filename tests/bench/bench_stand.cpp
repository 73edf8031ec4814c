// Benchmark of `voussoir stand` and `voussoir simulate`: a staggered barrel
// vault of ~1,200 voussoirs (core/stability/block_assembly_generators.h) and
// any block scenes given (e.g. the Table 1 examples after `voussoir blocks`).
// Table 1: the rigid-block LP (goal: within 1 s on the vault; the LP runs on
// one thread, so wall and CPU seconds, both printed, agree on a quiet
// machine) and the least friction by bisection, per assembly. Table 2: the simulation's speed
// against real time on the vault (goal: at least 10x) per Bullet setting.
// Usage: bench_stand [RINGS [SIM_SECONDS [SCENE.json ...]]]   (24, 1)
// Environment: BENCH_STAND_METHODS=all (or labels): one LP per CLP method
// instead; BENCH_STAND_SIM="HZ,ITERATIONS,clip|gjk,SLEEP,WARMSTART,WORLD_T,MULTIPOINT,RESIDUAL[,KEY=VALUE...];..."
// the simulation settings (keys: cache, split, erp, split_erp, nncg, seconds,
// ramp, start_hz, start_seconds, sor, random, interleave, slab, breaking: RigidBodySimulationOptions'
// contact_cache_fraction, split_impulse_depth, erp, split_erp,
// conjugate_gradient, max_seconds, load_ramp_seconds, 1 / start_time_step,
// start_seconds, floor_slab, contact_breaking_fraction); BENCH_STAND_SERIES=N: N rows of the motion over time; BENCH_STAND_NO_LP, BENCH_STAND_NO_VAULT
// (the scenes given only, LP and simulation),
// BENCH_STAND_FULL (fine steps for the whole run, not 0.05 s),
// BENCH_STAND_SETTLE (stop when settled), BENCH_STAND_PROBES, BENCH_STAND_NO_MARGIN
// (the LP alone, no least friction), BENCH_STAND_REPEAT=N (the LP rows N times), BENCH_STAND_TOP=N
// (the median and the N largest block displacements), BENCH_STAND_PROFILE (CPU time per Bullet
// profile zone: broad phase, narrow phase, solver).

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "core/scene_io.h"
#include "core/stability/block_assembly_generators.h"
#include "core/stability/rigid_block_equilibrium.h"
#include "core/stability/rigid_block_lp.h"
#include "core/stability/rigid_block_margins.h"
#include "core/stability/rigid_body_simulation.h"

using namespace voussoir;

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The process's CPU seconds: a figure that other work on the machine does not inflate.
double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

// What `voussoir stand` does: the LP, then the least friction knowing its verdict.
void stand_row(const std::string& name, const BlockAssembly& blocks) {
  auto start = std::chrono::steady_clock::now();
  const double cpu_start = cpu_seconds();
  const RigidBlockSystem system = precompute_rigid_blocks(blocks);
  const double precompute_seconds = seconds_since(start), precompute_cpu = cpu_seconds() - cpu_start;
  const RigidBlockResult lp = solve_rigid_block_equilibrium(system);
  const double lp_seconds = seconds_since(start), lp_cpu = cpu_seconds() - cpu_start;
  if (std::getenv("BENCH_STAND_NO_MARGIN")) {
    std::printf("%-22s %7zu %9d %-15s %8.3f (CPU %.3f s; precompute %.3f s, CPU %.3f s; %d iterations)\n", name.c_str(),
                blocks.blocks.size(), lp.variables, lp.stands ? "stands" : "does not stand", lp_seconds, lp_cpu,
                precompute_seconds, precompute_cpu, lp.iterations);
    return;
  }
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

// One LP per CLP method on the same system (BENCH_STAND_METHODS=1).
void method_rows(const std::string& name, const BlockAssembly& blocks, double mu) {
  auto start = std::chrono::steady_clock::now();
  const RigidBlockSystem system = precompute_rigid_blocks(blocks);
  std::printf("%s: precompute %.3f s, %zu contacts, %zu equations\n", name.c_str(), seconds_since(start),
              static_cast<size_t>(system.contact_points.rows()), static_cast<size_t>(system.rhs.size()));
  using M = RigidBlockLp::Method;
  const std::pair<M, const char*> methods[] = {
      {M::BarrierCrossover, "barrier+crossover"}, {M::Barrier, "barrier"},
      {M::BarrierClpSolve, "barrier, ClpSolve"},   {M::BarrierClpOrdering, "barrier, CLP order"},
      {M::BarrierNoPresolve, "barrier, CHOLMOD order"}, {M::BarrierSupernodal, "barrier, supernodal"},
      {M::Dual, "dual"},
      {M::DualNoPresolve, "dual, no presolve"},   {M::Primal, "primal/sprint"}};
  const char* only = std::getenv("BENCH_STAND_METHODS");
  for (auto objective :
       {RigidBlockLp::Objective::NormalForces, RigidBlockLp::Objective::Slack, RigidBlockLp::Objective::Feasibility})
    for (auto [method, label] : methods) {
      if (std::string(only).find(label) == std::string::npos && std::string(only) != "all") continue;
      RigidBlockLp lp;
      lp.friction = mu;
      lp.objective = objective;
      lp.method = method;
      lp.confirm_infeasible = false;
      start = std::chrono::steady_clock::now();
      const double cpu_start = cpu_seconds();
      const RigidBlockLpSolution s = solve_rigid_block_lp(system, lp);
      const double seconds = seconds_since(start), cpu = cpu_seconds() - cpu_start;
      const double residual = rigid_block_residual(system, s.x.head(3 * system.contact_points.rows())).maxCoeff();
      std::printf("  %-8s %-24s status %d %7d it. %8.3f s (CPU %.3f s) objective %12.6g residual %.1e flops %.2g factor %.3g%s\n",
                  objective == RigidBlockLp::Objective::Slack         ? "slack"
                  : objective == RigidBlockLp::Objective::Feasibility ? "none"
                                                                      : "min f_n",
                  label, s.status, s.iterations,
                  seconds, cpu, s.objective, residual, s.factor_flops, s.factor_entries,
                  method == M::BarrierSupernodal ? (" (" + std::to_string(s.cholmod_factorisations) + " by CHOLMOD, " +
                                                    std::to_string(s.clp_factorisations) + " by CLP)").c_str()
                                                 : "");
    }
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
  if (std::getenv("BENCH_STAND_METHODS")) {
    method_rows("barrel vault", vault, 0.7);
    for (int k = 3; k < argc; ++k) method_rows(argv[k], *read_scene(argv[k]).blocks, 0.7);
    return 0;
  }
  const int repeats = std::getenv("BENCH_STAND_REPEAT") ? std::atoi(std::getenv("BENCH_STAND_REPEAT")) : 1;
  for (int r = 0; r < repeats && !std::getenv("BENCH_STAND_NO_LP") && !std::getenv("BENCH_STAND_NO_VAULT"); ++r)
    stand_row("barrel vault", vault);
  for (int k = 3; k < argc && !std::getenv("BENCH_STAND_NO_LP"); ++k) {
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

  // Settings: the table below, or BENCH_STAND_SIM (head of the file).
  struct Setting {
    std::string name;
    double step;
    int iterations;
    bool polyhedral, sleeping;
    double warmstart = RigidBodySimulationOptions{}.warmstarting_factor;
    double world_thickness = RigidBodySimulationOptions{}.world_thickness;
    int multipoint = RigidBodySimulationOptions{}.multipoint_iterations;
    double residual = RigidBodySimulationOptions{}.solver_residual_fraction;
    RigidBodySimulationOptions extra{};  // the KEY=VALUE fields
    double seconds = -1;                 // seconds=: simulated time of this setting
  };
  std::vector<Setting> settings = {
      {"1/1000 s, 200 it., clipping", 1.0 / 1000, 200, true, false},
      {"1/240 s, 20 it., clipping", 1.0 / 240, 20, true, false},
      {"1/240 s, 20 it., GJK", 1.0 / 240, 20, false, false},
      {"1/120 s, 10 it., GJK", 1.0 / 120, 10, false, false},
      {"1/60 s, 10 it., GJK", 1.0 / 60, 10, false, false},
      {"1/120 s, 10 it., GJK, sleeping", 1.0 / 120, 10, false, true},
  };
  if (const char* list = std::getenv("BENCH_STAND_SIM")) {
    settings.clear();
    std::string text = list;
    size_t begin = 0;
    while (begin < text.size()) {
      const size_t stop = std::min(text.find(';', begin), text.size());
      const std::string item = text.substr(begin, stop - begin);
      begin = stop + 1;
      double hz = 0, warm = RigidBodySimulationOptions{}.warmstarting_factor;
      double world = RigidBodySimulationOptions{}.world_thickness;
      double residual = RigidBodySimulationOptions{}.solver_residual_fraction;
      int iterations = 0, sleep = 0, multipoint = RigidBodySimulationOptions{}.multipoint_iterations;
      char contacts[8] = {0};
      // Positional fields first, then KEY=VALUE ones.
      std::string positional = item, keyed;
      if (const size_t eq = item.find('='); eq != std::string::npos) {
        const size_t cut = item.rfind(',', eq);
        positional = item.substr(0, cut);
        keyed = item.substr(cut + 1);
      }
      if (std::sscanf(positional.c_str(), "%lf,%d,%4[a-z],%d,%lf,%lf,%d,%lf", &hz, &iterations, contacts, &sleep, &warm,
                      &world, &multipoint, &residual) < 3)
        continue;
      Setting setting{item, 1 / hz, iterations, std::string(contacts) == "clip", sleep != 0, warm, world, multipoint,
                      residual};
      size_t at = 0;
      while (at < keyed.size()) {
        const size_t end = std::min(keyed.find(',', at), keyed.size());
        const std::string field = keyed.substr(at, end - at);
        at = end + 1;
        const size_t eq = field.find('=');
        if (eq == std::string::npos) continue;
        const std::string key = field.substr(0, eq);
        const double value = std::atof(field.c_str() + eq + 1);
        if (key == "cache") setting.extra.contact_cache_fraction = value;
        else if (key == "split") setting.extra.split_impulse_depth = value;
        else if (key == "erp") setting.extra.erp = value;
        else if (key == "split_erp") setting.extra.split_erp = value;
        else if (key == "nncg") setting.extra.conjugate_gradient = value != 0;
        else if (key == "seconds") setting.seconds = value;
        else if (key == "ramp") setting.extra.load_ramp_seconds = value;
        else if (key == "sor") setting.extra.over_relaxation = value;
        else if (key == "slab") setting.extra.floor_slab = value != 0;
        else if (key == "breaking") setting.extra.contact_breaking_fraction = value;
        else if (key == "random") setting.extra.random_order = value != 0;
        else if (key == "interleave") setting.extra.interleave_friction = value != 0;
        else if (key == "start_hz") setting.extra.start_time_step = 1 / value;
        else if (key == "start_seconds") setting.extra.start_seconds = value;
        else std::fprintf(stderr, "bench_stand: unknown simulation key %s\n", key.c_str());
      }
      settings.push_back(setting);
    }
  }
  std::vector<std::pair<std::string, const BlockAssembly*>> assemblies;
  std::vector<Scene> scenes;
  scenes.reserve(argc);
  if (!std::getenv("BENCH_STAND_NO_VAULT")) assemblies.push_back({"barrel vault", &vault});
  for (int k = 3; k < argc; ++k) {
    scenes.push_back(read_scene(argv[k]));
    std::string name = argv[k];
    name = name.substr(name.find_last_of('/') + 1);
    if (scenes.back().blocks) assemblies.push_back({name.substr(0, name.rfind('.')), &*scenes.back().blocks});
  }
  std::printf("\n%-24s %-34s %6s %9s %8s %8s %8s %11s %-7s %6s %9s %8s %8s %6s %13s %8s %8s %7s %7s %9s %9s\n", "simulation",
              "setting", "steps", "simulated", "setup s", "wall s", "ms/step", "x real time", "verdict", "moved", "max/t",
              "contacts", "compound", "asleep", "all asleep at", "cpu s", "x by cpu", "pairs", "mfolds", "np runs",
              "np reuses");
  const double limit = std::getenv("BENCH_STAND_FULL") ? 1e9 : 0.05;
  for (const auto& [name, assembly] : assemblies)
    for (const Setting& s : settings) {
      RigidBodySimulationOptions options = s.extra;  // the KEY=VALUE fields, then the positional ones
      options.time_step = s.step;
      options.solver_iterations = s.iterations;
      options.polyhedral_contacts = s.polyhedral;
      options.sleeping = s.sleeping;
      options.warmstarting_factor = s.warmstart;
      options.world_thickness = s.world_thickness;
      options.multipoint_iterations = s.multipoint;
      options.solver_residual_fraction = s.residual;
      // Fine steps are timed on a short run unless BENCH_STAND_FULL is set.
      options.max_seconds = s.step < 1.0 / 500 ? std::min(sim_seconds, limit) : sim_seconds;
      if (s.seconds > 0) options.max_seconds = s.seconds;
      if (!std::getenv("BENCH_STAND_SETTLE")) options.settle_seconds = 1e9;  // time the full run
      options.profile_steps = std::getenv("BENCH_STAND_PROFILE") != nullptr;
      const RigidBodySimulationResult sim = simulate_rigid_blocks(*assembly, options);
      double largest = 0;
      for (double d : sim.max_displacement) largest = std::max(largest, d);
      const double speed = sim.simulated_seconds / sim.wall_seconds;
      std::printf(
          "%-24s %-34s %6d %9.3f %8.3f %8.3f %8.2f %11.2f %-7s %6d %9.3f %8d %8d %6d %13.3f %8.3f %8.2f %7d %7d %9lld "
          "%9lld\n",
          name.c_str(), s.name.c_str(), sim.steps, sim.simulated_seconds, sim.setup_seconds, sim.wall_seconds,
          1e3 * (sim.wall_seconds - sim.setup_seconds) / std::max(sim.steps, 1), speed, sim.stands ? "stands" : "falls",
          sim.moved_blocks, largest / sim.thickness, sim.contact_points, sim.compound_blocks, sim.sleeping_blocks,
          sim.all_asleep_time, sim.cpu_seconds, sim.simulated_seconds / std::max(sim.cpu_seconds, 1e-9),
          sim.overlapping_pairs, sim.manifolds, sim.narrow_phase_runs, sim.narrow_phase_reuses);
      // Where the steps went: Bullet's zones, CPU ms per step and share of the stepping.
      double stepping = 0;
      for (const auto& [zone, seconds] : sim.step_profile)
        if (zone == "internalSingleStepSimulation") stepping = seconds;
      for (const auto& [zone, seconds] : sim.step_profile)
        std::printf("    zone %-40s %9.3f CPU s %8.3f ms/step %6.1f %%\n", zone.c_str(), seconds,
                    1e3 * seconds / std::max(sim.steps, 1), 100 * seconds / std::max(stepping, 1e-12));
      if (const char* rows = std::getenv("BENCH_STAND_SERIES")) {
        // The motion over time: largest and median free-block displacement.
        const size_t frames = sim.times.size(), every = std::max<size_t>(1, frames / std::max(1, std::atoi(rows)));
        for (size_t f = 0;; f = std::min(f + every, frames - 1)) {
          std::vector<double> moved;
          for (size_t b = 0; b < assembly->blocks.size(); ++b)
            if (!assembly->blocks[b].support) moved.push_back(sim.displacements[f].row(b).norm() / sim.thickness);
          std::sort(moved.begin(), moved.end());
          std::printf("    t %.3f s: largest %.4f t, median %.4f t, %td past a quarter\n", sim.times[f], moved.back(),
                      moved[moved.size() / 2], moved.end() - std::upper_bound(moved.begin(), moved.end(), 0.25));
          if (f + 1 == frames) break;
        }
      }
      if (const char* top = std::getenv("BENCH_STAND_TOP")) {
        // Sag (the median block) or a few blocks dropping out (the largest)?
        std::vector<int> order(sim.max_displacement.size());
        for (size_t b = 0; b < order.size(); ++b) order[b] = static_cast<int>(b);
        std::sort(order.begin(), order.end(),
                  [&](int a, int b) { return sim.max_displacement[a] > sim.max_displacement[b]; });
        std::vector<double> moved;
        for (size_t b = 0; b < order.size(); ++b)
          if (!assembly->blocks[b].support) moved.push_back(sim.max_displacement[b] / sim.thickness);
        std::sort(moved.begin(), moved.end());
        std::printf("    median free block %.3f t, 90th percentile %.3f t; largest:", moved[moved.size() / 2],
                    moved[moved.size() * 9 / 10]);
        for (int k = 0; k < std::min<int>(std::atoi(top), static_cast<int>(order.size())); ++k)
          std::printf(" %d (%.3f t)", order[k], sim.max_displacement[order[k]] / sim.thickness);
        std::printf("\n");
      }
    }
  return 0;
}
