// voussoir stand IN.json -o OUT.json: does the block assembly stand? The
// rigid-block equilibrium LP (docs/stability.md) with its friction and load
// margins, written into the scene's `stand` field and report.

#include <cstdio>
#include <iostream>
#include <memory>

#include "app/cli/commands.h"
#include "app/cli/option_checks.h"
#include "app/cli/point_load_option.h"
#include "core/option_error.h"
#include "core/scene_io.h"
#include "core/stability/scene_stability.h"

namespace voussoir::cli {
void add_stand_command(CLI::App& app) {
  struct Arguments {
    std::string input, output, load;
    int load_block = -1;
    StandSceneOptions options;
    bool quiet = false;
  };
  auto args = std::make_shared<Arguments>();
  CLI::App* command = app.add_subcommand(
      "stand",
      "Does it stand? The rigid-block equilibrium LP on the scene's blocks (no tension, friction pyramid, 6 "
      "equations per free block; COIN-OR CLP), the least friction it needs and, with --load-block/--load, the "
      "largest factor on a point load. Writes the `stand` field (interface forces, failing blocks, margins) and "
      "report.stand. Not standing is a result (exit 0).");
  command->add_option("input", args->input, "Scene with blocks (written by `voussoir blocks`)")
      ->required()
      ->check(InputFile);
  command->add_option("-o,--output", args->output, "Output scene file (written atomically)")->required();
  command->add_option("--friction", args->options.equilibrium.friction, "Friction coefficient mu (> 0)")
      ->check(FiniteNumber)
      ->capture_default_str();
  command->add_option("--load-block", args->load_block, "Index of the free block that carries the point load");
  command->add_option("--load", args->load, "The point load FX,FY,FZ at that block's centroid");
  command->add_option("--friction-tolerance", args->options.friction_margin.tolerance,
                      "Bisection tolerance of the least friction")
      ->check(FinitePositive)
      ->capture_default_str();
  command->add_flag("--inscribed-pyramid", args->options.equilibrium.inscribed_pyramid,
                   "Friction pyramid inside Coulomb's cone (|f_t1| + |f_t2| <= mu f_n): standing then proves it "
                   "stands; the default square pyramid (|f_t1|, |f_t2| <= mu f_n) contains the cone");
  command->add_flag("-q,--quiet", args->quiet, "Do not print the summary");
  command->callback([args] {
    args->options.load = point_load_option(args->load_block, args->load);
    Scene scene = read_scene(args->input);
    StandSceneResult result;
    try {
      result = stand_scene(scene, args->options, args->input);
    } catch (const OptionError&) {
      throw;
    } catch (const InputError& error) {
      throw error.in(args->input);
    }
    write_scene(scene, args->output);
    if (!args->quiet) {
      const RigidBlockResult& e = result.equilibrium;
      std::printf("stand: %s with mu = %g (%d unknowns, %d equations, %d simplex iterations, %.3f s)\n",
                  e.stands ? "stands" : "does NOT stand", e.friction, e.variables, e.equations, e.iterations,
                  result.seconds);
      if (e.stands) std::printf("  max equation residual / mean block weight: %.2e\n", e.max_relative_residual);
      if (!e.failing_blocks.empty()) {
        std::printf("  blocks that cannot be held (%zu):", e.failing_blocks.size());
        for (size_t k = 0; k < e.failing_blocks.size() && k < 20; ++k) std::printf(" %d", e.failing_blocks[k]);
        std::printf(e.failing_blocks.size() > 20 ? " ...\n" : "\n");
      }
      if (result.friction_margin.stands)
        std::printf("  least friction: mu = %.5g (+- %g)\n", result.friction_margin.friction,
                    args->options.friction_margin.tolerance);
      else
        std::printf("  does not stand even with mu = %g\n", args->options.friction_margin.largest);
      if (args->options.load) {
        const LoadMarginResult& load = result.load_margin;
        std::printf("  load factor on block %d: %.6g (%s)\n", args->load_block, load.factor, load.status.c_str());
        if (load.status == "unbounded")
          std::printf("  the load alone, without weight, is carried: %zu free blocks and %zu supports on its path\n",
                      load.path_blocks.size(), load.path_supports.size());
      }
      std::cout << "wrote " << args->output << "\n";
    }
  });
}

}  // namespace voussoir::cli
